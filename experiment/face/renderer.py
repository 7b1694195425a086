"""``FaceRenderer``: draws a :class:`FaceModel` with moderngl into the bound framebuffer.

One code path for every target: a PsychoPy window (see :mod:`psychopy_stim`),
a headless EGL context (:mod:`headless`) or any moderngl framebuffer. At
construction the mesh, the baked displacement fields (a float texture) and the
static skin matrices go to the GPU once; :meth:`draw` then uploads only the
eight C values, the head pose and (when they change) the camera matrices.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, cast

import moderngl
import numpy as np
import numpy.typing as npt

from experiment.face import camera
from experiment.face.blend import UPPER_BAND
from experiment.face.expression_pose import ExpressionPositions, compose_pose, with_gaze
from experiment.face.eyes import LID_FOLLOW, EyeState, check_eyes, lid_travel, margin_contact
from experiment.face.mesh import EYE, PARTS
from experiment.face.model import FaceModel, check_c
from experiment.face.shaders import GROUPS, feedback_source, fragment_source, vertex_source
from experiment.vocabulary import EMOTIONS

if TYPE_CHECKING:
    from experiment.face.mesh import FaceMesh

#: What a uniform takes: a float or a vector of them.
UniformValue = float | tuple[float, ...]

#: Shading groups whose surfaces are closed (back faces never show): the head, the eyeballs.
CLOSED = (0, 1)

#: The 12 vec4 vertex attributes holding E and dN (see shaders.BLEND_FUNCTIONS).
BLEND_ATTRIBUTES = tuple(f"a_b{k}" for k in range(12))


def srgb_to_linear(c: npt.ArrayLike) -> tuple[float, float, float]:
    c = np.asarray(c, dtype=np.float64)
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    r, g, b = (float(x) for x in lin)
    return (r, g, b)


def restore_framebuffer(ctx: moderngl.Context, previous: moderngl.Framebuffer | None) -> None:
    """Bind ``previous`` again, or the default framebuffer if it is gone (released or None)."""
    if isinstance(previous, moderngl.Framebuffer):
        previous.use()
    else:
        ctx.detect_framebuffer(0).use()


def face_ranges(mesh: FaceMesh) -> list[tuple[int, int]]:
    """(first index, index count) of each shading group in the index buffer.

    The mesh stores its triangles part after part, in the order of ``shaders.GROUPS``.
    """
    tri_part = (
        np.searchsorted(
            [mesh.part_ranges[name][0] for name, _ in PARTS], mesh.faces[:, 0], side="right"
        )
        - 1
    )
    names = [name for name, _ in PARTS]
    out = []
    for _, parts in GROUPS:
        ids = [names.index(p) for p in parts]
        rows = np.flatnonzero(np.isin(tri_part, ids))
        if len(rows) == 0 or rows[-1] - rows[0] + 1 != len(rows):
            raise ValueError(f"the triangles of {parts} are not contiguous")  # pragma: no cover
        out.append((int(rows[0]) * 3, len(rows) * 3))
    return out


def _uniform(prog: moderngl.Program, name: str) -> moderngl.Uniform:
    """``prog[name]``, a uniform: every name this module looks up is declared ``uniform``."""
    return cast(moderngl.Uniform, prog[name])


def _optional_uniform(prog: moderngl.Program, name: str) -> moderngl.Uniform | None:
    """``prog.get(name, None)``: the uniform, or None where the compiler dropped it."""
    return cast("moderngl.Uniform | None", prog.get(name, None))


def _mat4_bytes(m: np.ndarray) -> bytes:
    """A (4, 4) matrix as GLSL expects it (column-major)."""
    return np.ascontiguousarray(m, dtype="f4").T.tobytes()


#: The transform-feedback objects, made on the first ``feedback`` call.
_Feedback = tuple[
    moderngl.Program,
    moderngl.VertexArray,
    moderngl.Buffer,
    moderngl.Framebuffer,
    moderngl.Renderbuffer,
]


class FaceRenderer:
    """Draw one face: ``draw(c, pose, view)`` renders into the bound framebuffer and viewport."""

    def __init__(self, ctx: moderngl.Context, face: FaceModel, *, blend: bool = True):
        self.ctx = ctx
        self.face = face
        self.blend = blend
        mesh = face.mesh
        n = len(mesh.positions)
        self._n = n
        attrs = np.concatenate(
            [
                mesh.positions,
                mesh.normals,
                mesh.masks,
                np.concatenate([mesh.aux, mesh.material[:, None].astype(np.float32)], axis=1),
            ],
            axis=1,
        ).astype("f4")
        self._vbo = ctx.buffer(attrs.tobytes())
        self._ibo = ctx.buffer(mesh.faces.astype("u4").tobytes())
        content: list[tuple[moderngl.Buffer | str, ...]] = [
            (self._vbo, "3f 3f 4f 4f", "a_pos", "a_nrm", "a_mask", "a_aux")
        ]
        self._blend_vbo: moderngl.Buffer | None = None
        if blend:
            self._blend_vbo = ctx.buffer(self._blend_data().tobytes())
            content.append((self._blend_vbo, " ".join(["4f"] * 12), *BLEND_ATTRIBUTES))
        # one program per shading group, each drawing its own range of the index buffer
        vs = vertex_source(blend)
        self._groups: list[tuple[moderngl.Program, moderngl.VertexArray, int, int]] = []
        ranges = face_ranges(mesh)
        for material, (first, count) in zip((m for m, _ in GROUPS), ranges, strict=True):
            prog = ctx.program(vertex_shader=vs, fragment_shader=fragment_source(material))
            vao = ctx.vertex_array(prog, content, self._ibo, index_element_size=4, skip_errors=True)
            self._groups.append((prog, vao, first, count))
        self.programs = [g[0] for g in self._groups]
        # per draw: the C uniforms (None where the compiler dropped them), vao, range,
        # and whether back faces may be culled (closed surfaces: the head, the eyeballs)
        self._draws = [
            (
                _optional_uniform(prog, "u_c_lo"),
                _optional_uniform(prog, "u_c_hi"),
                vao,
                first,
                count,
                mat in CLOSED,
            )
            for (prog, vao, first, count), (mat, _) in zip(self._groups, GROUPS, strict=True)
        ]
        # per draw, per program: the region factors, the gaze/blink and the lid travel
        self._frame_uniforms = [
            tuple(
                _optional_uniform(prog, name) for name in ("u_region_s", "u_gaze", "u_lid_travel")
            )
            for prog in self.programs
        ]
        # per program: how far the lips part as shown (the closed slit's crease fades),
        # from each table's gap between the inner lip midpoints
        self._open_uniforms = [_optional_uniform(prog, "u_mouth_open") for prog in self.programs]
        fi = face.rig.fp_index
        e = face.baked.displacements
        self._gap = (e[:, fi["2.2"], 1] - e[:, fi["2.3"], 1]).astype(np.float64)
        # per program: the four wrinkle matrices (scaled per channel by the blend rule)
        self._wrinkle_uniforms = [
            tuple(_optional_uniform(prog, f"u_wr_{k}") for k in "abcd") for prog in self.programs
        ]
        self._wr = np.asarray(face.baked.wrinkles, np.float64).T  # channel x emotion
        # the 64 entries of u_wr_a..d in upload order (each mat4 column-major) and the
        # channel (row of _wr) of each, so a per-channel scaling is one product
        rows, cols = np.meshgrid(np.arange(4), np.arange(4), indexing="xy")
        order = [(r0 + rows.ravel(), c0 + cols.ravel()) for r0 in (0, 4) for c0 in (0, 4)]
        self._wr_rows = np.concatenate([r for r, _ in order])
        self._wr_upload = self._wr[self._wr_rows, np.concatenate([c for _, c in order])].astype(
            np.float32
        )
        # per program: the skin drives (blush, pallor, upper-lid travel l, r), whose lid
        # rows follow the rule's eye factor (the eyeball's shadow under the shown lid)
        self._skin_uniforms = [
            tuple(_optional_uniform(prog, f"u_sk_{k}") for k in "ab") for prog in self.programs
        ]
        sk = np.zeros((4, len(EMOTIONS)))
        sk[0] = face.baked.blush
        sk[1] = face.baked.pallor
        sk[2:4] = self._lid_travel()
        sk_rows = np.concatenate([rows.ravel()] * 2)
        upload = sk[sk_rows, np.concatenate([c0 + cols.ravel() for c0 in (0, 4)])]
        lid = sk_rows >= 2
        self._sk_fixed = np.where(lid, 0.0, upload).astype(np.float32)
        self._sk_lid = np.where(lid, upload, 0.0).astype(np.float32)
        self._feedback: _Feedback | None = None
        # the tables' head pose and gaze, blended per frame in draw (a few microseconds)
        self._positions = ExpressionPositions.of(face.tables, face.blend_rule)
        self._positions_c: list[float] | None = None  # the C of _positions_at
        self._positions_at = self._positions.at([0.0] * len(EMOTIONS))
        self._set_static_uniforms()
        self._last_camera: tuple[str, float] | None = None
        self._last_pose: tuple[float, float, float] | None = None
        self._last_c: np.ndarray | None = None
        self._last_s: tuple[float, float, float] = (1.0, 1.0, 1.0)
        self._last_t = np.ones(len(self._wr))
        self._last_frame: tuple | None = None

    # -- setup -------------------------------------------------------------
    def _blend_data(self) -> np.ndarray:
        """(n, 48) float32: E_0, dN_0, E_1, dN_1, ... per vertex (the 12 vec4 attributes)."""
        b = self.face.baked
        data = np.empty((self._n, len(EMOTIONS), 6), np.float32)
        data[:, :, :3] = np.transpose(b.displacements, (1, 0, 2))
        data[:, :, 3:] = np.transpose(b.normal_deltas, (1, 0, 2))
        return data.reshape(self._n, 48)

    def _set(self, name: str, value: UniformValue) -> None:
        for prog in self.programs:
            if name in prog:
                _uniform(prog, name).value = value

    def _write(self, name: str, data: bytes) -> None:
        for prog in self.programs:
            if name in prog:
                _uniform(prog, name).write(data)

    def _set_static_uniforms(self) -> None:
        face = self.face
        prm = face.params
        lm = face.mesh.landmarks
        self._set("u_skin", srgb_to_linear(prm.skin.tone))
        self._set("u_lip", srgb_to_linear(prm.skin.lip_tone))
        self._set("u_iris", srgb_to_linear(prm.eyes.iris))
        self._set("u_sclera", srgb_to_linear(prm.eyes.sclera))
        self._set("u_brow", srgb_to_linear(prm.brows.colour))
        self._set("u_hair", srgb_to_linear(prm.hair.colour))
        self._set("u_hair_style", (prm.geometry.hair_volume, prm.geometry.hair_length))
        self._set("u_rough", float(prm.skin.roughness))
        self._set("u_beard", float(prm.skin.beard))
        self._set("u_gains", (prm.skin.blush, prm.skin.pallor, prm.skin.wrinkles))
        self._set("u_eye", (*(float(x) for x in lm.eye_left), float(lm.eye_radius)))
        self._set(
            "u_mouth",
            (
                float(lm.mouth_y),
                float(lm.mouth_half_width),
                float(lm.lip_front_z),
                float(lm.nose_tip[1]),
            ),
        )
        from experiment.face.head import lip_heights

        self._set("u_lips", lip_heights(prm.geometry))
        self._set(
            "u_brows",
            (
                prm.brows.thickness,
                prm.brows.density,
                float(face.mesh.lid_shape.upper_peak),
                prm.eyes.iris_size,
            ),
        )
        self._set("u_pivot", tuple(float(x) for x in lm.head_pivot))
        self._set("u_neck", (lm.neck_base_y + 3.5, -9.0))
        self._set("u_pose", (0.0, 0.0, 0.0))
        self._set("u_region_y", (float(lm.eye_left[1]), *UPPER_BAND))
        shape = face.mesh.lid_shape
        self._set("u_lid_a", (shape.medial, shape.lateral, shape.medial_elev, shape.lateral_elev))
        peaks = (shape.upper_peak, shape.upper_peak_az, shape.lower_peak, shape.lower_peak_az)
        self._set("u_lid_b", peaks)
        self._set("u_lid_contact", margin_contact(lm))
        self._set("u_region_s", (1.0, 1.0, 1.0))
        self._set("u_gaze", (0.0, 0.0, 0.0, LID_FOLLOW))
        self._set("u_lid_travel", (0.0, 0.0, 0.0, 0.0))
        # the skin drives (fragment shader) are in both programs
        self._write_wrinkles(np.ones(len(self._wr)))
        self._write_skin(1.0)
        self._set("u_c_lo", (0.0, 0.0, 0.0, 0.0))
        self._set("u_c_hi", (0.0, 0.0, 0.0, 0.0))

    def _write_wrinkles(self, t: np.ndarray) -> None:
        """Upload the wrinkle drives, channel k's row scaled by ``t[k]``, as ``u_wr_a..d``.

        ``u_wr_a`` holds channels 0-3 from emotions 0-3, ``u_wr_b`` channels 0-3 from
        emotions 4-7, ``u_wr_c`` and ``u_wr_d`` channels 4-7 likewise.
        """
        data = (self._wr_upload * t[self._wr_rows].astype(np.float32)).tobytes()
        for uniforms in self._wrinkle_uniforms:
            for k, u in enumerate(uniforms):
                if u is not None:
                    u.write(data[64 * k : 64 * (k + 1)])

    def _write_skin(self, eye_factor: float) -> None:
        """Upload the skin drives as ``u_sk_a`` (emotions 0-3) and ``u_sk_b`` (4-7), the
        upper-lid travel rows scaled by the blend rule's eye factor."""
        raw = (self._sk_fixed + self._sk_lid * np.float32(eye_factor)).tobytes()
        for uniforms in self._skin_uniforms:
            for k, u in enumerate(uniforms):
                if u is not None:
                    u.write(raw[64 * k : 64 * (k + 1)])

    def _lid_travel(self) -> np.ndarray:
        """Upper-lid travel (degrees, positive = closing) of each emotion, left and right."""
        lm = self.face.mesh.landmarks
        out = np.zeros((2, len(EMOTIONS)))
        for i, emotion in enumerate(EMOTIONS):
            values = self.face.tables[emotion].values
            for row, fap in ((0, 19), (1, 20)):
                cm = values.get(fap, 0.0) * self.face.fapu.IRISD
                out[row, i] = math.degrees(cm / lm.lid_outer)
        return out

    # -- drawing -------------------------------------------------------------
    def _camera(self, view: str) -> None:
        vp = self.ctx.viewport
        aspect = (vp[2] / vp[3]) if vp and vp[3] else 1.0
        key = (view, round(aspect, 6))
        if key != self._last_camera:
            self._write("u_view", _mat4_bytes(camera.view_matrix(view)))
            self._write("u_proj", _mat4_bytes(camera.projection(aspect)))
            self._last_camera = key

    def _pose(self, pose: tuple[float, float, float] | None) -> None:
        key = (0.0, 0.0, 0.0) if pose is None else tuple(float(a) for a in pose)
        if key != self._last_pose:
            if not all(math.isfinite(a) for a in key) or len(key) != 3:
                raise ValueError(f"pose must be three finite angles in radians, found {pose!r}")
            self._set("u_pose", key)
            self._last_pose = key

    def _frame(self, c: np.ndarray, eyes: EyeState) -> None:
        """Upload the blend rule's region and wrinkle factors, the lips' opening, the
        gaze/blink and the shown lid travel.

        Each is uploaded only when it changed since the last draw.
        """
        if self._last_c is None or not np.array_equal(c, self._last_c):
            if c.any():
                s, t = self.face.blender.factors(c)  # c passed check_c in draw
            else:
                s, t = np.ones(3), np.ones(len(self._wr))
            self._last_c = c.copy()
            s0, s1, s2 = (float(x) for x in s)
            opening = max(s2 * float(self._gap @ c), 0.0)
            for u_open in self._open_uniforms:
                if u_open is not None:
                    u_open.value = opening
            if s1 != self._last_s[1]:
                # the eyeball's shadow follows the lid as shown: s_eyes x sum C_i travel_i
                self._write_skin(s1)
            self._last_s = (s0, s1, s2)
            if not np.array_equal(t, self._last_t):
                # the shader drives channel k by clamp(W C)_k: scaling row k by t_k shows
                # the rule's drive t_k (W C)_k
                self._write_wrinkles(t)
                self._last_t = t
        key = (self._last_s, eyes, self._last_c.tobytes() if eyes.active else None)
        if key == self._last_frame:
            return
        self._last_frame = key
        gaze = (math.radians(eyes.yaw), math.radians(eyes.pitch), eyes.blink, LID_FOLLOW)
        travel = lid_travel(self.face, c) if eyes.active else (0.0, 0.0, 0.0, 0.0)
        for u_s, u_gaze, u_travel in self._frame_uniforms:
            if u_s is not None:
                u_s.value = self._last_s
            if u_gaze is not None:
                assert u_travel is not None  # declared with u_gaze in every program
                u_gaze.value = gaze
                u_travel.value = travel

    def draw(
        self,
        c: np.ndarray,
        pose: tuple[float, float, float] | None = None,
        view: str = "front",
        *,
        blink: float = 0.0,
        gaze: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        """Draw the face for activations ``c`` (8 floats, EMOTIONS order) and head ``pose``.

        ``pose`` is (pitch, yaw, roll) in radians: positive pitch looks down, positive
        yaw turns to the face's left, positive roll tilts towards its right shoulder; the
        expressions' head pose for ``c`` (``expression_pose``) is added to it.
        ``blink`` in [0, 1] closes both upper lids (fully at 1, from wherever the
        expression holds them); ``gaze`` is (yaw, pitch) of both eyeballs in degrees
        (positive yaw towards the face's left, positive pitch down; the upper lids follow
        the pitch a little); the expressions' gaze for ``c`` (their eyeball FAPs) is added
        to it, clamped to +-45 deg. The defaults draw exactly the face without these
        channels.
        """
        c = check_c(c)
        if not self.blend and np.any(c != 0.0):
            raise ValueError("a static renderer draws only the neutral face (C = 0)")
        cl = c.tolist()
        lo = (cl[0], cl[1], cl[2], cl[3])
        hi = (cl[4], cl[5], cl[6], cl[7])
        # the expressions' gaze and head pose (functions of C: replay draws them again) on
        # the caller's; computed again only when C changed
        if cl != self._positions_c:
            self._positions_at = self._positions.at(cl)
            self._positions_c = cl
        expression_pose, expression_gaze = self._positions_at
        self._frame(c, with_gaze(check_eyes(blink, gaze), expression_gaze))
        self._pose(compose_pose(pose, expression_pose))
        self._camera(view)
        ctx = self.ctx
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.front_face = "ccw"
        ctx.cull_face = "back"
        for u_lo, u_hi, vao, first, count, closed in self._draws:
            if u_lo is not None:
                assert u_hi is not None  # declared with u_c_lo in every program
                u_lo.value = lo
                u_hi.value = hi
            if closed:
                ctx.enable(moderngl.CULL_FACE)
            else:
                ctx.disable(moderngl.CULL_FACE)
            vao.render(moderngl.TRIANGLES, vertices=count, first=first)
        ctx.disable(moderngl.CULL_FACE)

    # -- checking ------------------------------------------------------------
    def feedback(
        self, c: np.ndarray, *, blink: float = 0.0, gaze: tuple[float, float] = (0.0, 0.0)
    ) -> tuple[np.ndarray, np.ndarray]:
        """The blended (positions, normals) as the GPU computes them (transform feedback)."""
        c = check_c(c)
        eyes = self._positions.eyes(c.tolist(), check_eyes(blink, gaze))  # as draw shows them
        if self._feedback is None:
            prog = self.ctx.program(vertex_shader=feedback_source(), varyings=("tf_pos", "tf_nrm"))
            vao = self.ctx.vertex_array(
                prog,
                [
                    (self._vbo, "3f 3f 16x 4f", "a_pos", "a_nrm", "a_aux"),
                    (self._blend_vbo, " ".join(["4f"] * 12), *BLEND_ATTRIBUTES),
                ],
            )
            out = self.ctx.buffer(reserve=self._n * 6 * 4)
            # a complete framebuffer must be bound for the draw call, even with the
            # rasteriser discarding everything (a headless context has no default one)
            rb = self.ctx.renderbuffer((1, 1))
            fbo = self.ctx.framebuffer([rb])
            self._feedback = (prog, vao, out, fbo, rb)
            self._set_feedback_static(prog)
        prog, vao, out, fbo, _ = self._feedback
        s = self.face.region_scales(c) if c.any() else np.ones(3)
        _uniform(prog, "u_region_s").value = tuple(float(x) for x in s)
        _uniform(prog, "u_gaze").value = (
            math.radians(eyes.yaw),
            math.radians(eyes.pitch),
            eyes.blink,
            LID_FOLLOW,
        )
        _uniform(prog, "u_lid_travel").value = lid_travel(self.face, c)
        _uniform(prog, "u_c_lo").value = tuple(float(x) for x in c[:4])
        _uniform(prog, "u_c_hi").value = tuple(float(x) for x in c[4:])
        previous = self.ctx.fbo
        fbo.use()
        vao.transform(out, moderngl.POINTS, vertices=self._n)
        restore_framebuffer(self.ctx, previous)
        data = np.frombuffer(out.read(), dtype="f4").reshape(self._n, 6)
        return data[:, :3].copy(), data[:, 3:].copy()

    def _set_feedback_static(self, prog: moderngl.Program) -> None:
        lm = self.face.mesh.landmarks
        shape = self.face.mesh.lid_shape
        _uniform(prog, "u_region_y").value = (float(lm.eye_left[1]), *UPPER_BAND)
        _uniform(prog, "u_eye").value = (*(float(x) for x in lm.eye_left), float(lm.eye_radius))
        _uniform(prog, "u_lid_contact").value = margin_contact(lm)
        _uniform(prog, "u_lid_a").value = (
            shape.medial,
            shape.lateral,
            shape.medial_elev,
            shape.lateral_elev,
        )
        _uniform(prog, "u_lid_b").value = (
            shape.upper_peak,
            shape.upper_peak_az,
            shape.lower_peak,
            shape.lower_peak_az,
        )

    def release(self) -> None:
        for prog, vao, _, _ in self._groups:
            vao.release()
            prog.release()
        self._groups = []
        self._draws = []
        for obj in (self._vbo, self._ibo, self._blend_vbo):
            if obj is not None:
                obj.release()
        if self._feedback is not None:
            for part in self._feedback:
                part.release()
        self._feedback = None
        self._blend_vbo = None


__all__ = ["FaceRenderer", "EYE"]
