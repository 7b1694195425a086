"""The designer's face mesh: the coarse one on software OpenGL unless --mesh-mm says."""

from __future__ import annotations

from experiment.designer.app import SOFTWARE_MESH_MM, mesh_mm
from experiment.replay.render import software_gl


def test_an_asked_mesh_is_kept():
    assert mesh_mm(4.0) == 4.0


def test_the_default_follows_the_renderer():
    # the probe runs in a child process; its answer must agree with this process's own
    assert mesh_mm(None) == (SOFTWARE_MESH_MM if software_gl() else None)
