"""The face's drawing chosen from the GL renderer string and the protocol's display keys."""

from __future__ import annotations

from dataclasses import replace

import pytest

from experiment.app.facedraw import (
    MSAA_SAMPLES,
    SOFTWARE_MESH_MM,
    SOFTWARE_RENDER_PX,
    FaceDrawing,
    choose,
    is_software,
)
from experiment.protocol.schema import DisplaySettings

LLVMPIPE = "llvmpipe (LLVM 15.0.6, 256 bits)"
GPU = "NVIDIA H100 80GB HBM3/PCIe/SSE2"


@pytest.mark.parametrize(
    ("renderer", "soft"),
    [
        (LLVMPIPE, True),
        ("softpipe", True),
        ("Software Rasterizer", True),
        ("Mesa swrast", True),
        (GPU, False),
        ("AMD Radeon RX 6600 (radeonsi)", False),
        ("", False),
    ],
)
def test_software_renderers_are_recognised(renderer, soft):
    assert is_software(renderer) is soft


def test_auto_is_reduced_on_software_and_full_on_a_gpu():
    soft = choose(LLVMPIPE, DisplaySettings())
    assert (soft.render_px, soft.mesh_mm) == (SOFTWARE_RENDER_PX, SOFTWARE_MESH_MM)
    assert soft.reason == "software OpenGL (llvmpipe): reduced"
    gpu = choose(GPU, DisplaySettings())
    assert (gpu.render_px, gpu.mesh_mm) == (None, None)
    assert gpu.describe(800) == {
        "render_px": 800,
        "square_px": 800,
        "scaled": False,
        "mesh_mm": None,
        "samples": 0,
        "fxaa": False,
        "reason": "hardware OpenGL: full resolution",
    }


def test_the_protocol_overrides_the_choice():
    full = choose(LLVMPIPE, replace(DisplaySettings(), face_resolution="full"))
    assert (full.render_px, full.mesh_mm) == (None, SOFTWARE_MESH_MM)
    assert full.reason.endswith("; the rest reduced for software OpenGL")
    set_px = choose(GPU, replace(DisplaySettings(), face_resolution=300, face_mesh=3.0))
    assert (set_px.render_px, set_px.mesh_mm) == (300, 3.0)
    assert set_px.describe(600)["scaled"] is True


def test_session_json_says_how_a_scaled_square_was_multisampled():
    soft = choose(LLVMPIPE, DisplaySettings())
    assert (soft.samples, soft.describe(413)["samples"]) == (0, 0)  # face_smoothing: none
    msaa = choose(LLVMPIPE, replace(DisplaySettings(), face_smoothing="msaa4"))
    assert (msaa.samples, msaa.fxaa, msaa.describe(413)["samples"]) == (MSAA_SAMPLES, False, 4)
    # an unscaled face has no offscreen square: no samples, whatever the drawing holds
    assert FaceDrawing(None, None, "full", samples=4).describe(413)["samples"] == 0
    assert FaceDrawing(128, 6.0, "set", samples=4).describe(413)["samples"] == 4


def test_session_json_says_whether_a_scaled_square_was_edge_smoothed():
    soft = choose(LLVMPIPE, DisplaySettings())
    assert soft.fxaa is False and soft.describe(413)["fxaa"] is False
    fxaa = choose(LLVMPIPE, replace(DisplaySettings(), face_smoothing="fxaa"))
    assert (fxaa.fxaa, fxaa.samples, fxaa.describe(413)["fxaa"]) == (True, 0, True)
    assert FaceDrawing(None, None, "full", fxaa=True).describe(413)["fxaa"] is False
    assert FaceDrawing(128, 6.0, "set", fxaa=True).describe(413)["fxaa"] is True
