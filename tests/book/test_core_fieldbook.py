"""Validation: every problem at once, each naming station, row, point and column; nothing typed is
changed or lost."""

import pytest

from core.base.errors import FieldBookError
from core.book.cells import parse_cell, parse_number, parse_use
from core.book.fieldbook import FieldBook, Settings, empty_table
from core.book.rows import BookRows
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import synthetic_pair


def _book(rows, st="L", **settings):
    t = empty_table(len(rows))
    for i, r in enumerate(rows):
        for c, v in zip(("point", "lam", "beta", "x", "z"), r, strict=False):
            t.set(i, c, v)
    return FieldBook({st: t}, {st: 190.0}, Settings(**settings), {})


def test_every_problem_is_reported_with_station_row_point_and_column():
    fb = _book([
        ("1", "10°00'00\"", "1°00'00\"", "1.0", "2.0"),
        ("2", "10°61'00\"", "1", "abc", "2"),
        ("", "11", "1", "1", "2"),
        ("1", "12", "1", "1", "2"),
        ("4", "12", "95", "1", ""),
    ])
    obs, problems = fb.observations()
    where = {(p.row, p.point, p.column) for p in problems}
    assert (1, "2", "lam") in where and (1, "2", "x") in where
    assert (2, "", "point") in where
    assert (3, "1", "point") in where  # duplicate name
    assert (4, "4", "beta") in where and (4, "4", "z") in where
    assert list(obs["L"].point) == ["1"]
    text = [str(p) for p in problems]
    assert any("row 2" in t and "'2'" in t and "'lam'" in t and "60" in t for t in text)
    assert any("already in row 1" in t for t in text)
    assert any("z is empty" in t for t in text)
    # the typed text is untouched
    assert fb.stations["L"].get(1, "lam") == "10°61'00\"" and fb.stations["L"].get(1, "x") == "abc"


def test_empty_rows_are_not_problems():
    fb = _book([("1", "10", "1", "1", "2"), ("", "", "", "", ""), ("2", "11", "1", "3", "2")])
    obs, problems = fb.observations()
    assert problems == [] and list(obs["L"].rows) == [0, 2]


def test_zenith_distances_become_vertical_angles():
    fb = _book([("1", "10", "88°30'00\"", "1", "2")], vertical="zenith")
    obs, problems = fb.observations()
    assert not problems and obs["L"].beta[0] == pytest.approx(1.5)


def test_zenith_distance_out_of_range_says_so():
    fb = _book([("1", "10", "-9°50'20.1\"", "1", "2")], vertical="zenith")
    _, problems = fb.observations()
    assert "zenith distance" in problems[0].message and "-9°50'20.1\"" in problems[0].message


@pytest.mark.parametrize("plate, x, bad", [("13x18", "112.4", False), ("13x18", "112.6", True),
                                           ("13x18", "-484.637", True), ("18×24", "140", False),
                                           ("unknown", "560", False), ("unknown", "571", True)])
def test_coordinates_off_the_plate_are_named(plate, x, bad):
    fb = _book([("1", "10", "1", x, "2")], plate=plate)
    _, problems = fb.observations()
    assert bool(problems) == bad
    if bad:
        assert problems[0].column == "x" and "decimal point" in problems[0].message


def test_gon_unit():
    fb = _book([("1", "100", "2", "1", "2")], angle_unit="gon")
    obs, _ = fb.observations()
    assert obs["L"].lam[0] == pytest.approx(90.0) and obs["L"].beta[0] == pytest.approx(1.8)


def test_bad_focal_and_settings_are_named():
    fb = _book([("1", "10", "1", "1", "2")], model="affine")
    fb.focal["L"] = -5.0
    obs, problems = fb.observations()
    cols = {p.column for p in problems}
    assert {"focal_L", "settings"} <= cols and "L" not in obs
    with pytest.raises(FieldBookError) as err:
        fb.checked_observations("book.csv")
    assert err.value.one_line().startswith("book.csv: ") and "more" in err.value.one_line()


def test_solution_uses_valid_rows_and_lists_skipped():
    fb, _ = synthetic_pair(2, 10)
    fb.stations["L"].set(3, "x", "12,3,4")
    sol = solve_fieldbook(fb)
    assert sol.images["L"].success and len(sol.images["L"].points) == 9
    assert len(sol.skipped) == 1 and sol.skipped[0].point == "4" and sol.skipped[0].column == "x"


def test_cell_parsers():
    assert parse_number(" −1,25 ") == -1.25
    for bad in ("", "1,2,3", "x", "inf", True):
        with pytest.raises(ValueError):
            parse_number(bad)
    assert parse_use("да") is True and parse_use("нет") is False and parse_use("") is True
    with pytest.raises(ValueError):
        parse_use("maybe")
    with pytest.raises(ValueError, match="no name"):
        parse_cell("point", "  ", Settings())


def test_copy_is_deep():
    fb, _ = synthetic_pair(2, 4)
    c = fb.copy()
    c.stations["L"].set(0, "x", "changed")
    c.settings.model = "convergent"
    assert fb.stations["L"].get(0, "x") != "changed" and fb.settings.model == "general"
    assert isinstance(c.stations["L"], BookRows)
    fb.stations["R"] = fb.stations["R"].to_frame()  # a DataFrame given becomes rows
    assert isinstance(fb.stations["R"], BookRows) and fb.stations["R"] == c.stations["R"]
