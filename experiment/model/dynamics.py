"""The paper's attack/decay rule, made time-based.

Per frame at 60 Hz the paper moves each activation towards its target by at
most ``inc/10`` (rising) or ``dec/10`` (falling)::

    C += clamp(T - C, -dec/10, +inc/10)

PADlab scales the limit by the elapsed time, ``rate/10 * (dt * 60)``, so the
face behaves the same at 60, 120 or 144 Hz and across a dropped frame. At
``dt = 1/60`` the factor ``dt * 60`` is exactly 1.0 in float64, so the limits
are bit-identical to the paper's. When the target is within reach the value
is set to the target itself, so it never overshoots (the literal rule's
``C + (T - C)`` can land one ulp beyond T).
"""

from __future__ import annotations

import numba


@numba.njit(cache=True, nogil=True, inline="always")
def approach(c: float, target: float, inc: float, dec: float, dt: float) -> float:
    """One step of ``c`` towards ``target`` over ``dt`` seconds."""
    frames = dt * 60.0
    up = inc / 10.0 * frames
    down = dec / 10.0 * frames
    delta = target - c
    if delta > up:
        return c + up
    if delta < -down:
        return c - down
    return target


def frames_to_apex(rate: float) -> float:
    """Frames at 60 Hz to go from 0 to 1 at ``rate`` (the paper's ``10 / rate``)."""
    return 10.0 / rate
