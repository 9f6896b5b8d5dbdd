// Engine uniforms: what the renderer feeds every program (see shaders/CONTRACT.md).
uniform vec2 u_resolution;   // size of the whole image in pixels
uniform float u_footprint_height;  // height in pixels of the picture whose pixels size every epsilon: the
                                   // image's own, or the finer one a coarse preview samples
uniform vec2 u_tile_origin;  // lower-left pixel of this draw in the whole image (tiles join without seams)
uniform vec2 u_jitter;       // sub-pixel offset of this anti-aliasing pass, in pixels
uniform vec3r u_cam_pos;       // double under precision = "double": deep zooms need the eye exact
uniform vec3 u_cam_forward;  // unit vectors of the camera basis
uniform vec3 u_cam_right;
uniform vec3 u_cam_up;
uniform float u_tan_half_fov; // tan(vertical fov / 2)
uniform vec3 u_world_up;     // the scene's up ([camera] up, normalised): the sky's zenith
