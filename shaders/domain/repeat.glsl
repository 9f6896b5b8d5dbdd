// @domain "Repetition without end: a copy of the object in every cell of a lattice, one centred on the origin"
// p -> p - spacing round(p / spacing), per axis; spacing 0 leaves that axis alone (safe_div makes the
// cell index huge and 0 x huge is 0). The DE stays a lower bound while each copy keeps to its own cell
// (spacing at least twice the object's bound) and no copy is nearer across a cell face than the
// object is within its cell, as for a centred sphere or box. Unbounded: NAME_bound is negative.
uniform vec3 repeat_spacing; // @param min=0 max=1000 default=4,4,4 group=Cells "Distance between copies along x, y, z (0: no repetition on that axis)"

vec3 repeat_domain(vec3 p) {
    vec3 s = repeat_spacing;
    vec3 cell = floor(vec3(safe_div(p.x, s.x), safe_div(p.y, s.y), safe_div(p.z, s.z)) + 0.5);
    return p - s * cell;
}

float repeat_bound(float radius) {
    return -1.0;
}
