"""The designer's face mesh: the coarse one on software OpenGL unless --mesh-mm says."""

from __future__ import annotations

from experiment.designer.app import SOFTWARE_MESH_MM, mesh_mm, software_gl_elsewhere


def test_an_asked_mesh_is_kept():
    assert mesh_mm(4.0, software=lambda: True) == 4.0


def test_the_default_follows_the_renderer():
    assert mesh_mm(None, software=lambda: True) == SOFTWARE_MESH_MM
    assert mesh_mm(None, software=lambda: False) is None


def test_the_probe_answers_from_a_child_process():
    # this machine's answer depends on its GL (llvmpipe here, a GPU elsewhere): a bool
    # either way, and no OpenGL context is made in the test process
    assert software_gl_elsewhere() in (True, False)
