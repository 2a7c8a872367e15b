"""core.jsonout writes the solution column by column; the oracle is json.dumps of
solution_to_dict with the command line's options, compared as text (a key dropped or moved, a
value that differs in one digit, a separator, all fail)."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app import cli
from core import io, jsonout
from core.jsonout import Records
from core.serialize import _num, point_rows, solution_doc, solution_to_dict
from core.solver import solve, solve_fieldbook
from core.synth import synthetic_pair
from core.synth_objects import objects_pair
from core.synth_plate import scanned_pair
from resources import samples

SAMPLES = io.Path(samples.__file__).parent
NAMES = ['q"uote', "back\\slash", "Точка-7", "tab\u200bzero-width", "\ufeffbom", "a/b%s%%",
         "</script>", "日本"]


def _oracle(doc_or_sol, source="book.csv", indent=None):
    doc = solution_to_dict(doc_or_sol, source)
    return json.dumps(doc, ensure_ascii=False, allow_nan=False, indent=indent)


def _same(sol, source="book.csv"):
    text = jsonout.dumps(solution_doc(sol, source))
    assert text == _oracle(sol, source)
    return json.loads(text)


def _named(fb):
    """Odd point names on both stations (the same names, so their parallaxes are written)."""
    for table in fb.stations.values():
        for i, name in enumerate(NAMES):
            table.loc[i, "point"] = name
    return fb


def _holes(fb):
    left, right = fb.stations["L"], fb.stations["R"]
    left.loc[3, "x"] = str(float(left.loc[3, "x"]) + 0.2)  # an outlier
    right.at[5, "x"] = right.at[5, "z"] = ""  # not on the right image
    left.loc[7, "use"] = False
    return fb


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_seeded_book_with_odd_names_and_holes(seed):
    sol = solve_fieldbook(_holes(_named(synthetic_pair(seed, 60)[0])))
    doc = _same(sol, 'C:\\books\\"big"\nbook\x1b[31m.csv')
    pts = doc["images"]["L"]["points"]
    assert [p["point"] for p in pts[:len(NAMES)]] == NAMES
    assert any(p["outlier"] for p in pts) and any(not p["used"] for p in pts)
    assert {p["point"] for p in doc["parallax"]} >= set(NAMES)


@pytest.mark.parametrize("model", ["general", "convergent", "uniform"])
def test_every_model(model):
    _same(solve_fieldbook(synthetic_pair(3, 30, model)[0]))


def test_an_image_that_did_not_converge_writes_null_not_nan():
    fb, _ = synthetic_pair(4, 40)
    obs, problems = fb.observations()
    sol = solve(obs, fb.settings, problems, max_iter=1)
    assert not any(r.converged for r in sol.images.values())
    doc = _same(sol)
    assert "NaN" not in jsonout.dumps(solution_doc(sol))
    assert doc["images"]["L"]["converged"] is False


def test_an_image_that_failed_before_a_solution():
    fb, _ = synthetic_pair(5, 12)
    right = fb.stations["R"]
    for i in range(1, len(right)):  # one point: too few for the right image
        right.at[i, "x"] = right.at[i, "z"] = ""
    sol = solve_fieldbook(fb)
    assert sol.images["R"].status != sol.images["L"].status
    doc = _same(sol)
    assert doc["images"]["R"]["points"][0]["x0"] is None


def test_one_image_only():
    fb, _ = synthetic_pair(6, 20)
    del fb.stations["R"]
    sol = solve_fieldbook(fb)
    assert list(sol.images) == ["L"] and len(sol.parallax) == 0
    doc = _same(sol)
    assert doc["parallax"] == []


def test_plates_with_u_v_in_some_rows_and_an_interior_orientation():
    fb, _ = scanned_pair(11, 30)
    _named(fb)
    sol = solve_fieldbook(fb)
    doc = _same(sol)
    points = [p for img in doc["images"].values() for p in img["points"]]
    assert any("u" in p for p in points) and any("u" not in p for p in points)
    assert all(list(p["ellipse_px"]) == ["a", "b", "angle_deg"] for p in points)
    assert any(not p["measured"] for p in points)
    assert all("interior" in img for img in doc["images"].values())


def test_plates_with_u_v_in_every_row_and_in_none():
    every = solve_fieldbook(scanned_pair(12, 20, mm_points=(), unmeasured=())[0])
    assert all("u" in p for p in _same(every)["images"]["L"]["points"])
    none = solve_fieldbook(scanned_pair(12, 20, mm_points=[str(i) for i in range(1, 21)],
                                        unmeasured=())[0])
    assert all("u" not in p for p in _same(none)["images"]["L"]["points"])


def test_the_object_points_of_section_10():
    fb, _ = objects_pair(2, n_new=3)
    sol = solve_fieldbook(fb)
    doc = _same(sol)
    assert doc["object_points"] and set(doc["stations"]) == {"L", "R"}


@pytest.mark.parametrize("name", ["scanned_pair.csv", "survey_pair.csv", "blunder_pair.csv",
                                  "general_pair.csv"])
def test_the_samples(name):
    _same(solve_fieldbook(io.load(SAMPLES / name)), str(SAMPLES / name))


def test_a_table_changed_after_it_was_built_is_written_as_changed():
    sol = solve_fieldbook(synthetic_pair(7, 12)[0])
    assert len(sol.parallax)
    r = sol.images["L"]
    r.points["x"] = r.points["x"].astype(object)
    r.points.loc[0, "x"] = None
    r.points.loc[1, "v_x"] = np.inf
    r.points.loc[2, ["u", "v"]] = [10.5, 20.25]
    doc = _same(sol)
    pts = doc["images"]["L"]["points"]
    assert pts[0]["x"] is None and pts[1]["v_x"] is None and pts[2]["u"] == 10.5


def test_the_columns_alone_give_what_the_dataframe_gives():
    fb = synthetic_pair(8, 50)[0]
    a, b = solve_fieldbook(fb), solve_fieldbook(fb)
    for r in b.images.values():
        assert len(r.points)  # b's DataFrames are built before it is written
    assert not any("points" in vars(r) for r in a.images.values())
    assert jsonout.dumps(solution_doc(a)) == jsonout.dumps(solution_doc(b)) == _oracle(b, "")
    assert point_rows(a) == 100


def test_the_oracle_would_see_a_dropped_or_moved_key_or_a_changed_digit():
    sol = solve_fieldbook(synthetic_pair(9, 12)[0])
    text = jsonout.dumps(solution_doc(sol))
    assert text == _oracle(sol, "")
    for change in (lambda p: p.pop("w_z"), lambda p: p.update(x=p.pop("x")),
                   lambda p: p.update(x=math.nextafter(p["x"], 1e9))):
        doc = solution_to_dict(sol)
        change(doc["images"]["L"]["points"][4])
        assert json.dumps(doc, ensure_ascii=False, allow_nan=False) != text


def _run(capsys, *argv):
    code = cli.main(["solve", *map(str, argv), "--json"])
    out = capsys.readouterr()
    assert code == 0, out.err
    return out.out


def test_the_command_line_compact_above_the_indent_limit(tmp_path, capsys, monkeypatch):
    fb = _holes(_named(synthetic_pair(10, 40)[0]))
    path = tmp_path / "Книга \"1\".csv"
    io.write_csv(fb, path)
    monkeypatch.setattr(cli, "JSON_INDENT_POINTS", 79)
    sol = solve_fieldbook(io.load(path))
    assert _run(capsys, path) == _oracle(sol, str(path)) + "\n"
    other = tmp_path / "other.csv"
    io.write_csv(synthetic_pair(11, 20)[0], other)
    many = [solution_to_dict(solve_fieldbook(io.load(p)), str(p)) for p in (path, other)]
    assert _run(capsys, path, other) == json.dumps(many, ensure_ascii=False,
                                                   allow_nan=False) + "\n"


def test_the_command_line_indents_a_small_book(tmp_path, capsys):
    path = tmp_path / "small.csv"
    io.write_csv(synthetic_pair(12, 40)[0], path)
    sol = solve_fieldbook(io.load(path))
    assert _run(capsys, path) == _oracle(sol, str(path), indent=1) + "\n"


# Records on their own: any columns, against json.dumps of to_list().

_floats = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(
    [0.0, -0.0, 1e-4, 9.999999999999999e-05, 1e16, 1e15, 5e-324, 1.7976931348623157e308, 0.1,
     2.0, -123456789.125])
_text = st.text(st.characters(codec="utf-8") | st.sampled_from('"\\\x00\x1f\x7f\u2028%'))
_plain = st.none() | st.booleans() | st.integers() | _floats.filter(math.isfinite) | _text


@st.composite
def _records(draw, depth=0, n=None):
    n = draw(st.integers(0, 12)) if n is None else n
    k = draw(st.integers(0 if depth else 1, 5))
    keys = draw(st.lists(_text, min_size=k, max_size=k, unique=True))
    cols = []
    for _ in keys:
        kind = draw(st.sampled_from(["f", "b", "s", "any", "rec"] if depth < 2 else "fbs"))
        if kind == "f":
            cols.append(np.array(draw(st.lists(_floats, min_size=n, max_size=n)), dtype=float))
        elif kind == "b":
            cols.append(np.array(draw(st.lists(st.booleans(), min_size=n, max_size=n)),
                                 dtype=bool))
        elif kind == "s":
            cols.append(draw(st.lists(_text, min_size=n, max_size=n)))
        elif kind == "any":
            cols.append(draw(st.lists(_plain | st.lists(_plain, max_size=3), min_size=n,
                                      max_size=n)))
        else:
            cols.append(draw(_records(depth + 1, n)))
    present = {}
    for key in keys[1:]:
        if draw(st.booleans()):
            present[key] = np.array(draw(st.lists(st.booleans(), min_size=n, max_size=n)),
                                    dtype=bool)
    return Records(keys, cols, present, n=n)


@settings(max_examples=300, deadline=None)
@given(_records(), st.integers(1, 5))
def test_any_records_as_json_dumps_writes_their_rows(rec, chunk):
    old = jsonout.CHUNK
    jsonout.CHUNK = chunk  # rows cut into chunks where it shows, at a handful of rows
    try:
        doc = {"a": [1, rec, {"nested": rec}], "b": rec, 3: "int key"}
        expected = json.dumps(jsonout.plain(doc), ensure_ascii=False, allow_nan=False)
        assert jsonout.dumps(doc) == expected
        assert jsonout.dumps(rec) == json.dumps(rec.to_list(), ensure_ascii=False,
                                                allow_nan=False)
    finally:
        jsonout.CHUNK = old


def test_left_out_keys_keep_the_order_of_the_rest():
    rec = Records(("point", "u", "v", "s"),
                  [["a", "b"], np.array([1.0, 2.0]), np.array([3.0, np.nan]),
                   np.array([np.inf, 0.5])],
                  {"u": np.array([True, False]), "v": np.array([True, False])})
    assert rec.to_list() == [{"point": "a", "u": 1.0, "v": 3.0, "s": None},
                             {"point": "b", "s": 0.5}]
    assert list(rec.to_list()[0]) == ["point", "u", "v", "s"]
    assert jsonout.dumps(rec) == ('[{"point": "a", "u": 1.0, "v": 3.0, "s": null}, '
                                  '{"point": "b", "s": 0.5}]')


def test_records_refuse_what_they_cannot_write():
    with pytest.raises(ValueError, match="first key"):
        Records(("a", "b"), [[1], [2]], {"a": np.array([True])})
    with pytest.raises(ValueError, match="rows"):
        Records(("a", "b"), [[1], [2, 3]])
    with pytest.raises(ValueError):  # NaN where a plain value is asked for, as json.dumps does
        jsonout.dumps(Records(("a",), [[math.nan]]))
    with pytest.raises(TypeError):
        jsonout.dumps(Records(("a",), [[object()]]))


@pytest.mark.parametrize("seed", [0, 1])
def test_the_parallaxes_joined_on_the_columns_are_the_solutions(seed):
    fb = _holes(_named(synthetic_pair(seed, 40)[0]))
    right = fb.stations["R"]
    fb.stations["R"] = right.iloc[::-1]  # another order on the right
    fb.stations["R"].loc[0, "point"] = "only on R"
    sol = solve_fieldbook(fb)
    assert not any("points" in vars(r) for r in sol.images.values())
    doc = solution_to_dict(sol)  # joined on the columns: no DataFrame was built yet
    # the oracle: the join by name of the images' DataFrames, as pandas does it
    left = sol.images["L"].points.set_index("point")
    right = sol.images["R"].points.set_index("point")
    common = [p for p in left.index if p in right.index]
    lt, rt = left.loc[common], right.loc[common]
    expected = [{"point": str(n), "p": _num(xl - xr), "p0": _num(x0l - x0r),
                 "v_p": _num((x0l - x0r) - (xl - xr)), "used": bool(ul and ur)}
                for n, xl, xr, x0l, x0r, ul, ur in zip(
                    common, lt["x"], rt["x"], lt["x0"], rt["x0"], lt["used"], rt["used"],
                    strict=True)]
    assert json.dumps(doc["parallax"]) == json.dumps(expected)
    assert len(expected) == 39 and not all(e["used"] for e in expected)
    assert solution_to_dict(sol)["parallax"] == doc["parallax"]  # now from sol.parallax


def _bits(rng, n):
    """Doubles of every exponent and sign, from random bit patterns."""
    return rng.integers(0, 2 ** 64, n, dtype=np.uint64).view(np.float64)


def _in_range(rng, n):
    """Doubles of every mantissa and every exponent from 1e-4 to 1e16, both signs."""
    mantissa = rng.integers(0, 2 ** 52, n, dtype=np.uint64)
    exponent = rng.integers(1023 - 14, 1023 + 54, n, dtype=np.uint64) << np.uint64(52)
    sign = rng.integers(0, 2, n, dtype=np.uint64) << np.uint64(63)
    a = (mantissa | exponent | sign).view(np.float64)
    return a[(np.abs(a) >= 1e-4) & (np.abs(a) < 1e16)]


def _reprs(a):
    return [float.__repr__(v) if math.isfinite(v) else "null" for v in a.tolist()]


def test_orjson_writes_the_floats_it_is_trusted_with_as_repr_does():
    assert jsonout.REPRS is not None  # a dependency: the fast path is the one tested here
    rng = np.random.default_rng(0)
    scale = 10.0 ** rng.uniform(-4, 16, 100_000)
    inside = np.concatenate([
        _in_range(rng, 300_000), rng.normal(0, 1, 100_000) * scale, np.round(scale, 3),
        np.round(rng.normal(0, 500, 50_000), 4), np.arange(-500.0, 500.0),
        [1e-4, np.nextafter(1e-4, 1), 9.999999999999999e15, -9.999999999999999e15, 0.1, 0.0]])
    inside = inside[(np.abs(inside) >= 1e-4) & (np.abs(inside) < 1e16)]
    assert len(inside) > 500_000
    assert jsonout.REPRS(inside) == _reprs(inside)
    # A column mostly inside, the rest through repr: below 1e-4, from 1e16, 0, -0, not finite.
    mixed = np.concatenate([inside[:20_000], _bits(rng, 5000), [np.nextafter(1e-4, 0), 1e16,
                            5e-324, 0.0, -0.0, np.nan, np.inf, -np.inf, 1e-5, 3e-7]])
    rng.shuffle(mixed)
    assert jsonout._float_cells(mixed) == _reprs(mixed)


@pytest.mark.parametrize("fast", [True, False])
def test_a_column_mostly_outside_orjsons_range_and_without_orjson(monkeypatch, fast):
    if not fast:
        monkeypatch.setattr(jsonout, "REPRS", None)
    rng = np.random.default_rng(1)
    for a in (np.abs(rng.normal(0, 3e-5, 1000)), _bits(rng, 1000), np.array([])):
        assert jsonout._float_cells(a) == _reprs(a)
    sol = solve_fieldbook(_holes(_named(synthetic_pair(13, 30)[0])))
    _same(sol)
