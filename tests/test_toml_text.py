"""toml_text: what tomli_w writes, with short arrays on one line, and nothing else changed."""

import tomllib

from hypothesis import given, strategies as st

import fractalview
from fractalview.formats import toml_text
from fractalview.model.scene_io import scene_to_toml

from conftest import ROOT

scalars = st.one_of(st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=False),
                    st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=12))
values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=5), max_leaves=12)
keys = st.text(alphabet="abcxyz_[],\"' =", min_size=1, max_size=6)
tables = st.recursive(st.dictionaries(keys, values, max_size=4),
                      lambda inner: st.dictionaries(keys, st.one_of(inner, st.lists(inner, min_size=1, max_size=3)),
                                                    max_size=3), max_leaves=8)


@given(tables)
def test_the_text_reads_back_as_the_data(data):
    assert tomllib.loads(toml_text.dumps(data)) == data


# tomli_w writes a multi-line string's "\r\n" as its line break, which reads back as "\n" (as TOML lets a
# parser do); what is written so, formulas' sources, is read from files with universal newlines
@given(st.dictionaries(keys, st.text(alphabet=st.characters(blacklist_characters="\r"), max_size=30), max_size=3))
def test_multiline_strings_read_back_too(data):
    assert tomllib.loads(toml_text.dumps({"f": data}, multiline_strings=True)) == {"f": data}


def test_a_vector_is_one_line_and_a_long_array_stays_as_it_was():
    text = toml_text.dumps({"position": [3.0, 0.0, 1.0], "long": list(range(40)), "stops": [[0.0, 1.0], [1.0, 0.5]]})
    assert "position = [3.0, 0.0, 1.0]\n" in text
    assert "stops = [[0.0, 1.0], [1.0, 0.5]]\n" in text
    assert "long = [\n    0,\n" in text  # over MAX_LINE on one line: as tomli_w wrote it


def test_a_saved_scene_reads_as_people_write_it():
    scene = fractalview.load_scene(ROOT / "scenes" / "mandelbulb.toml")
    text = scene_to_toml(scene)
    assert "position = [" in text and all(not line.startswith("    ") for line in text.splitlines())
    assert len(text.splitlines()) < 70  # 103 lines with an array's every number on a line of its own
