// One node of a scene of objects: its distance in its parent's space, its bound, and what it and the
// siblings before it make, joined in order. The shader builder (src/fractalview/compose/tree_build.py)
// splices this file once per visible node, `as oN` (every tree_node_ below becomes oN_), after the node's
// own files under the same prefix: core/object.glsl as oN (transform, material, id), its shape or fractal
// as oN_f, its operator as oN_op, its deformations as oN_d0 ... oN_d3 and its domain operations as
// oN_m0 ... oN_m3, and core/tree_modifier.glsl as each of oN_d0 ... oN_d3 and oN_m0 ... oN_m3 (MAX_MODIFIERS
// slots of each kind, an empty slot the identity: its hooks, oN_dj_DEFORM, oN_dj_POINT, oN_dj_DISTANCE and
// oN_mj_DOMAIN, are that file's), so the slots apply in order, one line per chain. The nodes come callees first (members before their group, earlier siblings before
// later ones), and the builder defines, under the node's prefix, what this file reads:
//   oN_SHAPE, oN_FRACTAL or oN_GROUP      what the node is
//   oN_MEMBERS_DISTANCE, _RADIUS          a group with visible members: its last member's
//                                         tree_node_joined_distance and tree_node_joined_radius
//   oN_AFTER_DISTANCE, _RADIUS            a node after a sibling: that sibling's joined_distance, joined_radius
//   oN_STEPS_BEFORE                       the STEPS of the node before it, depth first (the first node's:
//                                         TREE_OPERATORS_STEP_FACTOR, 1 / the steepest operator's lipschitz)

// The node's bound about its parent's origin: its own (its shape's, fractal's or members'), through each
// deformation in order, then each domain operation, the outermost (m0) last, then its transform.
float tree_node_own_radius() {
#ifdef tree_node_GROUP
#ifdef tree_node_MEMBERS_RADIUS
    return tree_node_MEMBERS_RADIUS();
#else
    return 1.0;
#endif
#else
    return tree_node_f_bound();
#endif
}

float tree_node_radius() {
    float r = tree_node_own_radius();
    r = tree_node_d3_radius(tree_node_d2_radius(tree_node_d1_radius(tree_node_d0_radius(r))));
    r = tree_node_m0_radius(tree_node_m1_radius(tree_node_m2_radius(tree_node_m3_radius(r))));
    return tree_node_bound(r);
}

// The node's distance at p (its parent's space): the domain operations in order, then the point
// deformations, the DE, the distance deformations; a leaf sets the material and the object id there.
float tree_node_distance(vec3 p, inout Orbit orbit, inout Material material) {
    vec3 q = tree_node_local(p);
    float radius = tree_node_own_radius();
    float reach = radius < 0.0 ? quality_max_distance : radius; // where the deformations' steepness counts
    q = tree_node_m3_point(tree_node_m2_point(tree_node_m1_point(tree_node_m0_point(q))));
    q = tree_node_d3_point(tree_node_d2_point(tree_node_d1_point(tree_node_d0_point(q))));
#ifdef tree_node_GROUP
#ifdef tree_node_MEMBERS_DISTANCE
    float d = tree_node_MEMBERS_DISTANCE(q, orbit, material);
#else
    float d = SAFE_HUGE;
#endif
#else
    material = tree_node_material();
    g_object_id = tree_node_id;
#ifdef tree_node_FRACTAL
    float d = float(tree_node_f_de(vec3r(q), orbit));
#else
    float d = tree_node_f_de(q);
#endif
#endif
    d = tree_node_d3_distance(q, tree_node_d2_distance(q, tree_node_d1_distance(q, tree_node_d0_distance(q, d))));
    // the deformed DE is divided by how much steeper the deformations can make it, within the node's bound
    float steepness = tree_node_d3_steepness(reach, tree_node_d2_steepness(reach, tree_node_d1_steepness(reach,
        tree_node_d0_steepness(reach, 1.0))));
    return d * tree_node_scale / steepness;
}

// The siblings up to this node, joined in order: what came before (a) and this node (b) by this node's
// operator. The orbit and the object id are the side's that takes the material (share over a half).
float tree_node_joined_distance(vec3 p, inout Orbit orbit, inout Material material) {
#ifdef tree_node_AFTER_DISTANCE
    float d = tree_node_AFTER_DISTANCE(p, orbit, material);
    Orbit other = orbit_start();
    Material theirs;
    float ours = g_object_id;
    float e = tree_node_distance(p, other, theirs);
    vec2 joined = tree_node_op_op(d, e);
    if (joined.y > 0.5) orbit = other;
    else g_object_id = ours;
    material = mix_material(material, theirs, joined.y);
    return joined.x;
#else
    return tree_node_distance(p, orbit, material);
#endif
}

// The radius holding the siblings up to this node (negative: one of them is unbounded).
float tree_node_joined_radius() {
#ifdef tree_node_AFTER_RADIUS
    return bound_join(tree_node_AFTER_RADIUS(), tree_node_radius(), tree_node_op_margin());
#else
    return tree_node_radius();
#endif
}

// The scene's step factor so far, depth first: each fractal's declared one multiplies it.
#ifdef tree_node_FRACTAL
#define tree_node_STEPS (tree_node_STEPS_BEFORE * tree_node_f_step_factor)
#else
#define tree_node_STEPS tree_node_STEPS_BEFORE
#endif
