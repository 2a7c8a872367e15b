"""core.base.jsonout writes the solution through orjson: the text read back is the document, each
point row is the image's DataFrame row (the oracle: pandas), one format for every book."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app import cli
from core.base import jsonout
from core.run import io
from core.run.pipeline import solve_fieldbook
from core.run.serialize import _num, solution_to_dict
from core.solve.solver import solve
from resources import samples
from tests.synthetic.synth import synthetic_pair
from tests.synthetic.synth_objects import objects_pair
from tests.synthetic.synth_plate import scanned_pair

SAMPLES = io.Path(samples.__file__).parent
NAMES = ['q"uote', "back\\slash", "Точка-7", "tab\u200bzero-width", "\ufeffbom", "a/b%s%%",
         "</script>", "日本"]
KEYS = ("point", "x", "z", "x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z")


def _expected_points(r):
    """The image's points as the DataFrame has them: the §9 keys, None where not finite."""
    rows = []
    for row in r.points.to_frame().to_dict("records"):
        out = {k: (str(row[k]) if k == "point" else _num(row[k])) for k in KEYS}
        out.update(outlier=bool(row["outlier"]), used=bool(row["used"]))
        rows.append(out)
    return rows


def _same(sol, source="book.csv"):
    """The text read back is the document; its points are the DataFrame's."""
    doc = solution_to_dict(sol, source)
    text = jsonout.dumps(doc)
    back = json.loads(text)
    assert back == json.loads(json.dumps(doc, ensure_ascii=False, allow_nan=False))
    for st_, r in sol.images.items():
        got = [{k: p[k] for k in (*KEYS, "outlier", "used")} for p in back["images"][st_]["points"]]
        assert got == _expected_points(r)
    return back


def _named(fb):
    """Odd point names on both stations (the same names, so their parallaxes are written)."""
    for table in fb.stations.values():
        for i, name in enumerate(NAMES):
            table.set(i, "point", name)
    return fb


def _holes(fb):
    left, right = fb.stations["L"], fb.stations["R"]
    left.set(3, "x", str(float(left.get(3, "x")) + 0.2))  # an outlier
    right.set(5, "x", "")  # not on the right image
    right.set(5, "z", "")
    left.set(7, "use", False)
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
    assert "NaN" not in jsonout.dumps(solution_to_dict(sol))
    assert doc["images"]["L"]["converged"] is False


def test_an_image_that_failed_before_a_solution():
    fb, _ = synthetic_pair(5, 12)
    right = fb.stations["R"]
    for i in range(1, len(right)):  # one point: too few for the right image
        right.set(i, "x", "")
        right.set(i, "z", "")
    sol = solve_fieldbook(fb)
    assert sol.images["R"].status != sol.images["L"].status
    doc = _same(sol)
    assert doc["images"]["R"]["points"][0]["x0"] is None


def test_one_image_only():
    fb, _ = synthetic_pair(6, 20)
    del fb.stations["R"]
    sol = solve_fieldbook(fb)
    assert list(sol.images) == ["L"] and len(sol.parallax) == 0
    assert _same(sol)["parallax"] == []


def test_plates_with_u_v_in_some_rows_and_an_interior_orientation():
    fb, _ = scanned_pair(11, 30)
    _named(fb)
    doc = _same(solve_fieldbook(fb))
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
    doc = _same(solve_fieldbook(objects_pair(2, n_new=3)[0]))
    assert doc["object_points"] and set(doc["stations"]) == {"L", "R"}


@pytest.mark.parametrize("name", ["scanned_pair.csv", "survey_pair.csv", "blunder_pair.csv",
                                  "general_pair.csv"])
def test_the_samples(name):
    _same(solve_fieldbook(io.load(SAMPLES / name)), str(SAMPLES / name))


def test_points_changed_after_the_solve_are_written_as_changed():
    sol = solve_fieldbook(synthetic_pair(7, 12)[0])
    assert len(sol.parallax)
    p = sol.images["L"].points
    p.x = p.x.astype(object)
    p.x[0] = None
    p.v_x[1] = np.inf
    p.u[2], p.v[2] = 10.5, 20.25
    pts = _same(sol)["images"]["L"]["points"]
    assert pts[0]["x"] is None and pts[1]["v_x"] is None and pts[2]["u"] == 10.5


def test_a_dataframe_made_for_a_user_changes_nothing_written():
    fb = synthetic_pair(8, 50)[0]
    a, b = solve_fieldbook(fb), solve_fieldbook(fb)
    for r in b.images.values():
        assert len(r.points.to_frame()) == len(r.points)  # b's DataFrames made before writing
    assert b.parallax.to_frame().shape == (len(b.parallax), 5)
    assert jsonout.dumps(solution_to_dict(a)) == jsonout.dumps(solution_to_dict(b))


def _run(capsys, *argv):
    code = cli.main(["solve", *map(str, argv), "--json"])
    out = capsys.readouterr()
    assert code == 0, out.err
    return out.out


def _layout(text):
    """The text with every value and name replaced: what is left is the format."""
    return [line.split(":")[0].rstrip(",") if '":' in line else line.strip()[:1]
            for line in text.splitlines()[:60]]


def test_the_command_line_one_format_for_every_book(tmp_path, capsys):
    big = tmp_path / "Книга \"1\".csv"
    io.write_csv(_holes(_named(synthetic_pair(10, 400)[0])), big)
    small = tmp_path / "small.csv"
    io.write_csv(synthetic_pair(12, 8)[0], small)
    texts = {p: _run(capsys, p) for p in (big, small)}
    for p, text in texts.items():
        assert text.endswith("}\n") and text.startswith('{\n  "model"')
        assert json.loads(text) == json.loads(json.dumps(solution_to_dict(
            solve_fieldbook(io.load(p)), str(p))))
    assert _layout(texts[big])[:40] == _layout(texts[small])[:40]
    many = json.loads(_run(capsys, big, small))
    assert [d["file"] for d in many] == [str(big), str(small)]


def test_a_changed_digit_is_seen_by_the_parsed_comparison():
    sol = solve_fieldbook(synthetic_pair(9, 12)[0])
    back = json.loads(jsonout.dumps(solution_to_dict(sol)))
    for change in (lambda p: p.pop("w_z"), lambda p: p.update(x=math.nextafter(p["x"], 1e9))):
        doc = solution_to_dict(sol)
        change(doc["images"]["L"]["points"][4])
        assert json.loads(jsonout.dumps(doc)) != back


_floats = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(
    [0.0, -0.0, 1e-4, 9.999999999999999e-05, 1e-7, 1e16, 5e-324, 1.7976931348623157e308, 0.1])
_text = st.text(st.characters(codec="utf-8") | st.sampled_from('"\\\x00\x1f\x7f\u2028%'))
_values = st.recursive(
    st.none() | st.booleans() | st.integers(-2 ** 63, 2 ** 63 - 1) | _floats | _text,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(_text, inner, max_size=4),
    max_leaves=30)


def _finite(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_finite(x) for x in v]
    return v


@settings(max_examples=300, deadline=None)
@given(_values)
def test_any_document_reads_back_as_itself_with_null_for_what_is_not_finite(doc):
    assert json.loads(jsonout.dumps(doc)) == _finite(doc)


def test_numpy_arrays_and_scalars_are_written_as_numbers():
    doc = {"a": np.array([1.5, np.nan]), "i": np.int64(7), "b": np.bool_(True), "f": np.float32(2)}
    assert json.loads(jsonout.dumps(doc)) == {"a": [1.5, None], "i": 7, "b": True, "f": 2.0}


def test_a_lone_surrogate_is_refused_not_written():
    with pytest.raises(TypeError):
        jsonout.dumps({"point": "\ud800"})


@pytest.mark.parametrize("seed", [0, 1])
def test_the_parallaxes_joined_on_the_columns_are_the_solutions(seed):
    fb = _holes(_named(synthetic_pair(seed, 40)[0]))
    right = fb.stations["R"]
    fb.stations["R"] = right.take(range(len(right) - 1, -1, -1))  # another order on the right
    fb.stations["R"].set(0, "point", "only on R")
    sol = solve_fieldbook(fb)
    doc = solution_to_dict(sol)
    # the oracle: the join by name of the images' DataFrames, as pandas does it
    left = sol.images["L"].points.to_frame().set_index("point")
    right = sol.images["R"].points.to_frame().set_index("point")
    common = [p for p in left.index if p in right.index]
    lt, rt = left.loc[common], right.loc[common]
    expected = [{"point": str(n), "p": _num(xl - xr), "p0": _num(x0l - x0r),
                 "v_p": _num((x0l - x0r) - (xl - xr)), "used": bool(ul and ur)}
                for n, xl, xr, x0l, x0r, ul, ur in zip(
                    common, lt["x"], rt["x"], lt["x0"], rt["x0"], lt["used"], rt["used"],
                    strict=True)]
    assert json.dumps(doc["parallax"]) == json.dumps(expected)
    assert len(expected) == 39 and not all(e["used"] for e in expected)
    assert solution_to_dict(sol)["parallax"] == doc["parallax"]  # the same, kept
