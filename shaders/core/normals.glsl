// Surface normal from the DE's gradient, with taps spaced by the pixel footprint (a filtered normal:
// detail smaller than a pixel does not alias into sparkle). Chosen by [quality] normals.
vec3 surface_normal(vec3r p, real t, vec3 rd) {
    real e = max(real(quality_normal_epsilon * footprint_angle()) * t, float_resolution(p));
#ifdef QUALITY_NORMALS_CENTRAL
    vec2r k = vec2r(e, 0.0);
    vec3r g = vec3r(de(p + k.xyy) - de(p - k.xyy),
                  de(p + k.yxy) - de(p - k.yxy),
                  de(p + k.yyx) - de(p - k.yyx));
#else
    // Tetrahedral trick: 4 taps at the corners of a tetrahedron give the gradient up to scale.
    vec2r k = vec2r(1.0, -1.0);
    vec3r g = k.xyy * de(p + k.xyy * e) + k.yyx * de(p + k.yyx * e)
           + k.yxy * de(p + k.yxy * e) + k.xxx * de(p + k.xxx * e);
#endif
    // The gradient's length is tiny in a deep zoom: scale to unit size in the working precision first.
    return safe_normalize(vec3(g / max(max(abs(g.x), abs(g.y)), max(abs(g.z), real(SAFE_TINY)))), -rd);
}
