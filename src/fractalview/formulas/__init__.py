"""The user's own formulas: GLSL files of fractals and shapes beside a scene or in the user's folder.

    new.py    `fractalview new`: a formula file from its template
    check.py  `fractalview check`: a formula compiled, its parameters checked, its DE tested as a bound
    embed.py  the formulas a scene uses carried in its pictures and farm tasks, and taken back

It imports library/, compose/ and the model; check.py renders through the package's default renderer.
"""
