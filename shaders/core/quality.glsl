// @section quality "Accuracy knobs: every one trades time for error (docs/accuracy.md)"
uniform float quality_epsilon;      // @param min=0.01 max=16 default=1 "Hit when DE < epsilon x pixel footprint at the ray length"
uniform int quality_max_steps;      // @param min=8 max=4096 default=256 "March steps per ray before giving up"
uniform float quality_max_distance; // @param min=0.1 max=1e7 default=100 "Longest ray, in scene units"
uniform int quality_iterations;     // @param min=1 max=1024 default=1024 "Cap on every fractal's iteration count"
uniform float quality_step_factor;  // @param min=0.1 max=2 default=1 "Multiplies every march step (under 1 for DEs that overestimate)"
uniform float quality_relaxation;   // @param min=1 max=1.95 default=1.2 "Over-relaxation omega of enhanced sphere tracing (1: plain; 1.2 measured to save 5% of DE evaluations at equal error)"
uniform float quality_normal_epsilon; // @param min=0.01 max=16 default=0.5 "Normal tap spacing as a multiple of the pixel footprint"
uniform int quality_shadow_steps;   // @param min=4 max=1024 default=64 "March steps of a shadow ray"
uniform float quality_shadow_epsilon; // @param min=0.01 max=16 default=1 "Shadow ray hit threshold, in pixel footprints at the surface"
// @option bounding choices=sphere|none default=sphere "March only inside the fractal's bounding sphere, or along the whole ray"
// @option precision choices=float|double default=float "Working precision of positions and distances (double: deep zooms, for fractals that declare it)"
// @option normals choices=tetra|central default=tetra "Normal estimator: tetrahedral 4 taps or central differences 6 taps"

// The iteration count a fractal runs: its own parameter, capped by the quality setting.
int iteration_limit(int declared) {
    return min(declared, quality_iterations);
}
