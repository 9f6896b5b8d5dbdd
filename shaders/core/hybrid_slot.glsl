// One slot of a hybrid chain: which iterations of the chained orbit its formula takes. The shader
// builder splices this file once per slot with hybrid_slot_ renamed to the slot's prefix (h0_slot_,
// h1_slot_, ...), next to the slot's formula (fractals/NAME.glsl as h0, h1, ...); core/hybrid.glsl
// reads it through the hook HYBRID_SLOT_k_TURN. The keys are those of a [[hybrid.slots]] table.
// (No section header: a slot is not a table of its own in a scene; src/fractalview/hybrid_build.py
// reads these declarations.)
uniform int hybrid_slot_from;   // @param min=0 max=64 default=0 "First iteration the slot may take (iterations count from 0)"
uniform int hybrid_slot_to;     // @param min=0 max=64 default=64 "The slot takes the iterations before this one, none from it on"
uniform int hybrid_slot_repeat; // @param min=1 max=64 default=1 "Iterations in a row the slot takes each time its turn comes"

// How many iterations in a row the slot takes when its turn comes at iteration i: 0 outside its range.
int hybrid_slot_turn(int i) {
    return i >= hybrid_slot_from && i < hybrid_slot_to ? hybrid_slot_repeat : 0;
}
