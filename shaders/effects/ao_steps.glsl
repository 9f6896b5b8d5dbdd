// @effect stage=occlusion "Ambient occlusion from the march step count: rays that crawl through crevices take many steps"
uniform float ao_steps_strength; // @param min=0 max=4 default=1 "Darkening per unit of steps / reference"
uniform float ao_steps_reference; // @param min=1 max=1024 default=32 "Step count that darkens fully at strength 1"

float ao_steps_occlusion(Hit h, vec3 n) {
    return clamp(1.0 - ao_steps_strength * float(h.steps) / ao_steps_reference, 0.0, 1.0);
}
