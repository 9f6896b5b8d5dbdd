// Scalar types for positions and distances: float, or double under [quality] precision = "double".
// Code that touches positions along a ray (marcher, normals, shadows, AO, double-capable DEs) uses
// real/vec3r; colours and directions stay float. GLSL has no double sin, cos, pow, exp or log, so only
// DEs free of those (or that need them only where float's relative precision is enough) support double.
#ifdef QUALITY_PRECISION_DOUBLE
#define real double
#define vec2r dvec2
#define vec3r dvec3
#define vec4r dvec4
#define mat3r dmat3
const double REAL_EPSILON = 2.220446049250313e-16LF;
#else
#define real float
#define vec2r vec2
#define vec3r vec3
#define vec4r vec4
#define mat3r mat3
const float REAL_EPSILON = 1.1920929e-7;
#endif
