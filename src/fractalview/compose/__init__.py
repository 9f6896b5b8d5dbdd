"""Composing a scene's fragment shader from the library: Python writes #version, #define and #include
lines and the library's GLSL does the rest.

    shader_build.py  the composed program of a scene (cached per structure and library generation),
                     the stages effects hook into, compile errors mapped back to shaders/FILE:LINE
    tree_build.py    a scene of objects: each node's files under its own prefix, and their joins
    hybrid_build.py  a hybrid: each slot's formula under its prefix, chained by core/hybrid.glsl
    light_build.py   the scene's lights, each kind's file under its prefix

It imports library/ and the scene model (model/: what a scene is made of); never rendering/ or a GL
context, so a program can be composed and read on a machine with no GPU.
"""
