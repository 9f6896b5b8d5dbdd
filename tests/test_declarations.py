"""Parsing the @param / @option declarations and checking values against them."""

import math

import pytest

from fractalview.library.declarations import DeclarationError, ValueProblem, parse_unit

TEXT = '''\
// @fractal "A test fractal"
uniform float t_power; // @param min=2 max=16 default=8 group=Shape "Exponent n"
uniform int t_count;   // @param min=1 max=10 default=3 "How many"
uniform bool t_flag;   // @param default=true "A switch"
uniform vec3 t_offset; // @param min=-1 max=1 default=0,0.5,1 "Where"
uniform int t_shape;   // @param choices=a|b|c default=b "Shape"
// @option method choices=x|y default=y "Method"
'''


def unit():
    return parse_unit(TEXT, "fractal", "t", "fractals/t.glsl")


def test_parse_all_kinds():
    u = unit()
    assert u.help == "A test fractal"
    assert [p.key for p in u.params] == ["power", "count", "flag", "offset", "shape", "method"]
    power = u.param("power")
    assert (power.type, power.min, power.max, power.default, power.group, power.help) == \
        ("float", 2, 16, 8.0, "Shape", "Exponent n")
    assert power.uniform == "t_power"
    assert u.param("offset").default == (0.0, 0.5, 1.0)
    assert u.param("flag").default is True
    assert u.param("shape").choices == ("a", "b", "c") and u.param("shape").uniform_value("c") == 2
    method = u.param("method")
    assert method.uniform is None and method.define_prefix == "T_METHOD_"


@pytest.mark.parametrize("key, value, problem", [
    ("power", 1.0, "below the minimum 2"),
    ("power", 17, "above the maximum 16"),
    ("power", math.nan, "finite"),
    ("power", math.inf, "finite"),
    ("power", "8", "expected a number"),
    ("power", True, "expected a number"),
    ("count", 2.5, "whole number"),
    ("flag", 1, "true or false"),
    ("offset", [0, 0], "list of 3"),
    ("offset", [0, 0, 2], "above the maximum"),
    ("shape", "d", "one of a, b, c"),
])
def test_bad_values_are_refused(key, value, problem):
    with pytest.raises(ValueProblem, match=problem):
        unit().param(key).check(value)


def test_good_values_are_canonical():
    u = unit()
    assert u.param("count").check(4.0) == 4 and isinstance(u.param("count").check(4.0), int)
    assert u.param("power").check(3) == 3.0 and isinstance(u.param("power").check(3), float)
    assert u.param("offset").check([0, 1, -1]) == (0.0, 1.0, -1.0)


@pytest.mark.parametrize("line, message", [
    ('uniform float other_x; // @param default=1 "x"', "must be named t_<key>"),
    ('uniform float t_x; // @param min=0 "x"', "no default"),
    ('uniform float t_x; // @param default=5 max=1 "x"', "above the maximum"),
    ('uniform float t_x; // @param default=1 colour=red "x"', "unknown attribute"),
    ('uniform float t_x; // @param default=1 "x\n', "No closing quotation"),
    ('uniform mat4 t_x; // @param default=1 "x"', "cannot read this declaration"),
])
def test_malformed_declarations(line, message):
    with pytest.raises(DeclarationError, match=message):
        parse_unit(line, "fractal", "t", "fractals/t.glsl")


def test_a_key_declared_twice_is_refused():
    text = 'uniform float t_x; // @param default=1 "a"\n// @option x choices=a|b default=a "b"\n'
    with pytest.raises(DeclarationError, match="declared twice"):
        parse_unit(text, "fractal", "t", "fractals/t.glsl")
