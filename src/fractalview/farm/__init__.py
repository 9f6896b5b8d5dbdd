"""The render farm: frames and poster tiles as tasks on Dask distributed (the optional `[farm]` extra).

    tasks.py     what a worker runs: a frame or a region of an image, by the same renderer as at home,
                 one per worker process on one thread that owns its GL context, its programs cached
    cluster.py   a client on a local cluster of N worker processes, or on a cluster already running
    stream.py    tasks submitted a window ahead, results handed back in order, a failure by its number

A task is (plain scene, size, region, the samples' scenes, the user's formulas they use) -> 8-bit
pixels; scenes travel as their TOML text and formulas as their source (formula_embed.carried), so a
worker with none of the client's files rebuilds exactly the scene the client has (TOML keeps every float
as repr writes it) and the output is byte for byte what the in-process path writes. Dask schedules,
retries, moves the data and reruns the tasks of a worker that died.

It imports the model, compose, rendering, outputs (the pixels of a frame) and formulas (the formulas
tasks carry); outputs/animate.py and the command line submit to it.
"""
