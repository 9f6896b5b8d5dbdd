// One object of a scene of objects: where it sits and its colours. The shader builder splices this file
// once per object (and per group) with object_ renamed (o0_, o1_, ...); the renderer sets the uniforms
// from the object's transform and material tables (the scene's colouring where it has no material).
uniform vec3 object_position;
uniform mat3 object_rotation; // world to object: the inverse of the object's rotation
uniform float object_scale;
uniform vec3 object_base;
uniform vec3 object_accent;
uniform float object_specular;
uniform float object_reflectivity;
uniform float object_id; // the object's number in the scene, depth first from 0, hidden ones counted

// A point in the object's own space. Distances there are object_scale times too small: the builder
// multiplies them back.
vec3 object_local(vec3 p) {
    return object_rotation * (p - object_position) / object_scale;
}

Material object_material() {
    return Material(object_base, object_accent, object_specular, object_reflectivity);
}

// The radius of a sphere about the parent's origin holding an object of local bound r (negative:
// unbounded, and so is the result).
float object_bound(float r) {
    return r < 0.0 ? -1.0 : length(object_position) + r * object_scale;
}

