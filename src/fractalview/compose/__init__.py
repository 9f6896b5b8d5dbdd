"""Composing a scene's fragment shader from the library: Python writes #version, #define and #include
lines and the library's GLSL does the rest.

    shader_build.py  the composed program of a scene (cached per structure and library generation),
                     the stages effects hook into, compile errors mapped back to shaders/FILE:LINE
    tree_build.py    a scene of objects: each node's files and core/tree_node.glsl under its own prefix
    hybrid_build.py  a hybrid: each slot's formula under its prefix, chained by core/hybrid.glsl
    light_build.py   the scene's lights, each kind's file under its prefix

Each stage effects hook into is a file of shaders/core/stages/ (its hook, signature and default): the
builder names the scene's effects of it in #defines and writes no GLSL code.

It imports library/ and the scene model (model/: what a scene is made of); never rendering/ or a GL
context, so a program can be composed and read on a machine with no GPU.
"""
