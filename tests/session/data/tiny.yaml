# A short protocol for the session tests: three profiles, 1.5 s explorations.
name: tiny
version: 1
seed: 11
display:
  fullscreen: false
  size: [160, 120]
input:
  source: simulated
agents:
  A: {profile: low_expressivity, face: testface.yaml}
  B: {profile: fast, face: testface.yaml}
  C: {profile: positive, face: testface.yaml}
blocks:
  - name: practice
    practice: true
    trials: [A]
  - name: main
    trials: [A, B, C]
    order: random
trial:
  duration: 1.5
  end: time
  centre_gate: {enabled: true, radius: 0.15, hold: 0.2}
questions:
  - id: agent_choice
    type: choice
    prompt: Which agent was it?
    options: agents
  - id: speed
    type: slider
    prompt: How fast did the face follow?
    min: 0
    max: 10
    ticks: [0, 5, 10]
    labels: [slow, fast]
instructions:
  start: Test session.
  end: Done.
