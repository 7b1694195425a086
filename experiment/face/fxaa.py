"""FXAA: an edge-smoothing pass over a small square before it is scaled up.

The scaled face of software OpenGL (:class:`~experiment.face.offscreen.ScaledFaceStim`)
is drawn without multisampling; magnified, its silhouette shows as a staircase.
:class:`Fxaa` runs the classic fast approximate antialiasing filter (after
T. Lottes' FXAA, the "PC" variant) over the square: one cheap pass over its
pixels, edges blended along their direction, flat areas unchanged.
"""

from __future__ import annotations

from typing import Any

_VERTEX = """
#version 330
out vec2 uv;
void main() {
    vec2 p = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
"""

_FRAGMENT = """
#version 330
uniform sampler2D image;
uniform vec2 texel;
in vec2 uv;
out vec4 colour;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
    vec3 nw = texture(image, uv + vec2(-1.0, -1.0) * texel).rgb;
    vec3 ne = texture(image, uv + vec2(1.0, -1.0) * texel).rgb;
    vec3 sw = texture(image, uv + vec2(-1.0, 1.0) * texel).rgb;
    vec3 se = texture(image, uv + vec2(1.0, 1.0) * texel).rgb;
    vec3 m = texture(image, uv).rgb;
    float lnw = luma(nw), lne = luma(ne), lsw = luma(sw), lse = luma(se), lm = luma(m);
    float lo = min(lm, min(min(lnw, lne), min(lsw, lse)));
    float hi = max(lm, max(max(lnw, lne), max(lsw, lse)));
    vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), (lnw + lsw) - (lne + lse));
    float reduce = max((lnw + lne + lsw + lse) * 0.25 * 0.125, 1.0 / 128.0);
    float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2(-8.0), vec2(8.0)) * texel;
    vec3 a = 0.5 * (texture(image, uv + dir * (1.0 / 3.0 - 0.5)).rgb
                    + texture(image, uv + dir * (2.0 / 3.0 - 0.5)).rgb);
    vec3 b = a * 0.5 + 0.25 * (texture(image, uv - dir * 0.5).rgb
                               + texture(image, uv + dir * 0.5).rgb);
    float lb = luma(b);
    colour = vec4((lb < lo || lb > hi) ? a : b, 1.0);
}
"""


class Fxaa:
    """The pass on ``ctx``: :meth:`apply` reads a texture, writes the bound framebuffer."""

    def __init__(self, ctx: Any):
        self.program = ctx.program(vertex_shader=_VERTEX, fragment_shader=_FRAGMENT)
        self.vao = ctx.vertex_array(self.program, [])

    def apply(self, texture: Any) -> None:
        """Filter ``texture`` (linear filtering) into the current framebuffer and viewport."""
        import moderngl

        w, h = texture.size
        texture.use(0)
        self.program["image"].value = 0
        self.program["texel"].value = (1.0 / w, 1.0 / h)
        self.vao.render(moderngl.TRIANGLE_STRIP, vertices=4)

    def release(self) -> None:
        self.vao.release()
        self.program.release()
