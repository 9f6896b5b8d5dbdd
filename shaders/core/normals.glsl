// Surface normal from the DE's gradient, with taps spaced by the pixel footprint (a filtered normal:
// detail smaller than a pixel does not alias into sparkle). Chosen by [quality] normals.
vec3 surface_normal(vec3 p, float t, vec3 rd) {
    float e = max(quality_normal_epsilon * pixel_angle() * t, float_resolution(p));
#ifdef QUALITY_NORMALS_CENTRAL
    vec2 k = vec2(e, 0.0);
    vec3 g = vec3(de(p + k.xyy) - de(p - k.xyy),
                  de(p + k.yxy) - de(p - k.yxy),
                  de(p + k.yyx) - de(p - k.yyx));
#else
    // Tetrahedral trick: 4 taps at the corners of a tetrahedron give the gradient up to scale.
    vec2 k = vec2(1.0, -1.0);
    vec3 g = k.xyy * de(p + k.xyy * e) + k.yyx * de(p + k.yyx * e)
           + k.yxy * de(p + k.yxy * e) + k.xxx * de(p + k.xxx * e);
#endif
    return safe_normalize(g, -rd);
}
