"""Float64 references for shaders/deform/NAME.glsl, one module per file: deform(points, params) for a
point deformation (the point handed to the object's DE) or displace(points, d, params) for a distance
deformation, lipschitz(radius, params) (how much steeper the deformed DE can be within `radius` of the
origin) and bound(radius, params) (the deformed object's bound given the object's)."""
