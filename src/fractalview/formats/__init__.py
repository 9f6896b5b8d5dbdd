"""File formats that know no Scene: bytes in, bytes out, each with its limits.

    png_stream.py, png16.py, png_text.py    PNGs written row by row, 16-bit PNGs, their text chunks
    tiff_stream.py, tiff_text.py            TIFFs (BigTIFF past 4 GiB) and their text tags
    exr_stream.py, exr_text.py              tiled OpenEXR written band by band, and its header text
    toml_text.py                            TOML as people write it (inline arrays)
    bounded_reader.py                       reading a chunk or attribute under a size limit
    files.py                                atomic writes: a temporary beside the output, then a rename

It imports only messages.py: a format is tested on bytes, and outputs/ and model/scene_io build on it.
"""
