// Camera rays and the pixel footprint that scales every epsilon.

// Angle subtended by one pixel at unit distance (radians): how far apart the rays are.
float pixel_angle() {
    return 2.0 * u_tan_half_fov / u_resolution.y;
}

// The same for a pixel of the picture that sets the epsilons, epsilon(t) = k * t * footprint_angle():
// the image's own pixel, or, for a coarse preview, the pixel of the picture it previews, so that the
// preview's rays hit where that picture's do (a sparse sampling of it, not a swollen surface).
float footprint_angle() {
    return 2.0 * u_tan_half_fov / u_footprint_height;
}

// The primary ray through a pixel position given in whole-image pixels (origin lower left).
vec3 camera_direction(vec2 pixel) {
    vec2 ndc = (pixel - 0.5 * u_resolution) / (0.5 * u_resolution.y);
    return normalize(u_cam_forward + u_tan_half_fov * (ndc.x * u_cam_right + ndc.y * u_cam_up));
}

// The ray of each sample: from the eye, or from a point of a thin lens.
#include "core/lens.glsl"
