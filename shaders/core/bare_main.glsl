// Benchmark baseline only (fractalview bench effects): main() written by hand with no effect hooks at
// all: march, normal, Blinn-Phong, sky. A scene with no effects must cost the same as this.
layout(location = 0) out vec4 out_colour;

void main() {
    vec3 rd = camera_direction(gl_FragCoord.xy + u_tile_origin + u_jitter);
    Hit h = march(u_cam_pos, rd);
    vec3 colour = sky(rd);
    if (h.hit) colour = shade(colouring_base, lighting_specular, surface_normal(h.p, h.t, rd), -rd, 1.0, 1.0);
    out_colour = vec4(encode_srgb(colour), 1.0);
}
