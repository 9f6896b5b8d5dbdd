#version 330 core
// The last accumulated picture (the anchor) seen from a new camera (explorer/reprojection.py). Each pixel
// of the new view looks for the anchor pixel whose surface point lands on it: from the same place in the
// image, a few fixed-point steps (a small move shifts the picture by a few pixels, smoothly, so each step
// moves by how far the last guess landed from here). It takes that pixel's colour where its point lands
// within ACCEPT_PX of this pixel's centre, and is transparent elsewhere (disoccluded, across an edge, off
// the anchor): the preview shows there, until the refinement's own samples replace both.
uniform sampler2D u_anchor;        // accumulated colour sums, alpha the sample count
uniform sampler2D u_anchor_depth;  // ray length of each anchor pixel's first (centre) sample; -1: the sky
uniform vec2 u_anchor_size;
uniform vec3 u_old_pos;
uniform vec3 u_old_forward;
uniform vec3 u_old_right;
uniform vec3 u_old_up;
uniform float u_old_tan;           // tan(fov / 2) of the anchor's camera
uniform vec2 u_size;               // the new picture, in pixels
uniform vec3 u_new_pos;
uniform vec3 u_new_forward;
uniform vec3 u_new_right;
uniform vec3 u_new_up;
uniform float u_new_tan;
out vec4 colour;

const int STEPS = 6;
const float ACCEPT_PX = 1.0;

// As core/camera.glsl's camera_direction, for either camera.
vec3 direction(vec2 pixel, vec2 res, vec3 f, vec3 r, vec3 u, float tan_half) {
    vec2 ndc = (pixel - 0.5 * res) / (0.5 * res.y);
    return normalize(f + tan_half * (ndc.x * r + ndc.y * u));
}

// Where a direction from the eye meets the image of a camera, in pixels.
vec2 project(vec3 v, vec2 res, vec3 f, vec3 r, vec3 u, float tan_half) {
    float z = dot(v, f);
    vec2 ndc = vec2(dot(v, r), dot(v, u)) / (z * tan_half);
    return ndc * 0.5 * res.y + 0.5 * res;
}

void main() {
    vec2 here = gl_FragCoord.xy;
    vec2 q = here / u_size * u_anchor_size;
    vec4 found = vec4(0.0);
    vec2 at = q;  // where in the anchor this pixel's point lies, to sub-pixel accuracy once found
    float miss = 1e9;
    for (int i = 0; i < STEPS; i++) {
        ivec2 texel = ivec2(floor(q));
        if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, ivec2(u_anchor_size)))) break;
        vec4 a = texelFetch(u_anchor, texel, 0);
        if (a.a <= 0.0) break;  // never drawn there
        float t = texelFetch(u_anchor_depth, texel, 0).r;
        vec3 d = direction(vec2(texel) + 0.5, u_anchor_size, u_old_forward, u_old_right, u_old_up, u_old_tan);
        vec3 v = t > 0.0 ? u_old_pos + d * t - u_new_pos : d;  // the sky: a direction, whatever the eye's place
        if (dot(v, u_new_forward) <= 1e-6 * length(v)) break;  // behind the new eye
        vec2 landed = project(v, u_size, u_new_forward, u_new_right, u_new_up, u_new_tan);
        miss = distance(landed, here);
        found = a;
        at = vec2(texel) + 0.5 + (here - landed) * (u_anchor_size.y / u_size.y);  // the motion is near a shift
        if (miss < ACCEPT_PX) break;
        q += (here - landed) * (u_anchor_size.y / u_size.y);
    }
    // sampled between the anchor's pixels where the point lies (the anchor filters linearly): a nearest
    // pixel is up to half a pixel off, which shows on every edge
    vec4 between = texture(u_anchor, at / u_anchor_size);
    colour = miss < ACCEPT_PX ? vec4(between.rgb / max(between.a, 1e-6), 1.0) : vec4(0.0);
}
