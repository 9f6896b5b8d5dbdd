"""Float64 references for shaders/domain/NAME.glsl, one module per file: domain(points, params) folds
or repeats the points as the shader does, and bound(radius, params) is the bound of everything the
operation makes from an object of bound `radius` (negative when unbounded)."""
