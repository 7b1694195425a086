"""GLSL sources of the face renderer (GLSL 3.30 core).

Vertex stage: ``v = v0 + sum_i C_i E_i`` and ``n = normalize(n0 + sum_i C_i dN_i)``
with E and dN read from 12 vec4 vertex attributes (48 floats per vertex: E_0,
dN_0, E_1, dN_1, ...; with the 4 base attributes that is the 16 every OpenGL
3.3 implementation must offer); an emotion with C_i = 0 is skipped, so C = 0
gives the neutral vertex exactly. Then the head pose (a rotation about the top of the
neck, fading out down the neck) and the camera. The wrinkle, blush, pallor and
lid-shadow drives are ``clamp(M C)`` with matrices uploaded once at load.

Fragment stage: physically inspired skin (wrapped diffuse with a red
subsurface tint at the terminator, two specular lobes with Fresnel), hair,
brows, lips, eyes (iris, pupil, limbus, corneal highlight), teeth and the
mouth interior, plus blush, pallor and normal-perturbing wrinkles.
"""

from __future__ import annotations


def _blend_functions() -> str:
    """GLSL for the blend, unrolled: emotion k's 6 floats are components 6k..6k+5 of the
    12 vec4 attributes a_b0..a_b11 (no arrays or loops: cheap when C_k = 0)."""
    comp = "xyzw"

    def f(j: int) -> str:
        return f"a_b{j // 4}.{comp[j % 4]}"

    lines = [
        "// E_k (xyz) then dN_k (xyz) for the 8 emotions: 48 floats in 12 vec4 attributes",
        "in vec4 " + ", ".join(f"a_b{k}" for k in range(12)) + ";",
        "uniform vec4 u_c_lo;            // C for emotions 0-3",
        "uniform vec4 u_c_hi;            // C for emotions 4-7",
        "",
        "uniform vec3 u_region_s;        // blend-rule factors: upper face, eyes, lower face",
        "uniform vec3 u_region_y;        // eye line y, the upper-face band (rest y above it)",
        "",
        "// the vertex's mix of the region factors (experiment.face.blend.vertex_regions)",
        "float region_scale(vec3 p0, float material) {",
        "    if (material > 0.5 && material < 2.5) return u_region_s.y;   // eyeballs, lids",
        "    float up = smoothstep(u_region_y.y, u_region_y.z, p0.y - u_region_y.x);",
        "    if (material > 2.5) up = 0.0;                                // teeth, tongue",
        "    return mix(u_region_s.z, u_region_s.x, up);",
        "}",
        "",
        "void blend(in vec3 p0, in vec3 n0, in float material, out vec3 p, out vec3 n) {",
        "    vec3 d = vec3(0.0);",
        "    vec3 dn = vec3(0.0);",
        "    bool moved = false;",
    ]
    for k in range(8):
        c = f"u_c_lo.{comp[k]}" if k < 4 else f"u_c_hi.{comp[k - 4]}"
        j = 6 * k
        e = ", ".join(f(j + i) for i in range(3))
        d = ", ".join(f(j + 3 + i) for i in range(3))
        lines += [
            f"    if ({c} != 0.0) {{",
            f"        d += {c} * vec3({e});",
            f"        dn += {c} * vec3({d});",
            "        moved = true;",
            "    }",
        ]
    lines += [
        "    if (moved) {",
        "        float s = region_scale(p0, material);",
        "        p = p0 + s * d;",
        "        n = normalize(n0 + s * dn);",
        "    } else {",
        "        p = p0;",
        "        n = n0;",
        "    }",
        "}",
    ]
    return "\n".join(lines) + "\n"


BLEND_FUNCTIONS = _blend_functions()

EYE_FUNCTIONS = """
// The living-head channels (experiment.face.eyes is the CPU reference): gaze rotates the
// eyeballs, the upper lids follow the pitch a little and close over the eyeball on a blink.
uniform vec4 u_gaze;        // yaw (rad, + = face's left), pitch (rad, + = down), blink, follow
uniform vec4 u_lid_travel;  // shown lid travel (deg, + = closing): upper l, r, lower l, r
uniform vec4 u_lid_a;       // lid shape: medial az, lateral az, medial elev, lateral elev
uniform vec4 u_lid_b;       // upper peak elev, its az, lower peak elev, its az
uniform vec4 u_eye;         // left eye centre (xyz), eyeball radius
uniform float u_lid_contact; // deg: the two rounded margins touch this far before their lines

float lid_corner(float az) {
    float t = clamp((az - u_lid_a.x) / (u_lid_a.y - u_lid_a.x), 0.0, 1.0);
    return u_lid_a.z + (u_lid_a.w - u_lid_a.z) * t;
}
float lid_bump(float az, float peak_az, float sharp) {
    float t = az < peak_az ? (az - peak_az) / (peak_az - u_lid_a.x)
                           : (az - peak_az) / (u_lid_a.y - peak_az);
    t = clamp(abs(t), 0.0, 1.0);
    return pow(max(1.0 - pow(t, sharp), 0.0), 0.85);
}
float lid_upper(float az) {
    return lid_corner(az) + (u_lid_b.x - lid_corner(u_lid_b.y)) * lid_bump(az, u_lid_b.y, 2.0);
}
float lid_lower(float az) {
    return lid_corner(az) + (u_lid_b.z - lid_corner(u_lid_b.w)) * lid_bump(az, u_lid_b.w, 2.4);
}
// rotate v by angle a (rad) about the horizontal axis normal to the meridian plane of h,
// positive a taking h towards +y (Rodrigues with k = (-h.z, 0, h.x))
vec3 meridian_rotate(vec3 v, vec3 h, float a) {
    vec3 k = vec3(-h.z, 0.0, h.x);
    return v * cos(a) + cross(k, v) * sin(a) + k * dot(k, v) * (1.0 - cos(a));
}
// A blend of lid FAPs sums chords of rotations about the eye centre, which would pull
// the lid towards the centre and into the eyeball: each moved lid vertex goes back to its
// rest distance from the centre (single emotions at C = 1 are exact rotations already).
void lid_on_sphere(in vec3 p0, in vec4 aux, inout vec3 p) {
    if (aux.w > 1.5 && aux.w < 2.5 && p != p0) {
        vec3 c = vec3((p0.x > 0.0 ? 1.0 : -1.0) * u_eye.x, u_eye.y, u_eye.z);
        p = c + normalize(p - c) * length(p0 - c);
    }
}

void eyes(in vec3 p0, in vec4 aux, inout vec3 p, inout vec3 n) {
    float lat = p0.x > 0.0 ? 1.0 : -1.0;
    vec3 c = vec3(lat * u_eye.x, u_eye.y, u_eye.z);
    if (aux.w > 0.5 && aux.w < 1.5) {            // eyeball: pitch, then yaw
        float cp = cos(u_gaze.y), sp = sin(u_gaze.y);
        float cy = cos(u_gaze.x), sy = sin(u_gaze.x);
        mat3 rp = mat3(1.0, 0.0, 0.0,  0.0, cp, sp,  0.0, -sp, cp);
        mat3 ry = mat3(cy, 0.0, -sy,  0.0, 1.0, 0.0,  sy, 0.0, cy);
        p = c + ry * (rp * (p - c));
        n = ry * (rp * n);
    } else if (aux.w > 1.5 && aux.w < 2.5 && aux.z > 0.0) {   // upper lid
        float az = aux.y;
        float ratio = max((lid_upper(az) - lid_lower(az)) / (lid_upper(0.0) - lid_lower(0.0)), 0.0);
        float tu = lat > 0.0 ? u_lid_travel.x : u_lid_travel.y;
        float tl = lat > 0.0 ? u_lid_travel.z : u_lid_travel.w;
        float gap = (lid_upper(az) - tu * ratio) - (lid_lower(az) + tl * ratio);
        gap = max(gap - u_lid_contact, 0.0);
        float follow = clamp(u_gaze.w * degrees(u_gaze.y) * ratio, -gap, gap);
        // the lid folds rather than slides as a whole: rigid from the margin up to 35 % of
        // the way to the shell's far edge (88 deg, under the skin), fixed at that edge
        vec3 r0 = p0 - c;
        float el0 = degrees(asin(clamp(r0.y / length(r0), -1.0, 1.0)));
        float u = clamp((el0 - lid_upper(az)) / (88.0 - lid_upper(az)), 0.0, 1.0);
        float travel = radians(mix(follow, gap, clamp(u_gaze.z, 0.0, 1.0)))
                     * (1.0 - smoothstep(0.35, 1.0, u));
        vec3 q = p - c;
        vec3 h = normalize(vec3(q.x, 0.0, q.z) + vec3(0.0, 0.0, 1e-9));
        p = c + meridian_rotate(q, h, -travel);
        n = meridian_rotate(n, h, -travel);
    }
}
"""

VERTEX = """
#version 330
in vec3 a_pos;
in vec3 a_nrm;
in vec4 a_mask;    // hair, lip, interior, ambient occlusion
in vec4 a_aux;     // part data (xyz), material id (w)

uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_pose;        // pitch (down), yaw (left), roll (right), radians
uniform vec3 u_pivot;       // head rotation centre
uniform vec2 u_neck;        // pose weight ramps from 0 at u_neck.x to 1 at u_neck.y (rest y)
out vec3 v_view;
out vec3 v_nrm;
out vec3 v_rest;
out vec4 v_mask;
out vec4 v_aux;

#if BLEND
__BLEND__
#endif
__EYES__

mat3 pose_matrix(vec3 a) {
    float cp = cos(a.x), sp = sin(a.x);
    float cy = cos(a.y), sy = sin(a.y);
    float cr = cos(a.z), sr = sin(a.z);
    // pitch down = rotation about +x taking +z (forward) towards -y
    mat3 rx = mat3(1.0, 0.0, 0.0,  0.0, cp, -sp,  0.0, sp, cp);
    // yaw left = rotation about +y taking +z towards +x
    mat3 ry = mat3(cy, 0.0, -sy,  0.0, 1.0, 0.0,  sy, 0.0, cy);
    // roll right = rotation about +z taking +y towards -x (the face's right)
    mat3 rz = mat3(cr, sr, 0.0,  -sr, cr, 0.0,  0.0, 0.0, 1.0);
    return ry * rx * rz;
}

void main() {
    vec3 p;
    vec3 n;
#if BLEND
    blend(a_pos, a_nrm, a_aux.w, p, n);
    lid_on_sphere(a_pos, a_aux, p);
#else
    p = a_pos;
    n = a_nrm;
#endif
    if (u_gaze.xyz != vec3(0.0)) eyes(a_pos, a_aux, p, n);
    if (u_pose != vec3(0.0)) {
        float w = smoothstep(u_neck.x, u_neck.y, a_pos.y);
        mat3 r = pose_matrix(u_pose * w);
        p = u_pivot + r * (p - u_pivot);
        n = r * n;
    }
    vec4 view = u_view * vec4(p, 1.0);
    v_view = view.xyz;
    v_nrm = mat3(u_view) * n;
    v_rest = a_pos;
    v_mask = a_mask;
    v_aux = a_aux;
    gl_Position = u_proj * view;
}
"""

FEEDBACK = """
#version 330
in vec3 a_pos;
in vec3 a_nrm;
in vec4 a_aux;
out vec3 tf_pos;
out vec3 tf_nrm;
__BLEND__
__EYES__
void main() {
    blend(a_pos, a_nrm, a_aux.w, tf_pos, tf_nrm);
    lid_on_sphere(a_pos, a_aux, tf_pos);
    if (u_gaze.xyz != vec3(0.0)) eyes(a_pos, a_aux, tf_pos, tf_nrm);
}
"""

FRAGMENT = """
#version 330
in vec3 v_view;
in vec3 v_nrm;
in vec3 v_rest;
in vec4 v_mask;
in vec4 v_aux;
out vec4 f_colour;

// The skin drives are linear in C (matrices uploaded once at load), clamped to [0, 1].
// Both programs (blending and static) share this fragment shader: a static draw sets
// C = 0, so its image is the blending program's at C = 0, bit for bit.
uniform vec4 u_c_lo;
uniform vec4 u_c_hi;
uniform mat4 u_wr_a;        // wrinkle channels 0-3 from emotions 0-3
uniform mat4 u_wr_b;        // wrinkle channels 0-3 from emotions 4-7
uniform mat4 u_wr_c;        // wrinkle channels 4-7 from emotions 0-3
uniform mat4 u_wr_d;        // wrinkle channels 4-7 from emotions 4-7
uniform mat4 u_sk_a;        // blush, pallor, lid travel l, lid travel r from emotions 0-3
uniform mat4 u_sk_b;        // ... from emotions 4-7
vec4 v_wr0;   // forehead l, forehead r, frown, crow l
vec4 v_wr1;   // crow r, nasolabial l, nasolabial r, chin
vec4 v_skin;  // blush, pallor, upper-lid travel l, r (degrees)
void drives() {
    v_wr0 = clamp(u_wr_a * u_c_lo + u_wr_b * u_c_hi, 0.0, 1.0);
    v_wr1 = clamp(u_wr_c * u_c_lo + u_wr_d * u_c_hi, 0.0, 1.0);
    vec4 sk = u_sk_a * u_c_lo + u_sk_b * u_c_hi;
    v_skin = vec4(clamp(sk.xy, 0.0, 1.0), sk.zw);
}

uniform vec3 u_skin;        // linear albedo
uniform vec3 u_lip;
uniform vec3 u_iris;
uniform vec3 u_sclera;
uniform vec3 u_brow;
uniform vec3 u_hair;
uniform float u_rough;
uniform float u_beard;      // beard shadow of a shaven face (0-1)
uniform vec3 u_gains;       // blush, pallor, wrinkle depth
uniform vec4 u_eye;         // eye centre x (left eye), y, z, eyeball radius
uniform vec4 u_mouth;       // mouth y, half width, lip front z, nose tip y
uniform float u_mouth_open; // how far the lips part at the midline as shown (cm)
uniform vec2 u_lips;        // vermilion height of the upper and lower lip (cm)
uniform vec4 u_brows;       // thickness, density, upper lid margin (deg), iris size
uniform vec2 u_hair_style;  // hair volume (0-2), hair length (0-1)
uniform mat4 u_view;        // rest directions (hair flow) to view space

const vec3 KEY_DIR = vec3(-0.65, 0.6, 0.5);
const vec3 KEY_COL = vec3(2.6, 2.47, 2.3);
const vec3 FILL_DIR = vec3(0.75, 0.05, 0.65);
const vec3 FILL_COL = vec3(0.3, 0.31, 0.355);
const vec3 RIM_DIR = vec3(0.55, 0.45, -0.7);
const vec3 RIM_COL = vec3(1.6, 1.55, 1.5);
// the back light's diffuse share on the face (its grazing silhouette term is apart): at
// full strength it lit the cheek beyond the key's terminator as a pale patch, with a
// dark band between the two down the shadow side of the jaw
const float RIM_DIFFUSE = 0.6;
const vec3 SKY = vec3(0.15, 0.17, 0.21);
const vec3 GROUND = vec3(0.12, 0.095, 0.085);
// how much of the skin's fine relief (pores, 1 mm grain) the diffuse light sees
const float DIFFUSE_RELIEF = 0.35;

float hash(vec3 p) {
    p = fract(p * 0.3183099 + vec3(0.1, 0.2, 0.3));
    p *= 17.0;
    return fract(p.x * p.y * p.z * (p.x + p.y + p.z));
}

float noise(vec3 x) {
    vec3 i = floor(x);
    vec3 f = fract(x);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(mix(hash(i), hash(i + vec3(1, 0, 0)), f.x),
                   mix(hash(i + vec3(0, 1, 0)), hash(i + vec3(1, 1, 0)), f.x), f.y),
               mix(mix(hash(i + vec3(0, 0, 1)), hash(i + vec3(1, 0, 1)), f.x),
                   mix(hash(i + vec3(0, 1, 1)), hash(i + vec3(1, 1, 1)), f.x), f.y), f.z);
}

float gauss2(vec2 d, vec2 r) {
    vec2 q = d / r;
    return exp(-dot(q, q));
}

float wrap(float ndl, float w) {
    float x = (ndl + w) / (1.0 + w);
    const float t = 0.15;
    return x >= t ? x : (x <= -t ? 0.0 : (x + t) * (x + t) / (4.0 * t));
}

vec3 fresnel(float cosv, vec3 f0) {
    return f0 + (1.0 - f0) * pow(1.0 - cosv, 5.0);
}

float ggx(float ndh, float a) {
    float a2 = a * a;
    float d = ndh * ndh * (a2 - 1.0) + 1.0;
    return a2 / (3.14159 * d * d);
}

// -- lips: the vermilion between the two borders (same formula as head.lip_contours)
// Returns the mask (a soft border, not a decal edge) and, in `across`, where the point
// lies between the mouth line (0) and the lip's border (1).
float lip_mask(vec3 p, out float across) {
    float my = u_mouth.x, mw = u_mouth.y;
    float ax = abs(p.x);
    float s = clamp(ax / mw, 0.0, 1.0);
    float base = sqrt(clamp(1.0 - s * s, 0.0, 1.0));
    float up = my + u_lips.x * (pow(base, 1.1) + 0.1 * exp(-pow((ax - 0.45) / 0.3, 2.0))
                                 - 0.12 * exp(-pow(ax / 0.2, 2.0)));
    float lo = my - u_lips.y * base * (1.0 - 0.1 * s * s);
    float front = smoothstep(u_mouth.z - 1.6, u_mouth.z - 1.1, p.z);
    across = p.y > my ? (p.y - my) / max(up - my, 0.05) : (my - p.y) / max(my - lo, 0.05);
    // the upper border is a defined edge, the lower one fades into the skin; the red
    // ends at the corners (past them the two borders meet on the mouth line, and their
    // product left a pink streak of 0.3 running out onto the cheek)
    float corner = smoothstep(mw + 0.2, mw - 0.1, ax);
    return smoothstep(0.12, -0.12, p.y - up) * smoothstep(-0.24, 0.18, p.y - lo) * front * corner;
}

// 1 while the lips meet, 0 once they part by 3 mm or more (the shown gap, u_mouth_open)
float lips_closed() {
    return 1.0 - smoothstep(0.05, 0.3, u_mouth_open);
}

// A pattern of k periods per cm fades to its mean where it would alias: 1 while a
// period covers several pixels, 0 once it is under about two. g_px (cm of skin per
// pixel) is measured once per fragment, in uniform control flow, in main().
float g_px;
float aa(float k) {
    return 1.0 - smoothstep(0.25, 0.5, k * g_px);
}

#if MATERIAL == 3
// -- teeth: aux = (tooth coordinate, integer at the gaps between teeth; height
// fraction, 0 at the biting edge and 1 at the root; +-1 upper / lower arch), tw the
// tooth coordinate's change per pixel. Returns the albedo; gum is 1 on the gums.
vec3 tooth_albedo(vec3 aux, float tw, out float gum) {
    float k = floor(aux.x);
    float e = 1.0 - abs(2.0 * (aux.x - k) - 1.0);  // 0 at a gap, 1 mid-tooth
    float h = aux.y;
    float fw = 2.0 * tw + 1e-4;                    // one pixel in units of e
    // a different shade per tooth (value and a little warmth), warmer towards the neck
    float t = hash(vec3(k, aux.z * 7.0, 3.0));
    vec3 c = vec3(0.74, 0.70, 0.60) * (0.9 + 0.2 * t) * vec3(1.0, 1.0 - 0.03 * t, 1.0 - 0.07 * t);
    c = mix(c, c * vec3(1.0, 0.95, 0.84), smoothstep(0.3, 0.8, h));
    // each tooth rounds off towards its neighbours (the enamel turns away from the
    // light and into the neighbour's shade), so a tooth reads as a rounded block
    c *= 1.0 - 0.55 * pow(1.0 - e, 2.0);
    // the biting edge is translucent: a bluish grey that lets the dark mouth show through
    float edge = 1.0 - smoothstep(0.0, 0.2, h);
    c = mix(c, vec3(0.3, 0.32, 0.36), 0.4 * edge);
    // the interproximal gap: a dark wedge at least about 1.5 px wide at 512 px,
    // opening a little at the biting edge (the incisal embrasure: neighbours touch just
    // above it, so the row reads as teeth, not pegs) and more towards the gum
    float cut = 1.0 - smoothstep(0.0, 0.1, h);
    // (where the floor of a pixel widens it, lighter by the square root of the widening:
    // at 384 px a full-dark gap of 1.5 px beside 5 px teeth read as sparse, gappy blocks)
    float gw0 = 0.11 + 0.12 * cut * cut + 0.05 * smoothstep(0.6, 0.8, h);
    float gw = max(gw0, fw);
    float dark = 0.85 * sqrt(gw0 / gw) * (1.0 - smoothstep(gw - fw, gw + fw, e));
    c = mix(c, vec3(0.08, 0.04, 0.04), dark);
    // the gum line: a scallop over each tooth, the papilla reaching down between teeth
    float hg = 0.8 - 0.08 * (1.0 - e) * (1.0 - e);
    gum = smoothstep(hg - 0.015, hg + 0.015, h);
    c *= 1.0 - 0.3 * smoothstep(hg - 0.07, hg, h);  // the tooth's neck in the gum's shade
    vec3 pink = vec3(0.62, 0.28, 0.29) * (1.0 - 0.25 * smoothstep(hg, 1.0, h));
    return mix(c, pink, gum);
}
#endif

// -- brows: an arched band per side in rest coordinates ---------------------
// The rest position is a vertex attribute that moves with the vertex, so the brow
// (like the lips, hairline and wrinkles) is carried by the skin under any blend.
float brow_mask(vec3 p) {
    float ax = abs(p.x);
    float ex = u_eye.x;
    float inner = ex - 2.0;
    float outer = ex + 2.35;
    float u = (ax - inner) / (outer - inner);
    if (u < -0.2 || u > 1.15 || p.z < u_eye.z - 1.5 || abs(p.y - u_eye.y - 1.8) > 1.2) return 0.0;
    float uc = clamp(u, 0.0, 1.0);
    float centre = u_eye.y + 1.55 + 0.55 * sin(3.14159 * pow(uc, 0.8)) - 0.3 * uc * uc;
    // the band is widest at the head of the brow and tapers to a point at the tail
    float half_t = (0.36 - 0.26 * uc * uc) * u_brows.x;
    float dy = p.y - centre;
    float band = 1.0 - smoothstep(half_t * 0.35, half_t * 1.15, abs(dy));
    float ends = smoothstep(-0.15, 0.1, u) * (1.0 - smoothstep(0.7, 1.1, u));
    // hair strokes, filtered: inner hairs point up, the rest sweep outwards
    float ang = mix(1.3, 0.25, smoothstep(0.0, 0.4, uc));
    vec2 dir = vec2(cos(ang), sin(ang));
    vec2 q = vec2(ax, p.y);
    float along = dot(q, dir);
    float across = dot(q, vec2(-dir.y, dir.x));
    float k1 = aa(24.0);
    float k2 = aa(48.0);
    float strokes = 0.5 + (noise(vec3(across * 24.0, along * 3.0, 0.5)) - 0.5) * k1 * 0.9
                  + (noise(vec3(across * 48.0, along * 5.0, 2.5)) - 0.5) * k2 * 0.6;
    float fill = mix(0.45, 1.0, smoothstep(0.2, 0.75, strokes));
    // sparser at the upper and lower edges of the band and at the tail
    fill *= mix(0.55, 1.0, 1.0 - smoothstep(0.0, half_t, abs(dy)));
    fill *= 1.0 - 0.35 * smoothstep(0.5, 1.0, uc);
    float front = smoothstep(u_eye.z - 1.5, u_eye.z - 0.2, p.z);
    return clamp(band * ends * front * fill * u_brows.y * 1.1, 0.0, 1.0);
}

// -- hair: strands flowing from the crown -----------------------------------
const vec3 CROWN = vec3(0.0, 12.5, -2.0);
const float SWEEP = 0.6;
const float PARTING_X = 2.2;  // cm on the face's left, head._parting's line
// how much of the parting's line of scalp shows where no stray hair covers it: at 0.35
// it read as a pale seam at 768 px, and as a ladder of stitches at 1536 px
const float PARTING_SCALP = 0.15;
float hair_strands(vec3 p, out vec3 flow, out vec2 lock) {
    vec3 r = p - CROWN;
    flow = normalize(vec3(r.x, min(r.y, -1.0), r.z));   // downwards and outwards
    float az = atan(r.x, r.z + 1e-4);
    float across = az * max(length(r.xz), 1.0);
    // over the forehead parted hair sweeps away from the parting (on the face's left):
    // across to the right temple, the short side to the left one; combed straight down
    // it read as a ruled fringe (the strands lean up to atan(SWEEP), 31 deg)
    float sweep = SWEEP * smoothstep(3.0, 7.0, p.z) * smoothstep(9.0, 6.0, p.y - u_eye.y)
                * smoothstep(0.4, 0.8, u_hair_style.x);
    sweep *= -tanh((p.x - PARTING_X) / 0.6);  // away from the parting on either side
    across += sweep * (p.y - u_eye.y - 6.0);
    flow = normalize(flow + vec3(sweep * abs(flow.y), 0.0, 0.0));
    float along = length(r);
    float cropped = 1.0 - smoothstep(0.4, 0.9, u_hair_style.x);
    // broad locks (x: their tone; y, the strands' middle scale: where a lock's
    // highlight breaks off along it)
    lock = vec2(noise(vec3(across * 0.9, along * 0.1, 7.3)),
                noise(vec3(across * 5.0, along * 0.5, 6.2)));
    // long hair: fine strands in locks; cropped hair: tight grain without a direction
    // (branches on a uniform: each face pays only for the patterns it shows; a pattern
    // too fine for the pixel is skipped, not only faded)
    float st = 0.0;
    float grain = 0.0;
    if (cropped < 1.0) {
        st = 0.6 * (noise(vec3(across * 2.2, along * 0.35, 1.7)) - 0.5)
           + 0.55 * (lock.y - 0.5) * aa(5.0)
           + 0.7 * (noise(vec3(across * 9.0, along * 0.9, 0.3)) - 0.5) * aa(9.0);
        float k2 = aa(26.0);
        if (k2 > 0.0) st += 0.56 * (noise(vec3(across * 26.0, along * 2.0, 4.1)) - 0.5) * k2;
    }
    if (cropped > 0.0) grain = 0.9 * (noise(p * 22.0) - 0.5) * aa(22.0);
    return 0.5 + mix(st, grain, cropped);
}

// Kajiya-Kay: the highlight of a strand with tangent t for half vector h.
float strand_spec(vec3 t, vec3 h, float e) {
    float th = dot(t, h);
    return pow(sqrt(max(1.0 - th * th, 0.0)), e);
}

// -- wrinkles: height fields in rest coordinates, with their slope -------------
// A Gaussian crease exp(-d^2 / w2) filtered by a Gaussian about a pixel wide: wider and
// shallower as the skin is squeezed on screen, with the same area, so a fold never gets
// narrower than about two pixels. Returns the height and its derivative along d.
vec2 crease(float d, float w2) {
    float we = w2 + 2.0 * g_px * g_px;
    float c = sqrt(w2 / we) * exp(-d * d / we);
    return vec2(c, -2.0 * d / we * c);
}

// The folds' height h and its slope in the rest (x, y) plane, analytic: x = h, yz = the
// gradient (the masks' and the phase noises' own slopes left out: they are slow). The
// slope is not taken from screen derivatives: on the thin, foreshortened triangles of a
// squeezed smile those flip from one 2x2 block to the next and hatch the folds with
// drawn-looking lines. `bumps` returns the chin's dimples, shaded by screen derivatives.
// crow's feet: (angle from the eye centre, rad; length past CROW_START, cm; bend; depth)
const vec4 CROW_RAYS[4] = vec4[4](
    vec4(0.30, 0.6, -0.10, 0.55), vec4(0.05, 0.85, 0.02, 0.75),
    vec4(-0.22, 0.8, 0.10, 0.70), vec4(-0.48, 0.65, 0.16, 0.55));
const float CROW_START = 1.75;
const float CROW_W2 = 0.0025;
// the nasolabial fold's shaded crease (the rig bunches the cheek against it: at 1.1,
// the two together drew the fold as a hard painted groove in a closed smile)
const float NASO_CREASE = 0.55;
// forehead lines: their depth, and they fade out above the third line
const float FOREHEAD_DEPTH = 0.8;
vec3 wrinkle_height(vec3 p, out float bumps) {
    // each term is evaluated only where its drive is on and inside its bounding box, so
    // on a GPU the cost follows the wrinkled area (llvmpipe's SIMD code runs every branch)
    vec3 h = vec3(0.0);
    bumps = 0.0;
    float ax = abs(p.x);
    float sx = p.x < 0.0 ? -1.0 : 1.0;   // d|x|/dx
    float side_l = step(0.0, p.x);
    vec3 ey = u_eye.xyz;
    float my = u_mouth.x, mw = u_mouth.y, ty = u_mouth.w;
    // forehead: horizontal lines above the brows, gently curved; two or three of them
    // (running 3.6 cm up the forehead, four to five lines read as drawn on a young face)
    float fw = mix(v_wr0.y, v_wr0.x, smoothstep(-1.0, 1.0, p.x));
    float fy = p.y - (ey.y + 2.9) + 0.035 * p.x * p.x;
    if (fw > 0.0 && fy > -0.6 && fy < 3.6 && ax < 5.4 && p.z > ey.z - 0.5) {
        float fmask = FOREHEAD_DEPTH * smoothstep(-0.6, 0.2, fy)
                      * (1.0 - smoothstep(1.2, 2.5, fy)) * (1.0 - smoothstep(3.8, 5.4, ax));
        // (lines 0.87 cm apart: towards their mean where they would alias)
        float k = aa(1.15);
        float ph = fy * 7.2 + 0.35 * noise(p * 1.3);
        h.x += fw * fmask * (0.5 - 0.5 * cos(ph) * k);
        h.yz += fw * fmask * 0.5 * k * sin(ph) * 7.2 * vec2(0.07 * p.x, 1.0);
    }
    // frown: two vertical creases between the brows
    if (v_wr0.z > 0.0 && ax < 1.4 && p.y > ey.y + 0.6 && p.y < ey.y + 3.0) {
        float gx = ax - 0.5 - 0.1 * (p.y - ey.y - 1.4);
        float gmask = v_wr0.z * smoothstep(ey.y + 0.6, ey.y + 1.1, p.y)
                      * (1.0 - smoothstep(ey.y + 2.3, ey.y + 3.0, p.y));
        vec2 c1 = crease(gx, 0.02) * 1.3 * gmask;
        vec2 c2 = crease(ax - 0.05, 0.06) * 0.4 * gmask * smoothstep(ey.y + 0.8, ey.y + 1.4, p.y);
        h -= vec3(c1.x + c2.x, c1.y * vec2(sx, -0.1) + c2.y * vec2(sx, 0.0));
    }
    // crow's feet: four fine creases fanning out from the eye, beginning a few
    // millimetres past the outer corner, each its own length and bending a little
    // (radial to the orbicularis round the eye, more of them below the corner)
    float cw = mix(v_wr1.x, v_wr0.w, side_l);
    vec2 d = vec2(ax, p.y) - vec2(ey.x, ey.y - 0.1);
    if (cw > 0.0 && d.x > 1.2 && d.x < 3.3 && abs(d.y) < 1.6) {
        for (int i = 0; i < 4; i++) {
            vec4 ray = CROW_RAYS[i];   // angle, end, bend, depth
            vec2 u = vec2(cos(ray.x), sin(ray.x));
            vec2 nv = vec2(-u.y, u.x);
            float t = dot(d, u) - CROW_START;
            float dist = dot(d, nv) - ray.z * t * t;
            if (t < -0.1 || t > ray.y || abs(dist) > 0.3) continue;
            float along = smoothstep(-0.1, 0.2, t) * (1.0 - smoothstep(0.4 * ray.y, ray.y, t));
            vec2 c = crease(dist, CROW_W2) * ray.w * along * cw;
            vec2 g = nv - 2.0 * ray.z * t * u;
            h -= vec3(c.x, c.y * g * vec2(sx, 1.0));
        }
    }
    // nasolabial fold: a crease from the nose wing to beyond the mouth corner (the line
    // is rig.nasolabial_line, where a lip-corner raise bunches the cheek)
    float nw = mix(v_wr1.z, v_wr1.y, side_l);
    if (nw > 0.0 && p.y < ty + 0.1 && p.y > my - 1.4 && ax > 0.8 && ax < mw + 1.6) {
        float span = ty - 0.5 - (my - 0.9);
        float t0 = (ty - 0.5 - p.y) / span;
        float t = clamp(t0, 0.0, 1.0);
        float dtdy = t0 > 0.0 && t0 < 1.0 ? -1.0 / span : 0.0;
        float fx = mix(1.5, mw + 0.8, t) + 0.3 * sin(3.14159 * t);
        float dfx = (mw + 0.8 - 1.5) + 0.3 * 3.14159 * cos(3.14159 * t);
        float dist = ax - fx;
        float nmask = nw * smoothstep(ty + 0.1, ty - 0.6, p.y)
                      * (1.0 - smoothstep(my - 0.4, my - 1.4, p.y));
        vec2 c = NASO_CREASE * (crease(dist, 0.09) - 0.41 * crease(dist + 0.45, 0.12));
        h -= nmask * vec3(c.x, c.y * vec2(sx, -dfx * dtdy));
    }
    // chin raiser: the mentolabial furrow deepens and the chin boss puckers in a few
    // soft dimples (smooth and low: a clean skin, not a dirty smudge)
    float cy = p.y - (my - 3.0);
    if (v_wr1.w > 0.0 && abs(cy) < 2.2 && ax < 2.2) {
        float chin = 1.0 - smoothstep(0.7, 1.5, length(vec2(p.x * 0.8, cy)));
        vec2 furrow = crease(p.y - (my - 1.55), 0.04) * (1.0 - smoothstep(0.9, 1.8, ax));
        float dimples = smoothstep(0.45, 0.75, noise(vec3(p.x * 2.2, p.y * 2.2, 0.5)));
        h -= v_wr1.w * 0.7 * vec3(furrow.x, 0.0, furrow.y);
        bumps -= v_wr1.w * 0.3 * chin * dimples;
    }
    return h;
}

// Bump mapping without tangents (Mikkelsen 2010): the height's screen-space
// derivatives give its surface gradient; one evaluation per fragment.
vec3 bump(vec3 n, float h, float k) {
    vec3 dpdx = dFdx(v_view);
    vec3 dpdy = dFdy(v_view);
    float dhdx = dFdx(h);
    float dhdy = dFdy(h);
    // (the surface's frame from the facet itself: where the shading normal is turned off
    // the facet, as on the eye opening's wall, a frame from it nearly degenerates and
    // the fine relief explodes into dark speckle)
    vec3 ng = cross(dpdx, dpdy);
    ng = length(ng) > 1e-20 ? normalize(ng) : n;
    vec3 r1 = cross(dpdy, ng);
    vec3 r2 = cross(ng, dpdx);
    float det = dot(dpdx, r1);
    vec3 grad = sign(det) * (dhdx * r1 + dhdy * r2) / max(abs(det), 1e-10);
    // cap the slope: where skin is squeezed on screen, a crease narrower than a
    // pixel would otherwise flip normals from one 2x2 block to the next
    float m = length(grad) * k;
    vec3 g = m > 0.35 ? grad * (0.35 / m) : grad * k;
    return normalize(n - g);
}

// A fold's slope g (view space) added to the normal n, capped as in bump().
vec3 fold(vec3 n, vec3 g) {
    g -= n * dot(n, g);
    float m = length(g);
    return normalize(n - (m > 0.35 ? g * (0.35 / m) : g));
}

// Where blood shows most: a broad flush over cheeks and nose (one connected area,
// not two spots), ears, forehead, chin and the neck.
float blush_mask(vec3 p) {
    float ax = abs(p.x);
    vec3 ey = u_eye.xyz;
    float cheeks = 0.85 * gauss2(vec2(ax - ey.x - 0.1, p.y - (ey.y - 2.5)), vec2(2.6, 2.3));
    float nose = gauss2(vec2(p.x, p.y - (u_mouth.w + 0.8)), vec2(1.3, 1.8)) * 0.35;
    float forehead = gauss2(vec2(p.x * 0.35, p.y - (ey.y + 3.6)), vec2(1.8, 1.8)) * 0.35;
    float ears = smoothstep(6.2, 7.2, ax) * (1.0 - smoothstep(-5.5, -4.0, -p.y - 1.0)) * 0.9;
    float chin = gauss2(vec2(p.x, p.y - (u_mouth.x - 3.2)), vec2(1.6, 1.1)) * 0.3;
    float neck = smoothstep(-9.0, -12.0, p.y) * 0.3;
    return clamp(cheeks + nose + forehead + ears + chin + neck, 0.0, 1.0);
}

// -- layered skin: an epidermis (melanin) over a dermis (haemoglobin) ------------
// Reflectance = T_mel^2 x R_dermis(hb) (a two-chromophore model after Donner &
// Jensen 2006, reduced to three channels): the face file's tone fixes the melanin
// transmittance at the resting blood content; blush adds blood, pallor removes it.
// Blood absorbs green and blue far more than red, so a flush reddens and darkens
// every skin, and pallor takes the red out (lighter, sallow) without the grey-violet
// of a mix towards grey; on dark skin the epidermis filters both, as it does.
const vec3 HB_ABS = vec3(0.12, 1.0, 0.75);
const vec3 DERMIS = vec3(0.9, 0.8, 0.7);
const float HB0 = 0.5;
const vec3 DERMIS0 = vec3(0.8476, 0.4852, 0.4811);  // dermis(HB0), precomputed
vec3 dermis(float hb) {
    return DERMIS * exp(-hb * HB_ABS);
}
vec3 layered_skin(vec3 tone, float hb) {
    vec3 mel = clamp(tone / DERMIS0, 0.0, 1.0);
    return mel * dermis(hb);
}

vec3 tonemap(vec3 x) {
    // a gentle filmic curve (Narkowicz's ACES fit), then sRGB gamma
    x *= 0.45;
    vec3 y = clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    return pow(y, vec3(1.0 / 2.2));
}

// MATERIAL is defined at compile time: 0 head skin, 1 eyeballs, 2 eyelids, 3 teeth and
// tongue. Each part of the mesh is drawn with its own program, so a fragment runs only
// its own material's code (a software rasteriser runs both sides of a branch).
void main() {
    drives();
    g_px = 0.7 * length(fwidth(v_rest));
    vec3 n = normalize(v_nrm);
    vec3 nd = n;          // the normal the diffuse light sees (skin: softer relief)
    vec3 v = normalize(-v_view);
    float ao = v_mask.w;
    vec3 p = v_rest;

    vec3 albedo;
    float spec_w = 0.55;
    float rough = u_rough;
    float wrap_w = 0.42;
    vec3 sss = vec3(0.0);
    vec3 f0 = vec3(0.028);
    float lid_sh = 1.0;   // eyeball: the upper lid's shadow on the direct light
    float ear = 0.0;      // skin: the ears, where the back light shines through
    float rim_w = 0.6;   // the grazing back light (none on the eyeball, teeth and tongue)

#if MATERIAL == 0 || MATERIAL == 2
    // ---- skin (head and eyelids)
    float mott = 0.65 * noise(p * 2.2) + 0.35 * noise(p * 4.6) - 0.5;
    // fine variation (about 1 mm): in the colour and the relief; fixed to the rest
    // position, so it moves with the skin, and filtered before it can alias
    float fine = (noise(p * 14.0) - 0.5) * aa(14.0);
    // pores: small pits about 1.5 mm apart, coarse enough to survive at 512-768 px
    // (aa keeps them from shimmering), stronger on light skin where they show
    // (the lattice of the value noise turned off the face's axes: its blobs thresholded
    // on the axes read as little square pits in rows)
    const mat3 PORE_ROT = mat3(0.788, 0.462, -0.408, -0.336, 0.875, 0.348, 0.518, -0.143, 0.844);
    float pits = smoothstep(0.62, 0.9, noise(PORE_ROT * p * 7.0 + 3.1)) * aa(7.0);
    float lightness = smoothstep(0.35, 0.7, dot(u_skin, vec3(0.3, 0.59, 0.11)));
    float pores = -pits * (0.5 + 0.5 * lightness);
    float bm = blush_mask(p);
    float blush = v_skin.x * u_gains.x;
    float pallor = v_skin.y * u_gains.y;
    float hair = 0.0;
    float lip = 0.0;
    float lip_t = 0.0;
    float slit = 0.0;
    vec3 flow = vec3(0.0, -1.0, 0.0);
#if MATERIAL == 0
    // a soft, uneven hairline: the hair mask broken up by the strands themselves
    float strands = 0.5;
    vec2 lock = vec2(0.5);
    float recede = 0.0;
    float scalp_shade = 0.0;
    if (v_mask.x > 0.02) {
        strands = hair_strands(p, flow, lock);
        // the hairline: receding at the temples and wavering (higher at the temples than
        // in the middle, not a straight cut); the hair thins out over the last centimetre
        // in single strands with skin between them
        float waver = lock.x - 0.5;
        float edge = 1.0 - v_mask.x;
        // (the recession: about a centimetre at the front corners, on the forehead only)
        float temple = exp(-pow((abs(p.x) - 3.7) / 1.4, 2.0))
                       * smoothstep(3.0, 5.0, p.z - u_eye.z + 7.0);
        recede = temple * (1.0 - smoothstep(u_eye.y + 6.0, u_eye.y + 7.5,
                                            p.y + 0.9 * (strands - 0.5) + 0.5 * waver));
        hair = smoothstep(0.2, 0.85, v_mask.x - 0.9 * recede + 0.35 * waver * edge
                                     + 1.1 * (strands - 0.5) * edge);
        // the parting (the line of head._parting, where the mask falls to about 0.6) is
        // not ruled: strands stray over it, so the scalp shows in an uneven, broken line
        float dpart = p.x - PARTING_X - 0.15 * sin(0.9 * p.z);
        if (abs(dpart) < 0.7 && v_mask.x > 0.3 && p.y > u_eye.y + 6.6) {
            // (fading in over a centimetre: a hard start drew a seam across the hair)
            float w = smoothstep(u_eye.y + 6.6, u_eye.y + 7.6, p.y);
            // (the line wanders slowly; the strands that cross it are thin and run across
            // it: a noise fast along the parting and slow across, not round blobs, which
            // read as a row of stitches or holes at 512 px)
            float wander = noise(vec3(p.z * 1.3, p.y * 1.3, 4.4));
            float stray = noise(vec3((p.z - 0.5 * p.y) * 9.0, dpart * 1.2, 7.1)) * aa(9.0);
            // the scalp shows faintly in a line about 1.3 mm wide, mostly covered by
            // stray hairs and shaded by the hair either side (the mesh's thinned band is
            // wider: the hair covers its sides); a 2 mm line of bare scalp read as a
            // pale seam to every naive viewer
            float line = exp(-pow((dpart + 0.25 * (wander - 0.5)) / 0.065, 2.0));
            float cover = smoothstep(0.5, 0.75, stray);
            float covered = (1.0 - PARTING_SCALP * line * (1.0 - cover))
                            * smoothstep(0.3, 0.4, v_mask.x);
            hair = max(hair, w * covered);
            scalp_shade = w * line;
        }
    }
    lip = lip_mask(p, lip_t) * (1.0 - hair);
    // (a crease only while the lips meet: parted, the slit's rows are the lips' inner
    // edges, and at each corner an open mouth stretched them into a dark slash)
    float closed = lips_closed();
    slit = (1.0 - smoothstep(0.03, 0.11, abs(p.y - u_mouth.x)))
           * (1.0 - smoothstep(u_mouth.y * 0.8, u_mouth.y * 0.95, abs(p.x)))
           * smoothstep(u_mouth.z - 1.6, u_mouth.z - 1.0, p.z) * closed;
#endif
    // blood: resting redness where it shows, plus blush, minus pallor
    float pmask = (0.7 + 0.3 * bm) * (1.0 - hair) * (1.0 - v_mask.z);
    float hb = HB0 * (1.0 + 0.3 * bm + 0.1 * mott + 0.12 * fine) + 0.4 * blush * bm * (1.0 - hair)
             - HB0 * 0.45 * clamp(pallor * pmask, 0.0, 1.0);
    albedo = layered_skin(u_skin * (1.0 + 0.1 * mott + 0.08 * fine + 0.06 * pores), max(hb, 0.0));
    // pallor is ashen as well as bloodless: a touch of desaturation
    float ash = 0.12 * clamp(pallor * pmask, 0.0, 1.0);
    albedo = mix(albedo, vec3(dot(albedo, vec3(0.3, 0.59, 0.11))), ash);
    float lower_face = smoothstep(u_mouth.x - 1.0, u_mouth.x - 3.5, p.y);
    albedo *= mix(vec3(1.0), vec3(0.95, 0.94, 0.96), lower_face * 0.6);
    // the thin skin around the eyes is darker and a little violet (the orbicularis and
    // its veins show through), most under the eyes and in the inner corners
    vec3 ey = u_eye.xyz;
    float socket = gauss2(vec2(abs(p.x) - ey.x + 0.25, p.y - ey.y + 0.35), vec2(1.7, 1.1));
    albedo *= mix(vec3(1.0), vec3(0.86, 0.82, 0.85), socket * (1.0 - hair));
    // beard shadow of a shaven face (face file: skin.beard): a blue-green shade of the
    // stubble under the skin over the upper lip, chin, jaw and cheeks below the cheekbones
    if (u_beard > 0.0) {
        float jaw = smoothstep(ey.y - 3.4, ey.y - 4.8, p.y) * smoothstep(-13.0, -9.0, p.y)
                    * (1.0 - smoothstep(5.2, 6.6, abs(p.x)))
                    * smoothstep(ey.z - 9.5, ey.z - 6.5, p.z);
        float upper_lip = gauss2(vec2(p.x * 0.55, p.y - (u_mouth.w + u_mouth.x) * 0.5),
                                 vec2(1.4, 0.5));
        float bm_beard = clamp(max(jaw, upper_lip), 0.0, 1.0) * (0.85 + 0.3 * fine);
        albedo *= mix(vec3(1.0), vec3(0.74, 0.79, 0.8), u_beard * bm_beard);
    }
#if MATERIAL == 0
    // lips: blood-coloured vermilion, a little darker towards the border and the slit
    float hb_lip = HB0 * (1.0 - 0.55 * clamp(pallor, 0.0, 1.0)) + 0.15 * blush;
    vec3 lipc = u_lip * dermis(hb_lip) / DERMIS0;
    // volume in the colour: deeper red towards the mouth line and the corners, the
    // fullest part of each lip lighter; fine vertical lines break up the surface
    float lip_c = clamp(abs(p.x) / u_mouth.y, 0.0, 1.0);
    float lines = 0.0;
    if (lip > 0.0) lines = (noise(vec3(p.x * 26.0, p.y * 2.5, 3.0)) - 0.5) * aa(26.0);
    lipc *= (0.8 + 0.2 * smoothstep(0.0, 0.45, lip_t)) * (1.0 - 0.22 * smoothstep(0.45, 1.0, lip_c))
            * (1.0 + 0.08 * (1.0 - abs(2.0 * lip_t - 1.1))) * (1.0 + 0.18 * lines);
    albedo = mix(albedo, lipc, lip);
    // the vermilion border: a faint lighter roll of skin just outside it, no hard line
    float roll = smoothstep(0.95, 1.1, lip_t) * (1.0 - smoothstep(1.1, 1.35, lip_t))
                 * (1.0 - lip_c) * step(u_mouth.x, p.y);
    albedo *= 1.0 + 0.07 * roll;
    // (moister than the skin: a narrower lobe, broken up by the lip lines)
    float moist = 0.6 + 0.8 * smoothstep(0.3, 0.8, lip_t) * (1.0 - lip_c);
    spec_w = mix(spec_w, 0.75 * moist * (1.0 + 1.5 * lines), lip);
    rough = mix(rough, 0.28, lip);
    // the closed slit is a shadowed crease, never a lit line
    albedo = mix(albedo, albedo * 0.25, slit);
    spec_w *= 1.0 - slit;
    float b = brow_mask(p) * (1.0 - hair);
    albedo = mix(albedo, u_brow, b);
    spec_w *= 1.0 - 0.8 * b;
    // hair: strands in locks; sparse fine hairs just below the hairline
    // strand-direction variation at several scales, broad locks a little lighter or
    // darker, the roots and the hollows between locks darker (occlusion towards the
    // scalp), and a less saturated, sparser edge where the hair meets the skin
    vec3 hc = u_hair * (0.5 + 1.0 * strands) * (0.8 + 0.4 * lock.x);
    hc *= 0.62 + 0.38 * smoothstep(0.15, 0.7, strands);
    hc *= mix(0.7, 1.0, smoothstep(0.35, 1.0, v_mask.x));
    hc = mix(hc, vec3(dot(hc, vec3(0.3, 0.59, 0.11))), 0.3 * (1.0 - v_mask.x));
    // cropped hair lets the scalp show between the hairs
    float crop = 1.0 - smoothstep(0.4, 0.9, u_hair_style.x);
    hc = mix(hc, albedo * 0.6, crop * 0.3 * smoothstep(0.45, 0.8, strands));
    // (fine hairs just below the hairline: a faint, unsaturated shade of the skin)
    albedo = mix(albedo, mix(albedo, u_hair, 0.12) * 0.93,
                 smoothstep(0.0, 0.3, v_mask.x) * (1.0 - hair) * (1.0 - 0.7 * recede));
    albedo *= 1.0 - 0.6 * scalp_shade;
    albedo = mix(albedo, hc, hair);
    spec_w = mix(spec_w, 0.0, hair);
    wrap_w = mix(wrap_w, 0.3, hair);
    // oilier T-zone; elsewhere the sheen varies patch by patch (skin is not plastic)
    // the cheeks less sheen and a rougher surface (the brief's 0.4-0.5 roughness band
    // is the face file's roughness; the T-zone goes about 20 % below it)
    float tzone = gauss2(vec2(p.x, p.y), vec2(1.2, 5.0)) * (1.0 - hair);
    float cheek = gauss2(vec2(abs(p.x) - ey.x - 0.3, p.y - (ey.y - 2.4)), vec2(1.8, 1.5));
    spec_w *= (1.0 + 0.8 * tzone) * (1.0 - 0.4 * cheek) * (1.0 + 0.9 * mott);
    rough *= (1.0 - 0.2 * tzone) * (1.0 + 0.15 * cheek);
    // mouth interior and the inner sides of the lips
    // (a little lighter just behind the lips, near black towards the throat)
    vec3 cavity = mix(vec3(0.13, 0.035, 0.04), vec3(0.025, 0.007, 0.009),
                      smoothstep(u_mouth.z - 0.6, u_mouth.z - 2.6, p.z));
    // (the nostrils, above the mouth: a dark brownish red, their walls in shade)
    cavity = mix(cavity, vec3(0.035, 0.014, 0.012), step(u_mouth.w - 1.6, p.y));
    // (behind closed lips only the slit's far walls show, lit through it: in three-
    // quarter view they drew a jagged red line between the lips)
    cavity *= 1.0 - 0.7 * closed;
    albedo = mix(albedo, cavity, smoothstep(0.0, 0.6, v_mask.z));
    spec_w = mix(spec_w, 0.0, smoothstep(0.0, 0.5, v_mask.z));
#else
    if (dot(n, v) < 0.0) n = -n;   // thin lid seen from behind
    // eyelids: lash line along the margin, wet pink margin and inner surface
    float d = v_aux.x;
    bool upper = v_aux.z > 0.0;
    float lash_w = upper ? 0.085 : 0.035;
    float lash = (1.0 - smoothstep(lash_w * 0.4, lash_w, d)) * step(0.0, d);
    float az = v_aux.y;
    float lash_fade = smoothstep(-70.0, -40.0, az) * (1.0 - smoothstep(50.0, 70.0, az))
                      * (upper ? 1.0 : 0.65);
    albedo = mix(albedo, vec3(0.025, 0.018, 0.015), lash * lash_fade);
    // the wet margin takes the skin's own tone, reddened (a fixed pink ringed brown eyes
    // as if sore)
    vec3 wet = mix(albedo * vec3(0.9, 0.6, 0.58), vec3(0.5, 0.22, 0.2), 0.4);
    albedo = mix(albedo, wet, step(d, 0.0) * (1.0 - lash * lash_fade));
    spec_w = mix(spec_w, 0.05, lash * lash_fade);
    ao *= mix(0.5, 1.0, smoothstep(0.0, 0.04, d));
    // a soft crease shadow high on the upper lid
    if (upper) albedo *= 1.0 - 0.12 * smoothstep(0.3, 0.6, d) * (1.0 - smoothstep(0.7, 1.0, d));
#endif
    sss = vec3(0.55, 0.17, 0.1) * (1.0 - hair) * (1.0 - 0.6 * clamp(pallor, 0.0, 1.0));
    // thin, blood-filled parts scatter more: the ears (which the back light also shines
    // through), the nose tip and the lips
    ear = smoothstep(6.2, 7.2, abs(p.x)) * (1.0 - smoothstep(-5.5, -4.0, -p.y - 1.0));
    float thin = ear + 0.6 * gauss2(vec2(p.x, p.y - u_mouth.w), vec2(0.9, 0.8)) + 0.5 * lip;
    sss *= 1.0 + 0.7 * clamp(thin, 0.0, 1.0);
#if MATERIAL == 0
    // expression wrinkles and fine skin relief, as one height field for the bump;
    // creases also darken (cavity), so they read at display size
    float h = 0.0;
    float bumps = 0.0;
    vec2 wgrad = vec2(0.0);
    if (u_gains.z > 0.0 && dot(v_wr0 + v_wr1, vec4(1.0)) > 0.0) {
        vec3 hw = wrinkle_height(p, bumps) * u_gains.z;
        bumps *= u_gains.z;
        h = hw.x + bumps;
        wgrad = hw.yz;
        // a fold is shaded by its normal; only a little cavity darkening
        albedo *= 1.0 - 0.08 * clamp(-h, 0.0, 1.0);
        ao *= 1.0 - 0.22 * clamp(-h, 0.0, 1.0);
    }
    float hs = (strands - 0.5) * hair * 0.02;
    float relief = (0.01 * fine + 0.006 * pores) * (1.0 - hair);
    float shapes = 0.004 * lines * lip + hs + 0.11 * bumps;
    // the diffuse light sees the skin's fine relief softened, as light scattered under
    // the skin blurs it (the specular sees all of it): at the key light's terminator,
    // full relief broke the socket's shading into dark jagged blots (2026-12-22)
    nd = bump(n, DIFFUSE_RELIEF * relief + shapes, 1.0);
    n = bump(n, relief + shapes, 1.0);
    if (wgrad != vec2(0.0)) {
        // the folds' slope from rest directions to view space (the head pose is left out:
        // a fold's light is off by the pose angle at most), capped as in bump()
        vec3 g = mat3(u_view) * vec3(wgrad, 0.0) * 0.11;
        n = fold(n, g);
        nd = fold(nd, g);
    }
    vec3 tangent = normalize(mat3(u_view) * flow);
    tangent = normalize(tangent - n * dot(tangent, n));
    // Marschner-like two lobes as shifted Kajiya-Kay tangents (Scheuermann 2004): the
    // white primary shifted towards the tip, the hair-coloured secondary towards the
    // root, the shift varying strand by strand so the sheen breaks up
    float shift = 0.3 * (strands - 0.5) + 0.2 * (lock.y - 0.5);
    vec3 t1 = normalize(tangent + (shift - 0.08) * n);
    vec3 t2 = normalize(tangent + (shift + 0.12) * n);
    float sheen = smoothstep(0.3, 0.75, lock.y) * (0.4 + 1.2 * smoothstep(0.35, 0.8, strands));
#endif

#elif MATERIAL == 1
    // ---- eyeball: sclera, iris, pupil from the rest direction
    vec3 d = normalize(v_aux.xyz);
    float rho = length(d.xy) * step(0.0, d.z) + step(d.z, 0.0);
    float iris_r = 0.49 * u_brows.w;
    float pupil_r = 0.19 * u_brows.w;
    float ang = atan(d.y, d.x);
    float fibres = 0.75 + 0.25 * noise(vec3(ang * 9.0, rho * 20.0, 0.0)) + 0.15 * sin(ang * 70.0);
    vec3 iris = u_iris * fibres;
    iris = mix(iris * 1.35 + vec3(0.03, 0.02, 0.0), iris, smoothstep(pupil_r, pupil_r + 0.12, rho));
    iris *= 1.0 - 0.75 * smoothstep(iris_r - 0.08, iris_r, rho);
    // the sclera is not white: a warm off-white (about 0.8 of the face file's colour,
    // so it never reaches the tone curve's shoulder), greyer towards the back, redder
    // towards the corners, with faint vessels there
    float side = smoothstep(0.35, 0.9, abs(d.x));
    float vessels = smoothstep(0.55, 0.8, noise(vec3(ang * 6.0, rho * 9.0, 1.3))) * side;
    vec3 sclera = u_sclera * 0.8 * (1.0 - 0.12 * smoothstep(0.55, 0.95, rho));
    sclera = mix(sclera, sclera * vec3(1.0, 0.8, 0.76), 0.55 * side + 0.3 * vessels);
    // the wet limbal ring: a soft dark band where the iris meets the sclera, darkest at
    // the iris' edge and fading over about a millimetre into the white
    float limbus = exp(-pow((rho - iris_r - 0.005) / 0.04, 2.0));
    albedo = mix(iris, sclera, smoothstep(iris_r - 0.01, iris_r + 0.02, rho));
    albedo *= 1.0 - 0.5 * limbus;
    albedo = mix(vec3(0.008), albedo, smoothstep(pupil_r - 0.015, pupil_r + 0.01, rho));
    // the upper lid shades the top of the eyeball: a soft shadow on the direct light
    // (lid_sh) as well as the occlusion
    float el = degrees(asin(clamp(d.y, -1.0, 1.0)));
    float travel = v_rest.x > 0.0 ? v_skin.z : v_skin.w;
    float margin = u_brows.z - travel;
    float lid = smoothstep(margin - 18.0, margin - 1.0, el);
    lid_sh = 1.0 - 0.7 * lid;
    ao *= 1.0 - 0.45 * lid;
    ao *= 1.0 - 0.35 * smoothstep(0.5, 0.95, abs(d.x));
    // the cornea: a wet, smooth surface, but not a mirror
    spec_w = 0.8;
    rough = 0.1;
    f0 = vec3(0.04);
    wrap_w = 0.1;
    rim_w = 0.0;
    // the sclera is translucent too: light scattered in it keeps its shadow side warm
    sss = vec3(0.3, 0.12, 0.08);

#else
    // ---- teeth (aux.z = +-1) and tongue (aux = 0)
    rim_w = 0.0;
    float tw = fwidth(v_aux.x);  // in uniform control flow
    // the mouth is darker towards its back (the tongue's root lies in shadow)
    float deep = smoothstep(u_mouth.z - 1.2, u_mouth.z - 3.0, p.z);
    if (abs(v_aux.z) > 0.5) {
        float gum;
        albedo = tooth_albedo(v_aux.xyz, tw, gum);
        ao *= 0.85;
        // the arch runs back into the cheeks: from the canines on the teeth lie in the
        // mouth's shadow, the back teeth nearly black
        float ax = abs(v_aux.x);
        float back = 0.3 * smoothstep(0.8, 2.6, ax) + 0.7 * smoothstep(2.6, 4.2, ax);
        albedo *= 1.0 - 0.85 * back;
        ao *= 1.0 - 0.7 * back;
        spec_w = mix(0.4, 0.3, gum);
        rough = mix(0.25, 0.35, gum);
        wrap_w = 0.5;
        sss = mix(vec3(0.1, 0.08, 0.05), vec3(0.4, 0.12, 0.1), gum);
    } else {
        albedo = vec3(0.42, 0.14, 0.14) * (0.9 + 0.2 * noise(p * 8.0)) * (1.0 - 0.6 * deep);
        ao *= 0.5;
        spec_w = 0.5;
        rough = 0.3;
    }
    // behind closed lips the teeth and tongue show only through the slit, in its shadow
    // (lit, the teeth glinted there as white specks along the mouth line)
    float shut = lips_closed();
    albedo *= 1.0 - 0.75 * shut;
    spec_w *= 1.0 - 0.9 * shut;
    if (dot(n, v) < 0.0) n = -n;
#endif
#if MATERIAL != 0
    nd = n;
#endif

    vec3 lit = vec3(0.0);
    vec3 spec = vec3(0.0);
    vec3 dirs[3] = vec3[3](normalize(KEY_DIR), normalize(FILL_DIR), normalize(RIM_DIR));
    vec3 cols[3] = vec3[3](KEY_COL, FILL_COL, RIM_COL);
    float nv = max(dot(n, v), 1e-3);
    float a = rough * rough;
    for (int i = 0; i < 3; ++i) {
        vec3 l = dirs[i];
        float ndl = dot(nd, l);
        // the key light wraps less than the fill: soft shadow under the brows, the nose
        // and the chin, where the surface turns away from the light above
        float dw = wrap(ndl, i == 0 ? wrap_w * 0.4 : wrap_w);
#if MATERIAL == 0
        // hair: Kajiya-Kay diffuse (light across the strands) mixed into the wrapped term,
        // so the lock shapes, not a moulded shell, carry the shading
        if (hair > 0.0) {
            float tl = dot(tangent, l);
            float kk = sqrt(max(1.0 - tl * tl, 0.0)) * smoothstep(-0.35, 0.6, ndl);
            dw = mix(dw, 0.8 * kk, 0.5 * hair);
        }
#endif
        float term = max(dw - max(ndl, 0.0), 0.0);
        lit += cols[i] * (dw + sss * term * 2.0) * (i == 2 ? RIM_DIFFUSE : 1.0);
        vec3 hv = normalize(l + v);
        float ndh = max(dot(n, hv), 0.0);
        vec3 F = fresnel(max(dot(hv, v), 0.0), f0);
        float lobe = ggx(ndh, a) * 0.6 + ggx(ndh, min(a * 3.0, 1.0)) * 0.4;
        float rim = i == 2 ? 0.6 : 1.0;
        spec += cols[i] * F * lobe * max(dot(n, l), 0.0) / (4.0 * nv + 0.5) * spec_w * rim;
#if MATERIAL == 0
        // hair: a white primary and a hair-coloured secondary strand highlight
        if (hair > 0.0) {
            float lit_h = smoothstep(-0.1, 0.4, ndl) * hair * (1.0 - 0.7 * crop)
                          * (i == 2 ? 0.25 : 1.0);
            spec += cols[i] * lit_h * sheen * (0.008 * strand_spec(t1, hv, 90.0)
                    + 0.03 * u_hair * strand_spec(t2, hv, 22.0));
        }
#endif
    }
    // the rim: the back light grazing the silhouette (skin scatters it; the fine hairs
    // of the skin and the hair catch it), so the head stands off the background
    float graze = pow(1.0 - nv, 3.0) * smoothstep(-0.3, 0.4, dot(n, dirs[2]));
    lit += RIM_COL * graze * rim_w;
    // the back light through the ear, seen against it: red, as the ear's blood filters it
    lit += RIM_COL * sss * ear * 0.5 * max(dot(v, -dirs[2]), 0.0);
    vec3 amb = mix(GROUND, SKY, 0.5 + 0.5 * n.y);
    // light that scatters in the skin keeps occluded skin warm (red), not grey
    vec3 occl = mix(vec3(0.55) + 0.3 * sss, vec3(1.0), ao);
    vec3 colour = albedo * (lit * occl * lid_sh + amb * ao) + spec * mix(0.3, 1.0, ao) * lid_sh;
#if MATERIAL == 1
    // a soft catchlight from a window behind the camera, upper left
    vec3 r = reflect(-v, n);
    float win = smoothstep(0.94, 0.975, dot(r, normalize(vec3(-0.35, 0.4, 0.85))));
    colour += vec3(0.9) * win * ao * lid_sh;
#endif
    f_colour = vec4(tonemap(colour), 1.0);
}
"""


def _define_blend(src: str, blend: bool) -> str:
    return src.replace("#version 330", f"#version 330\n#define BLEND {1 if blend else 0}", 1)


def vertex_source(blend: bool) -> str:
    src = VERTEX.replace("__BLEND__", BLEND_FUNCTIONS).replace("__EYES__", EYE_FUNCTIONS)
    return _define_blend(src, blend)


#: Shading groups: (material in the shader, mesh parts drawn with it).
GROUPS: tuple[tuple[int, tuple[str, ...]], ...] = (
    (0, ("head",)),
    (1, ("eye_l", "eye_r")),
    (2, ("lid_upper_l", "lid_lower_l", "lid_upper_r", "lid_lower_r")),
    (3, ("teeth_upper", "teeth_lower", "tongue")),
)


def fragment_source(material: int) -> str:
    return FRAGMENT.replace("#version 330", f"#version 330\n#define MATERIAL {material}", 1)


def feedback_source() -> str:
    return FEEDBACK.replace("__BLEND__", BLEND_FUNCTIONS).replace("__EYES__", EYE_FUNCTIONS)
