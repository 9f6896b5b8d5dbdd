// @shape exact=true "Capped cone (frustum) along the z axis: base radius at z = -h, top radius at z = +h"
// DE: in the half-plane (distance from the axis, z) the solid is the trapezoid with corners (0, -h),
// (base, -h), (top, h), (0, h). Its exact distance is the distance to the nearest of the three boundary
// segments off the axis (bottom cap, side, top cap), negative where the point is inside the trapezoid.
// A surface of revolution's nearest point lies in p's own half-plane, so this is the exact 3D distance.
// The base radius stays positive, so the solid never thins to a segment (a top of 0 is a pointed cone).
uniform float cone_base_radius; // @param min=0.01 max=10 default=1 group=Shape "Radius at the base (z = -half_height)"
uniform float cone_top_radius;  // @param min=0 max=10 default=0 group=Shape "Radius at the top (z = +half_height); 0 is a pointed cone"
uniform float cone_half_height; // @param min=0.01 max=10 default=1 group=Shape "Half the height"

float cone_bound() {
    return length(vec2(max(cone_base_radius, cone_top_radius), cone_half_height));
}

// Squared distance from q to the segment from a to b (a point when a = b: the top of a pointed cone).
float cone_segment2(vec2 q, vec2 a, vec2 b) {
    vec2 ab = b - a;
    vec2 d = q - a - ab * clamp(safe_div(dot(q - a, ab), dot(ab, ab)), 0.0, 1.0);
    return dot(d, d);
}

float cone_de(vec3 p) {
    float h = cone_half_height;
    vec2 q = vec2(length(p.xy), p.z);
    vec2 base = vec2(cone_base_radius, -h), top = vec2(cone_top_radius, h);
    float d2 = min(cone_segment2(q, base, top), min(cone_segment2(q, vec2(0.0, -h), base),
                                                    cone_segment2(q, vec2(0.0, h), top)));
    // Inside: between the caps, and on the axis side of the side line (a cross product, no division).
    bool inside = abs(q.y) <= h && (q.x - base.x) * (2.0 * h) - (top.x - base.x) * (q.y + h) <= 0.0;
    return inside ? -sqrt(d2) : sqrt(d2);
}
