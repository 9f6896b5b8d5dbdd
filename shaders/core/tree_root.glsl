// A scene of objects as the scene: its top-level objects joined in order (core/tree_node.glsl), after
// every node. The shader builder defines, before including this file:
//   TREE_DISTANCE, TREE_RADIUS   the last top-level node's joined_distance and joined_radius (none: every
//                                object is hidden, and the scene is empty)
//   TREE_STEPS                   the last node's STEPS, depth first: the operators' step factor times the
//                                fractals' (TREE_OPERATORS_STEP_FACTOR where there is no node)
#define SCENE_GIVEN // scene_de, scene_bound and SCENE_STEP_FACTOR are this file's (core/distance.glsl)

float tree_distance(vec3 p, inout Orbit orbit, inout Material material) {
#ifdef TREE_DISTANCE
    return TREE_DISTANCE(p, orbit, material);
#else
    return SAFE_HUGE;
#endif
}

real scene_de(vec3r point, inout Orbit orbit) {
    Material unused;
    return real(tree_distance(vec3(point), orbit, unused));
}

float scene_bound() {
#ifdef TREE_RADIUS
    return TREE_RADIUS();
#else
    return 1.0;
#endif
}

// Each object's material, blended where a smooth operator joins two: core/lighting.glsl's material_at().
#define SCENE_MATERIALS
Material scene_material(vec3 p) {
    Orbit orbit = orbit_start();
    Material material;
    tree_distance(p, orbit, material);
    return material;
}

#define SCENE_STEP_FACTOR (TREE_STEPS)
