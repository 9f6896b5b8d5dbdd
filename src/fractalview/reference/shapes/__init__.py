"""Float64 NumPy references for the analytic shapes, one module per file in shaders/shapes/, named alike.

Each module offers de(points, params) (the signed distance, negative inside), bound(params) (radius of a
sphere at the origin holding the shape, negative when it is unbounded), inside(points, params) (membership
written independently of de, for the sign tests) and EXACT (True when de is the exact Euclidean distance,
outside and inside). points is an N x 3 float64 array, params the object's parameter table with every key.
They are the oracle for the shader's shapes and for the float64 reference of a composed scene.
"""
