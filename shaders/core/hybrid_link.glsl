// One slot of a hybrid chain, spliced as hk (every hybrid_link_ below becomes hk_) right after the slot's
// formula, `fractals/NAME.glsl as hk`: the steps and step factor of slots 0 to k, each slot calling the
// one before it through a name the shader builder (src/fractalview/compose/hybrid_build.py) defines:
//   hk_SLOT                     the slot's number, k
//   hk_AFTER_MAP                slot k - 1's hk_chain_map (none for slot 0)
//   hk_AFTER_STEP_FACTOR        slot k - 1's hk_chain_step_factor (none for slot 0)
// core/hybrid.glsl calls the last slot's, HYBRID_MAP and HYBRID_STEP_FACTOR.

// One step of the formula of the iteration's slot, if it is one of slots 0 to k.
void hybrid_link_chain_map(int slot, inout vec3 z, inout float dr) {
#ifdef hybrid_link_AFTER_MAP
    hybrid_link_AFTER_MAP(slot, z, dr);
#endif
    if (slot == hybrid_link_SLOT) hybrid_link_map(z, dr);
}

// The smallest of the declared step factors of slots 0 to k.
float hybrid_link_chain_step_factor() {
#ifdef hybrid_link_AFTER_STEP_FACTOR
    return min(hybrid_link_AFTER_STEP_FACTOR(), hybrid_link_step_factor);
#else
    return min(1.0, hybrid_link_step_factor);
#endif
}
