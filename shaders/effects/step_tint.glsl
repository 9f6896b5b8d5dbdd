// @effect stage=after_frame "Tint by march step count: shows where the marcher works hardest"
uniform vec3 step_tint_colour;   // @param min=0 max=1 default=1.0,0.2,0.1 "Tint at the reference step count"
uniform float step_tint_reference; // @param min=1 max=4096 default=128 "Step count that tints fully"

vec3 step_tint_after_frame(vec3 colour, Hit h) {
    return mix(colour, step_tint_colour, clamp(float(h.steps) / step_tint_reference, 0.0, 1.0));
}
