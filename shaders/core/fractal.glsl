// One fractal as the scene: the core's scene_de, scene_bound and SCENE_STEP_FACTOR are the fractal's.
// Spliced after the fractal's file under the fractal's name as prefix (src/fractalview/compose/shader_build.py),
// so that the three names below that it renames are the fractal's own: its DE, bound and step factor.
#define SCENE_GIVEN
real scene_de(vec3r p, inout Orbit orbit) { return fractal_de(p, orbit); }
float scene_bound() { return fractal_bound(); }
const float SCENE_STEP_FACTOR = fractal_step_factor;
