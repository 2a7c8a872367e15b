import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.base.angles import (
    AngleError,
    format_angle,
    format_dms,
    parse_angle,
    to_dms,
    wrap180,
    wrap360,
    zenith_to_elevation,
)


@pytest.mark.parametrize("text, deg", [
    ("123°45'06.7\"", 123 + 45 / 60 + 6.7 / 3600),
    ("123°45′06,7″", 123 + 45 / 60 + 6.7 / 3600),
    ("123 45 06.7", 123 + 45 / 60 + 6.7 / 3600),
    ("123-45-06.7", 123 + 45 / 60 + 6.7 / 3600),
    ("123:45:06.7", 123 + 45 / 60 + 6.7 / 3600),
    ("−2°30'00\"", -2.5),
    ("-0°30'", -0.5),
    ("- 1 30 00", -1.5),
    ("12,5", 12.5),
    ("12.5", 12.5),
    ("  7  ", 7.0),
    ("1e1", 10.0),
    ("45°", 45.0),
    ("0°00'30''", 30 / 3600),
    ("100g", 90.0),
    ("100 gon", 90.0),
    (33.25, 33.25),
])
def test_parse_forms(text, deg):
    assert parse_angle(text) == pytest.approx(deg, abs=1e-12)


def test_gon_unit_reads_bare_numbers_as_gon_but_dms_stays_dms():
    assert parse_angle("200", "gon") == pytest.approx(180.0)
    assert parse_angle("12°30'", "gon") == pytest.approx(12.5)
    assert parse_angle(50, "gon") == pytest.approx(45.0)


@pytest.mark.parametrize("text", ["", "   ", "abc", "12°60'", "12°30'60\"", "12 61 00",
                                  "12-30-75", "1.5°30'", "nan", "inf", "12°30'x", "1e999",
                                  "12..5", "°"])
def test_bad_angles_raise_and_quote(text):
    with pytest.raises(AngleError) as err:
        parse_angle(text)
    if text.strip():
        assert repr(text) in str(err.value) or text.strip() in str(err.value)


def test_unknown_unit_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match="unit"):
        parse_angle("1", "rad")


def test_zenith_distance():
    assert zenith_to_elevation(parse_angle("88°30'00\"")) == pytest.approx(1.5)


def test_format_dms_carries_rounding():
    assert format_dms(10.999999) == "11°00′00.0″"
    assert format_dms(-0.5, ascii=True) == "-0°30'00.0\""
    assert format_dms(123 + 45 / 60 + 6.7 / 3600) == "123°45′06.7″"
    assert to_dms(59.999999999, 1) == (1, 60, 0, 0.0)


def test_nothing_is_shown_as_the_full_circle():
    assert format_dms(359.99999999) == "0°00′00.0″"
    assert format_angle(359.9999999, "deg") == "0.000000°"
    assert format_angle(359.9999999999, "gon") == "0.00000 gon"
    assert format_dms(359.99) == "359°59′24.0″"


def test_seconds_mark_may_be_left_off_and_only_ascii_digits_count():
    assert parse_angle("330°51'29.5") == pytest.approx(330 + 51 / 60 + 29.5 / 3600)
    for text in ("٣", "1٣°", "١٢ 30 00"):
        with pytest.raises(AngleError):
            parse_angle(text)


def test_format_angle_units():
    assert format_angle(90.0, "gon") == "100.00000 gon"
    assert format_angle(1.5, "deg") == "1.500000°"
    assert format_angle(float("nan")) == "—"


def test_wraps():
    assert wrap360(-1e-20) < 360.0
    assert wrap360(370.0) == pytest.approx(10.0)
    assert wrap180(180.0) == 180.0
    assert wrap180(-180.0) == 180.0
    assert wrap180(190.0) == pytest.approx(-170.0)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=30))
def test_parser_never_raises_anything_but_angle_error(text):
    try:
        v = parse_angle(text)
    except AngleError:
        return
    assert math.isfinite(v)


@settings(max_examples=300, deadline=None)
@given(st.floats(-359.99, 359.99, allow_nan=False))
def test_dms_round_trip(deg):
    back = parse_angle(format_dms(deg, 3))
    assert back == pytest.approx(deg, abs=0.0006 / 3600)
    back = parse_angle(format_dms(deg, 2, ascii=True))
    assert back == pytest.approx(deg, abs=0.006 / 3600)
