"""The shader library: the GLSL files under shaders/ and what Python reads from them.

    catalog.py       what shaders/ (and the user's folders) offer: fractals, shapes, operators, effects,
                     lights, sections, each a declared Unit; generation() counts its reloads
    declarations.py  the // @param ... lines of a GLSL file as Params and Units
    preprocessor.py  #include (optionally `as PREFIX`) and #define, on strings
    paths.py         where shaders/, scenes/ and palettes/ are, in a checkout and in a wheel

It imports only messages.py: everything that composes or compiles keys its caches on
catalog.generation(), so that the library never calls back into its users.
"""
