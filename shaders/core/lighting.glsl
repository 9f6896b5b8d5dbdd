// @section lighting "A sun (Blinn-Phong) and a sky gradient"
uniform vec3 lighting_sun_direction; // @param min=-1 max=1 default=0.5,0.8,0.6 "Direction towards the sun (normalised by the shader)"
uniform vec3 lighting_sun_colour;    // @param min=0 max=4 default=1.0,0.95,0.85 "Sun colour and strength"
uniform vec3 lighting_sky_zenith;    // @param min=0 max=1 default=0.28,0.45,0.75 "Sky colour overhead"
uniform vec3 lighting_sky_horizon;   // @param min=0 max=1 default=0.75,0.8,0.85 "Sky colour at the horizon"
uniform float lighting_ambient;      // @param min=0 max=2 default=0.25 "Strength of the sky's ambient light"
uniform float lighting_specular;     // @param min=0 max=2 default=0.4 "Specular strength"
uniform float lighting_shininess;    // @param min=1 max=512 default=32 "Blinn-Phong exponent"

vec3 sun_direction() {
    return safe_normalize(lighting_sun_direction, vec3(0.0, 1.0, 0.0));
}

vec3 sky(vec3 rd) {
    float up = clamp(dot(rd, u_world_up) * 0.5 + 0.5, 0.0, 1.0);
    vec3 colour = mix(lighting_sky_horizon, lighting_sky_zenith, up);
    float sun = max(dot(rd, sun_direction()), 0.0);
    return colour + lighting_sun_colour * 0.25 * pow(sun, 256.0);
}

// The material at a hit: the scene's [colouring] with the lighting's specular or, in a scene of
// objects, its objects' materials blended there (scene_material, from the shader builder).
Material material_at(vec3 p) {
#ifdef SCENE_MATERIALS
    return scene_material(p);
#else
    return Material(colouring_base, colouring_accent, lighting_specular, colouring_reflectivity);
#endif
}

// Blinn-Phong for a light towards l: (diffuse, specular), one copy for the sun and the lights.
vec2 blinn_phong(vec3 n, vec3 l, vec3 view) {
    float diffuse = max(dot(n, l), 0.0);
    vec3 half_vector = safe_normalize(l + view, n);
    float specular = diffuse > 0.0 ? pow(max(dot(n, half_vector), 0.0), lighting_shininess) : 0.0;
    return vec2(diffuse, specular);
}

// Blinn-Phong from the sun (scaled by shadow visibility) plus sky ambient (scaled by occlusion).
vec3 shade(vec3 albedo, float specular_strength, vec3 n, vec3 view, float visibility, float occlusion) {
    vec2 sun = blinn_phong(n, sun_direction(), view);
    float diffuse = sun.x, specular = sun.y;
    vec3 ambient = mix(lighting_sky_horizon, lighting_sky_zenith, dot(n, u_world_up) * 0.5 + 0.5);
    vec3 direct = lighting_sun_colour * visibility;
    return albedo * (lighting_ambient * ambient * occlusion + diffuse * direct)
         + specular_strength * specular * direct;
}

vec3 encode_srgb(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
