"""The simulated participant: synthetic exploration and observer-like answers."""

from experiment.simulate.participant import SimSettings, SimulatedParticipant, SimulatedStick

__all__ = ["SimSettings", "SimulatedParticipant", "SimulatedStick"]
