"""bench scale's report from its figures (the run itself, minutes of 151-megapixel renders, is the
benchmark's): the growth stated against the targets, and each kind of file at the biggest size."""

from __future__ import annotations

from fractalview.bench import scale


def test_the_scale_report_states_memory_and_time_against_the_targets_and_each_kind_of_file(tmp_path):
    rows = [((1920, 1080), 2.07, 1.7, 300 << 20), ((16384, 9216), 151.0, 120.0, 430 << 20)]
    formats = [("PNG, 8 bits", 84.0, 427 << 20, 23 << 20), ("tiled EXR, depth and normal passes", 150.0, 600 << 20,
                                                              900 << 20)]
    scale._write(tmp_path, rows, (0.1, 0.2, 0.3), (0.2, 0.2, 0.3), formats)
    text = (tmp_path / "scale.md").read_text()
    assert "| 16384x9216 | 151.0 | 120.0 | 0.795 | 0.97 | 430 |" in text
    assert "at most 430 MB over every size (within the 1 GB target)" in text
    assert "| tiled EXR, depth and normal passes | 150.0 | 600 | 900 |" in text
    assert (tmp_path / "scale.csv").read_text().count("\n") == 3 and (tmp_path / "scale.png").stat().st_size > 5000
    scale._write(tmp_path, [rows[0], (rows[1][0], 151.0, 200.0, 2 << 30)], (0, 0, 0), (0, 0, 0))
    text = (tmp_path / "scale.md").read_text()
    assert "(over the 1 GB target)" in text and "(outside the 10% target" in text
