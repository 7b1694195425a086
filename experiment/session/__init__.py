"""The PsychoPy session runner: window, frame loop, centre gate, questions, events."""
