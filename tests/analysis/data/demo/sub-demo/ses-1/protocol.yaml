# Resolved protocol 'demo' (version 1), as run by PADlab.
# Source: /work/main/protocols/demo.yaml  sha256: 53fbae8b4518dc55b8c894838dc04476bc3d4c08867c418ac82f890ba99925a9
name: demo
version: '1'
seed: 20080512
description: Short demonstration - six profiles once, 5 s explorations.
display:
  fullscreen: false
  size: [1024, 768]
  screen: 0
  background: [-0.3, -0.3, -0.3]
  units: height
  monitor:
    width_cm: 53.0
    distance_cm: 60.0
input:
  source: simulated
  axis_map:
    pleasure: x
    arousal: y
    dominance: z
  calibration: null
  end_button: 0
  confirm_button: 0
agents:
  low_expressivity:
    profile: low_expressivity
    face: default
  high_expressivity:
    profile: high_expressivity
    face: default
  slow:
    profile: slow
    face: default
  fast:
    profile: fast
    face: default
  negative:
    profile: negative
    face: default
  positive:
    profile: positive
    face: default
blocks:
- name: main
  practice: false
  trials: [low_expressivity, high_expressivity, slow, fast, negative, positive]
  repetitions: 1
  order: random
  constraints:
    no_immediate_repeat: false
trial:
  end: time
  duration: 5.0
  min_duration: 0.0
  centre_gate:
    enabled: true
    radius: 0.15
    hold: 0.3
  countdown: 0.0
questions:
- id: profile_choice
  type: choice
  prompt: Which profile did this face have?
  response: stick
  options:
  - id: low_expressivity
    label: low expressivity
  - id: high_expressivity
    label: high expressivity
  - id: slow
    label: slow
  - id: fast
    label: fast
  - id: negative
    label: negative
  - id: positive
    label: positive
- id: expressivity
  type: slider
  prompt: How expressive was the face?
  response: stick
  min: 0.0
  max: 1.0
  ticks: [0.0, 0.5, 1.0]
  labels: [not at all, moderately, very]
  start: null
  granularity: 0.0
instructions:
  start: |
    PADlab demo.

    Move the stick and watch how the face reacts. After each trial,
    say which profile it was and how expressive the face looked.
  blocks: {}
  break:
    every: 0
    text: Take a short break. Press the button when you are ready to go on.
  end: End of the demo. Thank you!
strings:
  continue_hint: Press the button to continue.
  continue_hint_keyboard: Press the space bar to continue.
  centre_gate: Please let go of the stick so that it returns to the centre.
  countdown: '{seconds}'
  trial_title: Trial {trial} of {total}
  agent_intro: '{agent}'
  explore_hint: Move the stick and watch how the face reacts.
  end_trial_hint: Press the button when you are done.
  choice_hint_stick: Tilt the stick to choose, press the button to confirm.
  choice_hint_keyboard: Use the arrow keys to choose, Enter to confirm.
  choice_hint_mouse: Click your answer, then click Confirm.
  scale_hint_stick: Tilt the stick left or right, press the button to confirm.
  scale_hint_keyboard: Use the left and right arrow keys, Enter to confirm.
  scale_hint_mouse: Click on the scale, then click Confirm.
  text_hint: Type your answer and press Enter.
  confirm: Confirm
  pause: Paused. The experimenter will resume the session.
  device_lost: The stick is disconnected. Please ask the experimenter.
  escape_confirm: End the session now? Press Y to end it, N to go on.
  block_intro: Block {block}
  start: |-
    Welcome, and thank you for taking part.

    Press the button to begin.
  break_text: Take a short break. Press the button when you are ready to go on.
  end: This is the end of the session. Thank you!
streams:
  osc: null
  lsl: false
  external_face: false
