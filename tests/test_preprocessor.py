"""The preprocessor on strings: no GL context needed."""

import pytest

from fractalview.library.preprocessor import PreprocessError, compose


def loader(files):
    def load(name):
        if name not in files:
            raise FileNotFoundError(name)
        return files[name]
    return load


def test_include_is_spliced_with_line_markers():
    files = {"a.glsl": "float a;\nfloat a2;"}
    out = compose('#version 330 core\n#include "a.glsl"\nfloat main_line;\n', "<root>", loader(files))
    lines = out.source.splitlines()
    assert lines[0] == "#version 330 core"
    assert lines[1:4] == ["#line 100001 1", "float a;", "float a2;"]
    # back in the root: the next line is the root's line 3
    assert lines[4:6] == ["#line 3 0", "float main_line;"]
    assert out.files == ("<root>", "a.glsl")
    assert out.where(1, 2) == "a.glsl:2"
    assert out.where(0, 100002) == "a.glsl:2"  # drivers that report every message as string 0


def test_recursive_include_and_include_once():
    files = {"a": '#include "b"\nA', "b": '#include "c"\nB', "c": "C"}
    out = compose('#version 330 core\n#include "a"\n#include "c"\n', "r", loader(files))
    body = [l for l in out.source.splitlines() if not l.startswith("#")]
    assert body == ["C", "B", "A"]  # c only once


def test_include_cycle_is_refused_with_the_chain():
    files = {"a": '#include "b"', "b": '#include "a"'}
    with pytest.raises(PreprocessError, match=r"b:1: include cycle: r -> a -> b -> a"):
        compose('#version 330 core\n#include "a"\n', "r", loader(files))


def test_missing_include_names_file_and_line():
    with pytest.raises(PreprocessError, match=r"r:3: cannot find included file 'nope.glsl'"):
        compose('#version 330 core\n\n#include "nope.glsl"\n', "r", loader({}))


def test_defines_are_injected_after_version_and_steer_ifdef():
    src = "#version 330 core\n#ifdef FX_A\nA_ON\n#else\nA_OFF\n#endif\n#ifndef FX_B\nB_OFF\n#endif\n"
    out = compose(src, "r", loader({}), {"FX_A": None, "N": "3"})
    lines = out.source.splitlines()
    assert lines[1:3] == ["#define FX_A", "#define N 3"]
    assert "A_ON" in lines and "A_OFF" not in lines and "B_OFF" in lines


def test_an_injected_function_like_define_counts_for_ifdef_by_its_name():
    src = "#version 330 core\n#ifdef HOOK\nUSE\n#endif\n"
    out = compose(src, "r", loader({}), {"HOOK(a, b)": "f(a, b)"})
    assert "#define HOOK(a, b) f(a, b)" in out.source and "USE" in out.source


def test_skipped_include_is_not_loaded():
    src = '#version 330 core\n#ifdef FX_X\n#include "x.glsl"\n#endif\nY\n'
    out = compose(src, "r", loader({}))  # x.glsl does not exist: it must not be read
    assert "Y" in out.source


def test_define_in_a_file_counts_for_later_ifdef():
    files = {"fx": "#define HAS_THING\n"}
    src = '#version 330 core\n#include "fx"\n#ifdef HAS_THING\nUSE\n#endif\n'
    assert "USE" in compose(src, "r", loader(files)).source


def test_line_marker_after_skipped_block():
    src = "#version 330 core\n#ifdef NO\nX\nX\n#endif\nafter\n"
    lines = compose(src, "r", loader({})).source.splitlines()
    assert lines[lines.index("after") - 1] == "#line 6 0"


@pytest.mark.parametrize("src, message", [
    ("#version 330 core\n#if 1\n#endif\n", r"r:2: #if is not supported"),
    ("#version 330 core\n#endif\n", r"r:2: #endif without #ifdef"),
    ("#version 330 core\n#else\n", r"r:2: #else without #ifdef"),
    ("#version 330 core\n#ifdef A\n", r"#ifdef without #endif"),
    ("#version 330 core\n#include <a>\n", r"r:2: #include needs a quoted path"),
    ("x\n#version 330 core\n", r"r:2: #version must be the first line"),
])
def test_malformed_directives(src, message):
    with pytest.raises(PreprocessError, match=message):
        compose(src, "r", loader({}))


def test_include_as_renames_the_files_own_names_once_per_prefix():
    files = {"shapes/box.glsl": '#include "core/h.glsl"\nuniform float box_size; // box_size\n'
                                "float box_de(vec3 p) { return fBox(p, vec3(box_size)); }",
             "core/h.glsl": "float fBox(vec3 p, vec3 b);"}
    root = '#version 330 core\n#include "shapes/box.glsl" as o1\n#include "shapes/box.glsl" as o2\n' \
           '#include "shapes/box.glsl" as o1\n#include "shapes/box.glsl"\n'
    out = compose(root, "<root>", loader(files)).source
    assert out.count("float fBox(vec3 p, vec3 b);") == 1  # its own includes stay include-once
    for prefix in ("o1", "o2", "box"):
        assert out.count(f"uniform float {prefix}_size;") == 1
        assert f"float {prefix}_de(vec3 p) {{ return fBox(p, vec3({prefix}_size)); }}" in out
    assert "mybox_size" not in out


def test_include_as_leaves_other_names_alone():
    files = {"ops/union.glsl": "vec2 union_op(float a, float b) { return vec2(min(a, b), b < a); } // reunion_x"}
    out = compose('#version 330 core\n#include "ops/union.glsl" as o4op\n', "<root>", loader(files)).source
    assert "vec2 o4op_op(float a, float b)" in out and "reunion_x" in out


def test_a_template_spliced_as_a_prefix_reads_the_defines_under_that_prefix():
    """core/tree_node.glsl's way: the rename reaches the template's directives too, so one template
    spliced as o1 and as o2 tests #ifdef o1_GROUP and #ifdef o2_GROUP, each its own node's define, and a
    #define inside it is one per prefix."""
    files = {"node.glsl": "#ifdef node_GROUP\nfloat node_d() { return node_MEMBERS(); }\n#else\n"
                          "float node_d() { return node_f_de(); }\n#endif\n#define node_STEPS (node_BEFORE * 2.0)\n"}
    root = ('#version 330 core\n#define o1_GROUP\n#define o1_MEMBERS o2_d\n#include "node.glsl" as o2\n'
            '#include "node.glsl" as o1\n')
    lines = [line for line in compose(root, "<root>", loader(files)).source.splitlines() if not line.startswith("#line")]
    assert "float o2_d() { return o2_f_de(); }" in lines and "float o1_d() { return o1_MEMBERS(); }" in lines
    assert "#define o2_STEPS (o2_BEFORE * 2.0)" in lines and "#define o1_STEPS (o1_BEFORE * 2.0)" in lines
