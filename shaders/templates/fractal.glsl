// @fractal "your own fractal (to start from: a sponge of folds, scaled about a corner)"
// What the DE is, and why its step factor is what it is: the distance to the unit box in the folded
// space, divided by scale^n. abs() and the sorting swaps are reflections (1-Lipschitz) and the scaling is
// undone exactly, so the DE is a lower bound of the distance to the set: step factor 1.
//
// Change anything. Then `fractalview check THIS_FILE` says whether the DE is still safe to march (and
// which step factor would make it so), and `fractalview list` shows the parameters as the panel will.
// The contract in full is shaders/CONTRACT.md, "A fractal file"; every global name starts with NAME_.

// The parameters: a uniform each, declared once with its range, default, group and help.
uniform int NAME_iterations; // @param min=1 max=8 default=4 group=Shape "Levels of holes"
uniform float NAME_scale;    // @param min=2 max=4 default=3 group=Shape "Scale per iteration"
uniform float NAME_hole;     // @param min=0 max=1 default=1 group=Shape "How far the corner moves along z (1: holes through)"

// The marcher takes this share of each DE as its step: lower it where the DE overshoots.
const float NAME_step_factor = 1.0;

// The radius of a sphere at the origin that holds the whole set: rays start where they enter it. Each
// map (x + c) / scale keeps the cube [-1, 1]^3 in itself, so the cube's corner sqrt(3) is enough.
float NAME_bound() {
    return 1.7321;
}

// The distance estimate. orbit_step() once per iteration feeds the orbit-trap colouring; orbit.degree is
// the map's growth per iteration; iteration_limit() lets the quality presets cap the iterations.
float NAME_de(vec3 p, inout Orbit orbit) {
    orbit.degree = NAME_scale;
    float s = NAME_scale;
    vec3 c = vec3(1.0, 1.0, NAME_hole) * (s - 1.0);
    float scale = 1.0;
    int count = iteration_limit(NAME_iterations);
    for (int i = 0; i < count; i++) {
        p = abs(p);
        if (p.x < p.y) p.xy = p.yx;
        if (p.x < p.z) p.xz = p.zx;
        if (p.y < p.z) p.yz = p.zy;
        p = s * p - c;
        if (p.z < -0.5 * c.z) p.z = -c.z - p.z; // the middle layer folded back: holes go through
        scale *= s;
        orbit_step(orbit, p);
    }
    return fBox(p, vec3(1.0)) / scale;
}
