# yaml-language-server: $schema=../schemas/protocol.schema.json
# Replication of Courgeon, Martin & Jacquemin, "User's gestural exploration of
# different virtual agents' expressive profiles" (AAMAS 2008).
#
# One practice trial with the neutral profile, then the six profiles x 3
# repetitions. The order of the six profiles is a balanced Latin square
# (Williams design, 6 rows) indexed by the participant number, so a complete
# set of participants is a multiple of 6; each repetition repeats the
# participant's row. 30 s of free exploration per trial, then a six-way
# forced choice and three ratings (expressivity, speed, valence).
name: courgeon2008
version: 1
seed: 2008
description: Full replication - practice, 6 profiles x 3 in a balanced Latin square, 30 s each.

display:
  fullscreen: true
  units: height
  background: [-0.3, -0.3, -0.3]
  monitor: {width_cm: 53, distance_cm: 60}

input:
  source: hid
  axis_map: {pleasure: x, arousal: y, dominance: z}
  end_button: 0
  confirm_button: 0

# The labels are what the participant sees; they do not reveal the profile.
agents:
  Practice: {profile: neutral}
  A: {profile: low_expressivity}
  B: {profile: high_expressivity}
  C: {profile: slow}
  D: {profile: fast}
  E: {profile: negative}
  F: {profile: positive}

blocks:
  - name: practice
    practice: true
    trials: [Practice]
  - name: main
    profiles: [low_expressivity, high_expressivity, slow, fast, negative, positive]
    repetitions: 3
    order: balanced_latin_square

trial:
  duration: 30
  end: time
  centre_gate: {enabled: true, radius: 0.1, hold: 0.5}
  countdown: 3

# The paper's face was static between expressions: a replication keeps it so
# (no blinks, gaze shifts or breathing; byte-identical frames to a protocol
# without this key). Set `life: on` for a living face (docs/face.md, "Life").
life: off

questions:
  - id: profile_choice
    type: choice
    prompt: Which description fits this agent best?
    options:
      - {id: low_expressivity, label: "Shows little emotion, even for large gestures"}
      - {id: high_expressivity, label: "Shows strong emotion, even for small gestures"}
      - {id: slow, label: "Reacts slowly"}
      - {id: fast, label: "Reacts quickly"}
      - {id: negative, label: "Shows negative emotions more readily"}
      - {id: positive, label: "Shows positive emotions more readily"}
  - id: expressivity
    type: slider
    measures: expressivity  # what the simulated participant rates, in any prompt language
    prompt: How expressive was this agent?
    min: 0
    max: 1
    labels: [not expressive, very expressive]
  - id: speed
    type: slider
    measures: speed  # what the simulated participant rates, in any prompt language
    prompt: How fast did this agent react?
    min: 0
    max: 1
    labels: [very slowly, very quickly]
  - id: valence
    type: slider
    measures: valence  # what the simulated participant rates, in any prompt language
    prompt: Which emotions did this agent show more readily?
    min: -1
    max: 1
    ticks: [-1, 0, 1]
    labels: [negative, both alike, positive]

instructions:
  start: |
    Thank you for taking part in this study.

    You will meet several virtual agents. Each one reacts to the joystick in
    its own way. Move the stick freely for 30 seconds and watch how the face
    reacts, then answer a few questions about the agent.

    Press the button to begin with a practice trial.
  blocks:
    practice: |
      Practice trial.

      Explore with the stick: forward and back, left and right, and twist it.
      Press the button when you are ready.
    main: |
      The practice is over. The study itself starts now.

      Press the button when you are ready.
  break:
    every: 6
    text: |
      Take a short break.

      Press the button when you are ready to go on.
  end: |
    This is the end of the study.

    Thank you very much for your participation!
