"""PADlab analysis: session folders in, recognition statistics, figures and a report out.

Never imports psychopy, moderngl or hid: it works on any folder that follows
the data contract (docs/analysis.md). Typical use::

    import analysis
    study = analysis.load("data/replication_2008")
    results = analysis.analyse(study)
    print(analysis.recognition_text(results))
    analysis.write_outputs(results, "out/")
"""

from analysis.dimensions import d_prime, dimension_table
from analysis.errors import DataError
from analysis.fit import fit_emotion, fit_profile
from analysis.load import ANALYSIS_COLUMNS, Study, find_sessions, load
from analysis.outputs import recognition_report, recognition_text, write_outputs
from analysis.pipeline import Results, analyse
from analysis.question import Choice, resolve_choice
from analysis.readers import Question
from analysis.recognition import (
    answer_table,
    by_participant,
    confusion,
    hit_table,
    hu_tests,
    kappa,
    row_percent,
    unbiased_hit_rate,
)

__all__ = [
    "ANALYSIS_COLUMNS",
    "Choice",
    "DataError",
    "Question",
    "Results",
    "Study",
    "analyse",
    "answer_table",
    "by_participant",
    "confusion",
    "d_prime",
    "dimension_table",
    "find_sessions",
    "fit_emotion",
    "fit_profile",
    "hit_table",
    "hu_tests",
    "kappa",
    "load",
    "recognition_report",
    "recognition_text",
    "resolve_choice",
    "row_percent",
    "unbiased_hit_rate",
    "write_outputs",
]
