// Entry point of the cone pre-pass (Renderer.render with [quality] cone = K): one fragment per K x K block
// of pixels. It marches the block's centre ray as a cone wide enough to hold every ray of the block, jitter
// included, and writes how far along the axis the cone is free of the surface: a start distance for every
// ray of the block that skips no surface (core/march.glsl starts there under CONE_PREPASS).
//
// It has its own loop rather than calling march(): march() follows one ray onto the surface (relaxed
// steps, the hit epsilon, the orbit, the march_step stage), while this follows a cone only until it comes
// near a surface, with plain steps shortened by the cone's radius, and stops there. One loop doing both
// would carry the other algorithm's branches into every pixel of the main pass.
//
// Why it is conservative. Every ray of the block makes an angle theta <= alpha with the axis, so its point
// at ray length s lies at axial distance s cos(theta) <= s, within (axial distance) * tan(alpha) of the
// axis. At axial distance a the DE gives a ball of radius D around the axis point holding no surface (the
// DE times the scene's step factor, as march() steps, less the rounding of the point; or, outside the
// bounding sphere, the distance to the sphere, a lower bound too). The cone between a and a + delta,
// widened by the full ray's hit epsilon, lies within delta + (a + delta) * slope of that point, so the
// step delta = (D - a * slope) / (1 + slope) keeps it inside the ball. So every point of every ray of the
// block short of the axial distance written is free of the surface by at least the hit epsilon there.
// (Alone, with no scene file before it, it compiles on core/distance.glsl's default scene.)
#include "core/prelude.glsl"
#include "core/library.glsl"
#include "core/cone.glsl"
layout(location = 0) out vec4 out_cone; // x: start distance along the axis (SAFE_HUGE: the block misses), y: DE evaluations

// Stop once the free distance is under (1 + CONE_STOP) cone radii: the steps shrink towards zero as the
// cone's rim meets the surface, and each saves less than a full ray's step. Measured in docs/cone.md.
const float CONE_STOP = 0.1;

// The cone's slope, radius per unit of axial distance: the block's rays and the hit epsilon of each.
// The image plane is at distance 1 along u_cam_forward, a pixel pixel_angle() wide; a ray through plane
// point b makes with the axis through plane point c an angle whose sine is at most |b - c| / |b| <= |b - c|.
// The block's rays pass within K/2 pixels of its centre on each axis (jitter included); one more pixel of
// margin. Negative where the cone is too wide to be of use (tiny images): then nothing is skipped.
float cone_slope() {
    float half_side = 0.5 * float(u_cone_block) + 1.0;
    float sine = sqrt(2.0) * half_side * pixel_angle();
    if (sine > 0.5) return -1.0;
    float cosine = sqrt(1.0 - sine * sine);
    return (sine + quality_epsilon * footprint_angle()) / cosine;
}

// How far along `axis` from `ro` the cone of `slope` is free of the surface; `evals` counts DE evaluations.
real cone_march(vec3r ro, vec3 axis, real slope, inout int evals) {
    real step_scale = real(quality_step_factor * SCENE_STEP_FACTOR);
    real far = real(quality_max_distance);  // no ray goes farther (ray length >= axial distance)
#ifdef QUALITY_BOUNDING_NONE
    float bound = -1.0;  // march() uses no bound: neither does its start
#else
    float bound = scene_bound();
    if (bound >= 0.0) far = min(far, dot(-ro, vec3r(axis)) + real(bound));  // nothing of the bound lies beyond
#endif
    real a = 0.0;
    for (int i = 0; i < quality_max_steps; i++) {
        if (a > far) return real(SAFE_HUGE);  // the whole cone was free: every ray of the block misses
        vec3r x = ro + vec3r(axis) * a;
        real radius = a * slope;
        real slack = float_resolution(x) + 4.0 * REAL_EPSILON * a;  // rounding of x (and so of the ball's centre)
        real free = bound >= 0.0 ? length(x) - real(bound) : -real(SAFE_HUGE);
        if (free < 2.0 * radius + slack) {  // near or inside the bound: the DE decides
            free = max(free, de(x) * step_scale);
            evals += 1;
        }
        free -= slack;
        if (!(free > (1.0 + CONE_STOP) * radius)) break;  // (NaN stops too)
        a += (free - radius) / (1.0 + slope);
    }
    return a;
}

void main() {
    ivec2 block = ivec2(gl_FragCoord.xy) + u_cone_origin;
    vec3 axis = camera_direction((vec2(block) + 0.5) * float(u_cone_block));
    float slope = cone_slope();
    int evals = 0;
    real start = slope < 0.0 ? 0.0 : cone_march(u_cam_pos, axis, real(slope), evals);
    out_cone = vec4(float(start), float(evals), 0.0, 0.0);
}
