# yaml-language-server: $schema=../schemas/protocol.schema.json
# Piloting without a joystick: the mouse drives pleasure (x) and arousal (y);
# dominance comes from the input device's third axis (the mouse wheel, where the
# device supports it). Windowed, shorter explorations that the pilot participant
# may end with the button after 5 s, answers given with the mouse.
name: mouse_pilot
version: 1
seed: 7
description: Pilot with the mouse - six profiles once, windowed, answers with the mouse.

display:
  fullscreen: false
  size: [1280, 800]

input:
  source: mouse
  end_button: 0
  confirm_button: 0

blocks:
  - name: practice
    practice: true
    trials: [neutral]
  - name: main
    profiles: [low_expressivity, high_expressivity, slow, fast, negative, positive]
    order: random

trial:
  duration: 20
  min_duration: 5
  end: either
  centre_gate: {enabled: true, radius: 0.15, hold: 0.3}

questions:
  - id: profile_choice
    type: choice
    prompt: Which profile was it?
    options: profiles
    response: mouse
  - id: expressivity
    type: slider
    measures: expressivity  # what the simulated participant rates, in any prompt language
    prompt: How expressive was the face?
    labels: [not expressive, very expressive]
    response: mouse
  - id: comment
    type: text
    prompt: Anything odd or unclear in this trial? (optional)
    max_length: 300

instructions:
  start: |
    Pilot session (mouse).

    Move the mouse over the window to drive the face. Click to end a trial
    once 5 seconds have passed.
  blocks:
    practice: "First, one practice trial."
    main: "Now the six profiles."
