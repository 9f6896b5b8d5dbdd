// @fractal "A fractal tree: a capsule trunk, and per level a move to the tip, a fold into two branches, a tilt, a twist and a scale"
// Each level moves space to the parent branch's tip, folds x (abs: two mirrored children), rotates the
// child's direction (angle off the parent in the fold plane) onto +y, turns it by the twist about its own
// axis and scales by 1 / length_ratio, so every branch is the unit capsule from (0,0,0) to (0,1,0) of its
// own frame, with local radius thickness * (thickness_ratio / length_ratio)^level.
// DE: the minimum over the levels of that capsule's exact distance times length_ratio^level (the scale
// divided back). Step factor 1: moves, folds and rotations are 1-Lipschitz and the scaling is undone, so
// each term, and their minimum, is 1-Lipschitz and zero on the set (the union of the folded capsules,
// reference/tree.py's inside()): a lower bound. Measured: 0 violated balls in 6000 uniform and 6000
// near-surface points x 300 taps; balls of 1.2 DE already hold tree points at 1.0 DE (the DE is exact).
// Colouring: orbit.iterations is the level of the nearest branch (0 the trunk), not the iterations run
// (every point runs them all), so colouring effects shade the tree by level.
uniform int tree_iterations;        // @param min=1 max=16 default=9 group=Shape "Branching levels above the trunk"
uniform float tree_angle;           // @param min=0 max=90 default=28 group=Shape unit=degrees "Angle between a branch and its parent, degrees"
uniform float tree_length_ratio;    // @param min=0.3 max=0.9 default=0.72 group=Shape "Length of a branch over its parent's"
uniform float tree_thickness_ratio; // @param min=0.3 max=1 default=0.62 group=Shape "Radius of a branch over its parent's"
uniform float tree_thickness;       // @param min=0.005 max=0.3 default=0.07 group=Shape "Radius of the trunk (its length is 1)"
uniform float tree_twist;           // @param min=0 max=180 default=90 group=Twist unit=degrees "Turn of each level's branching plane about the branch, degrees"

const float tree_step_factor = 1.0;

// From the base, a point of the tree is at most the sum of the branch lengths along its path plus the
// largest radius away: 1 / (1 - length_ratio) + thickness (radii only shrink, thickness_ratio <= 1).
float tree_bound() {
    return 1.01 * (1.0 / (1.0 - tree_length_ratio) + tree_thickness);
}

// The unit capsule along +y: exact distance.
float tree_branch(vec3 p, float radius) {
    return length(vec3(p.x, p.y - clamp(p.y, 0.0, 1.0), p.z)) - radius;
}

float tree_de(vec3 p, inout Orbit orbit) {
    float lr = tree_length_ratio;
    orbit.degree = 1.0 / lr;
    mat3 turn = rotation_xyz(vec3(0.0, tree_twist, 0.0)) * rotation_xyz(vec3(0.0, 0.0, tree_angle));
    float radius = tree_thickness;
    float grow = tree_thickness_ratio / lr;
    vec3 z = p;
    float scale = 1.0;
    float d = tree_branch(z, radius);
    int nearest = 0;
    float nearest_radius = length(z);
    int count = iteration_limit(tree_iterations);
    for (int i = 0; i < count; i++) {
        z.y -= 1.0;
        z.x = abs(z.x);
        z = turn * z / lr;
        scale *= lr;
        radius *= grow;
        orbit_step(orbit, z);
        float branch = tree_branch(z, radius) * scale;
        if (branch < d) {
            d = branch;
            nearest = i + 1;
            nearest_radius = length(z);
        }
    }
    orbit.iterations = nearest;
    orbit.radius = nearest_radius;
    return d;
}
