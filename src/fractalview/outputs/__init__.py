"""What a render writes: pictures with their scene embedded, of any size, and animations.

    image_io.py      8-bit PNGs of a frame (save_png)
    exr_io.py        EXRs of a frame and its passes (save_exr)
    passes.py        the EXR passes a frame has (depth, normal, ao, steps, object_id)
    band_files.py    a PNG, 16-bit PNG, EXR or TIFF written band by band
    big_render.py    a render of any size in bounded memory, with a checkpoint to resume from
    render_output.py what an output path and the flags ask for (format, bit depth, passes)
    render_record.py what a picture was rendered with, recorded beside its scene, read back
    animate.py       an animation's frames or H.264 video, in this process or on the farm

It imports the model, rendering/, playback/, formats/ and, for an animation on the farm, farm/.
"""
