"""The scene model: the Scene, one validated value holding everything a render needs, and its parts.

    scene.py         the Scene and scene_from_dict (every value checked, one line per problem)
    sections.py      the always-present sections (camera, quality's renderer settings) and object paths
    scene_objects.py, scene_lights.py, scene_hybrid.py, scene_formulas.py: its objects, lights, hybrid
                     slots and the formula files a scene names by path
    scene_io.py      TOML files, and the scene a PNG, EXR or TIFF carries
    object_edits.py, light_edits.py: edits that give a new Scene
    presets.py       the quality presets (quality_presets.toml)
    palettes.py, oklab.py: colour palettes and the colour space they blend in
    camera_frame.py  a view's orthonormal frame (and when a view has none)
    tables.py        the checks every table shares

It imports library/ (declarations), formats/ (toml_text, the pictures' text chunks), animation/ (the
Scene parses [animation] with it; animation/ reads only sections.py and tables.py back) and, for the
hybrid's slot schedule and a picture's embedded formulas, compose.hybrid_build and formulas.embed.
No GL, no window.
"""
