// One slot of a hybrid chain: which iterations of the chained orbit its formula takes, the keys of a
// [[hybrid.slots]] table. Declared here, once; src/fractalview/compose/hybrid_build.py reads the declarations and
// works out from them which slot takes each iteration, for every pixel at once (u_hybrid_schedule in
// core/hybrid.glsl), so no program includes this file. (No section header: a slot is not a table of its
// own in a scene.)
uniform int hybrid_slot_from;   // @param min=0 max=64 default=0 "First iteration the slot may take (iterations count from 0)"
uniform int hybrid_slot_to;     // @param min=0 max=64 default=64 "The slot takes the iterations before this one, none from it on"
uniform int hybrid_slot_repeat; // @param min=1 max=64 default=1 "Iterations in a row the slot takes each time its turn comes"
