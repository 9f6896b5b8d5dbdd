// One modifier slot of a scene node: deformation j (spliced as oN_dj) or domain operation j (as oN_mj),
// every tree_modifier_ below becoming that prefix. The shader builder (src/fractalview/compose/tree_build.py)
// splices it for each of a node's MAX_MODIFIERS slots of each kind, after the slot's own file under the
// same prefix where it has one, and defines what it reads:
//   oN_dj_DEFORM, and oN_dj_POINT    the node has deformation j, which moves the point (kind=point) or
//     or oN_dj_DISTANCE             changes the distance (kind=distance)
//   oN_mj_DOMAIN                    domain operation j folds or repeats the point
// An empty slot defines none: its functions are the identity, so core/tree_node.glsl applies every slot
// in order, one line per chain.
vec3 tree_modifier_point(vec3 q) {
#ifdef tree_modifier_POINT
    return tree_modifier_deform(q);
#else
#ifdef tree_modifier_DOMAIN
    return tree_modifier_domain(q);
#else
    return q;
#endif
#endif
}

float tree_modifier_distance(vec3 q, float d) {
#ifdef tree_modifier_DISTANCE
    return tree_modifier_displace(q, d);
#else
    return d;
#endif
}

// The steepness so far times how much steeper the slot can make the DE within reach of the origin (a
// domain operation, or an empty slot: the steepness as it came).
float tree_modifier_steepness(float reach, float steepness) {
#ifdef tree_modifier_DEFORM
    return steepness * tree_modifier_lipschitz(reach);
#else
    return steepness;
#endif
}

// The bound of what the slot makes of an object of bound r.
float tree_modifier_radius(float r) {
#ifdef tree_modifier_DOMAIN
    r = tree_modifier_bound(r);
#endif
#ifdef tree_modifier_DEFORM
    r = tree_modifier_bound(r);
#endif
    return r;
}
