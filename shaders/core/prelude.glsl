// What a fractal file may use: engine uniforms, quality knobs, safe math, transforms and the orbit record.
#include "core/precision.glsl"
#include "core/uniforms.glsl"
#include "core/quality.glsl"
#include "core/safe_math.glsl"
#include "core/transforms.glsl"
#include "core/complex.glsl"
#include "core/colouring.glsl"
#include "core/orbit.glsl"
