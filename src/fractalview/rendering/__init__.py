"""Rendering a Scene into a Frame on a GL context (moderngl).

    context.py      the headless context: EGL where the system has it, else the platform's standalone one
    renderer.py     programs per composed source and library generation, uniforms, tiles, passes
    frame.py        a rendered frame's arrays (colour, depth, normals, steps, object id ...)
    adaptive_aa.py  adaptive anti-aliasing: more samples where a pixel is noisy
    cone.py         the cone pre-pass that gives each ray a start distance
    lens.py         depth of field: the thin lens's uniforms and sample offsets

It imports the model, library/ and compose/; nothing here writes a file (outputs/ does).
"""
