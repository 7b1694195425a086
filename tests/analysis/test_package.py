"""Package-level guarantees: no runtime imports, contract constants agree with experiment."""

from __future__ import annotations

import subprocess
import sys

from analysis import contract


def test_import_analysis_loads_no_psychopy_moderngl_or_hid():
    code = (
        "import sys, analysis, analysis.pipeline, analysis.plots, analysis.report, "
        "analysis.cli, analysis.synthetic, analysis.fit\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in "
        "('psychopy', 'moderngl', 'hid', 'pyglet'))\n"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_contract_constants_agree_with_the_runtime():
    from experiment.model.pad import EMOTIONS, load_corners
    from experiment.record import EVENT_COLUMNS, FRAME_COLUMNS, TRIAL_COLUMNS

    assert contract.FRAME_COLUMNS + contract.LIFE_COLUMNS == FRAME_COLUMNS
    assert contract.TRIAL_COLUMNS == TRIAL_COLUMNS
    assert contract.EVENT_COLUMNS == EVENT_COLUMNS
    assert contract.EMOTIONS == EMOTIONS
    signs = [tuple(int(v) for v in row) for row in (load_corners().vectors > 0) * 2 - 1]
    assert signs == list(contract.CORNER_SIGNS)
