"""Protocol files: loading (:func:`load_protocol`) and the trial plan (:func:`make_plan`).

See ``docs/protocols.md`` for the file format.
"""

from experiment.protocol.dump import protocol_to_yaml
from experiment.protocol.load import load_protocol
from experiment.protocol.plan import Plan, PlannedBlock, PlannedTrial, make_plan
from experiment.protocol.schema import (
    Agent,
    AxisMap,
    Block,
    CentreGate,
    Constraints,
    DisplaySettings,
    InputSettings,
    Instructions,
    Monitor,
    Option,
    OscSettings,
    Protocol,
    Question,
    Scale,
    StreamSettings,
    TrialSettings,
)
from experiment.protocol.strings import Strings

__all__ = [
    "Agent",
    "AxisMap",
    "Block",
    "CentreGate",
    "Constraints",
    "DisplaySettings",
    "InputSettings",
    "Instructions",
    "Monitor",
    "Option",
    "OscSettings",
    "Protocol",
    "Plan",
    "PlannedBlock",
    "PlannedTrial",
    "Question",
    "Scale",
    "StreamSettings",
    "Strings",
    "TrialSettings",
    "load_protocol",
    "make_plan",
    "protocol_to_yaml",
]
