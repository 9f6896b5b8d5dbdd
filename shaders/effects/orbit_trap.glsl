// @effect stage=orbit_step,surface_colour excludes=iteration_colour "Orbit-trap colouring: colour by how close the orbit came to a shape"
uniform int orbit_trap_shape;    // @param choices=point|line|circle|cross default=point "Trap shape"
uniform vec3 orbit_trap_centre;  // @param min=-4 max=4 default=0,0,0 "Trap position"
uniform float orbit_trap_radius; // @param min=0 max=4 default=1 "Radius of the circle trap"
uniform float orbit_trap_scale;  // @param min=0.01 max=100 default=1 "Palette position per unit of trap distance"

// Distance from an orbit point to the trap (line: the y axis; circle: radius r in the xz plane;
// cross: the x and z axes), all through the trap centre.
float orbit_trap_distance(vec3 z) {
    vec3 q = z - orbit_trap_centre;
    if (orbit_trap_shape == 0) return length(q);
    if (orbit_trap_shape == 1) return length(q.xz);
    if (orbit_trap_shape == 2) return length(vec2(length(q.xz) - orbit_trap_radius, q.y));
    return min(length(q.yz), length(q.xy));
}

// Each iteration of the fractal: the closest the orbit has come to the trap.
void orbit_trap_orbit_step(inout Orbit orbit, vec3 z) {
    orbit.trap = min(orbit.trap, orbit_trap_distance(z));
}

vec3 orbit_trap_surface_colour(Hit h, vec3 n) {
    return palette(orbit_trap_scale * h.orbit.trap);
}
