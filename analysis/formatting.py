"""Numbers for people, shared by the terminal table and the HTML report."""

from __future__ import annotations

import math

import numpy as np


def fmt(value: float | int | None) -> str:
    """3 decimals, scientific below 0.001 (p values); an en dash for None or NaN."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, (int, np.integer)):
        return str(value)
    v = float(value)
    return f"{v:.2e}" if v != 0 and abs(v) < 1e-3 else f"{v:.3f}"
