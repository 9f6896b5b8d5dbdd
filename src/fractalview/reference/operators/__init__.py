"""Float64 references for shaders/operators/NAME.glsl, one module per file: op(a, b, params) returns
(distance, share of b in the material) for arrays a and b, and LIPSCHITZ is the file's declared bound on
the Lipschitz constant of the result when a and b are 1-Lipschitz (tests/test_operators_reference.py
measures it)."""
