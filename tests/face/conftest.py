"""Fixtures for the face tests: a coarse face (fast to build and to draw) and the regen flag.

Reference images under ``tests/face/reference/`` are regenerated only on request:
``PADLAB_REGEN_REFERENCE=1 pytest tests/face`` or ``pytest tests/face --regen-reference``.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # face_helpers, imported by name

from face_helpers import COARSE_MM  # noqa: E402


def pytest_addoption(parser):
    parser.addoption(
        "--regen-reference",
        action="store_true",
        default=False,
        help="rewrite the face reference images instead of comparing with them",
    )


@pytest.fixture(scope="session")
def regen_reference(request) -> bool:
    opt = False
    try:
        opt = bool(request.config.getoption("--regen-reference"))
    except ValueError:  # the option is registered only when tests/face is given on the command line
        opt = False
    return opt or os.environ.get("PADLAB_REGEN_REFERENCE", "") not in ("", "0")


@pytest.fixture(scope="session")
def coarse_face():
    from experiment.face import load_face

    return load_face("default", resolution_mm=COARSE_MM)


@pytest.fixture(scope="session")
def coarse_rig(coarse_face):
    return coarse_face.rig
