# yaml-language-server: $schema=../schemas/protocol.schema.json
# The PADlab demo: each of the six expressive profiles once, in a random order,
# with short explorations so that `padlab demo` (the simulated participant)
# finishes in about a minute. After each trial: which profile was it, and how
# expressive did the face look?
name: demo
version: 1
seed: 20080512
description: Short demonstration - six profiles once, 5 s explorations.

display:
  fullscreen: false
  size: [1024, 768]
  background: [-0.3, -0.3, -0.3]

input:
  source: simulated

blocks:
  - name: main
    profiles: [low_expressivity, high_expressivity, slow, fast, negative, positive]
    order: random

trial:
  duration: 5
  end: time
  centre_gate: {enabled: true, radius: 0.15, hold: 0.3}

# A living face: a seeded blink every 2-6 s, small gaze shifts, slow breathing
# (docs/face.md, "Life"); every blink and gaze value is logged in frames.csv.
life:
  enabled: true
  blink_interval: [2, 6]
  blink_duration: 0.15
  gaze: true
  gaze_amplitude: 3
  fixation: [0.5, 3]
  breathing: true

questions:
  - id: profile_choice
    type: choice
    prompt: Which profile did this face have?
    options: profiles
  - id: expressivity
    type: slider
    measures: expressivity  # what the simulated participant rates, in any prompt language
    prompt: How expressive was the face?
    min: 0
    max: 1
    ticks: [0, 0.5, 1]
    labels: [not at all, moderately, very]

instructions:
  start: |
    PADlab demo.

    Move the stick and watch how the face reacts. After each trial,
    say which profile it was and how expressive the face looked.
  end: End of the demo. Thank you!
