"""§13 on a rendered terrain: every point measured on one plate found on the other against the
exact truth of the correspondence, and a status — never a position — for what cannot be."""

import math

import numpy as np
import pytest

from core.base.errors import FieldBookError
from core.photo.match_point import MATCHED, STATUSES
from core.run.match_book import MatchError, fill, match_book, to_dict
from tests.synthetic.synth_match import Scene, scene_book

N_MATCH = 24


@pytest.fixture(scope="module")
def scene():
    sc = Scene(seed=3)
    sc.render(2)
    return sc


def _book(scene, **kw):
    return scene_book(scene, 10, N_MATCH, seed=3, **kw)


@pytest.fixture(scope="module")
def result(scene):
    fb, truth = _book(scene)
    return fb, truth, match_book(fb, scene.images)


def _err(m, truth):
    tu, tv = truth["points"][m.point]
    return math.hypot(m.u - tu, m.v - tv)


def test_points_are_found_to_a_tenth_of_a_pixel(result):
    _, truth, matches = result
    assert [m.point for m in matches] == [f"P{i + 1}" for i in range(N_MATCH)]
    assert all(m.status in STATUSES and m.message for m in matches)
    ok = [m for m in matches if m.status == MATCHED]
    assert len(ok) >= 0.85 * N_MATCH
    err = np.array([_err(m, truth) for m in ok])
    assert np.sqrt((err ** 2).mean()) < 0.2 and err.max() < 1.0
    assert all(m.search == "epipolar" and m.epipolar_px < 3.0 for m in ok)
    assert all(0 < m.sigma_u < 0.5 and 0 < m.sigma_v < 0.5 for m in ok)


def test_lsm_beats_correlation_alone(result):
    _, truth, matches = result
    ok = [m for m in matches if m.status == MATCHED]
    lsm = np.array([_err(m, truth) for m in ok])
    ncc = np.array([math.hypot(m.detail.ncc_uv[0] - truth["points"][m.point][0],
                               m.detail.ncc_uv[1] - truth["points"][m.point][1]) for m in ok])
    assert np.sqrt((lsm ** 2).mean()) < 0.6 * np.sqrt((ncc ** 2).mean())


def test_json_has_the_keys_of_section_13(result):
    _, _, matches = result
    keys = {"point", "from", "to", "u", "v", "sigma_u_px", "sigma_v_px", "score", "status",
            "epipolar_px"}
    for m in matches:
        d = to_dict(m)
        assert keys <= set(d) and d["from"] == "L" and d["to"] == "R"
        assert (d["u"] is None) == (d["status"] != MATCHED)


def test_sky_lake_and_skyline_are_featureless_and_an_edge_point_is_outside(scene):
    fb, _ = _book(scene)
    v = np.arange(0.0, 300.0)
    _, kind = scene.hit("L", scene.ray("L", np.full_like(v, 240.0), v))
    crest = float(v[np.argmax(kind == 0)])  # the first row of hill under the sky
    for name, u, v in (("SKY", 240.0, 20.0), ("LAKE", 240.0, 330.0), ("EDGE", 4.0, 150.0),
                       ("CREST", 240.0, crest + 1.0)):
        fb.stations["L"].append({"point": name, "u": f"{u}", "v": f"{v}", "use": True})
    got = {m.point: m for m in match_book(fb, scene.images)}
    assert got["SKY"].status == got["LAKE"].status == "low correlation"
    assert "featureless" in got["SKY"].message
    assert got["CREST"].status == "low correlation" and "sky, water" in got["CREST"].message
    assert got["EDGE"].status == "outside"
    assert all(math.isnan(got[p].u) for p in ("SKY", "LAKE", "EDGE", "CREST"))


def test_a_line_beyond_the_scan_is_outside(scene):
    fb, truth = _book(scene)
    images = {"L": scene.images["L"], "R": scene.images["R"][:, :150]}  # the scan cut short
    far = {p for p, (u, _) in truth["points"].items() if u > 330}
    got = {m.point: m.status for m in match_book(fb, images)}
    assert far and all(got[p] == "outside" for p in far)


def test_the_same_place_for_two_points_is_ambiguous(scene):
    fb, _ = _book(scene)
    t = fb.stations["L"]
    i = t.column("point").index("P3")
    fb.stations["L"].append({"point": "Q3", "u": t.get(i, "u"), "v": t.get(i, "v"),
                             "use": True})
    got = {m.point: m for m in match_book(fb, scene.images)}
    assert got["P3"].status == got["Q3"].status == "ambiguous"
    assert "Q3" in got["P3"].message


def test_the_same_point_twice_is_the_books_error(scene):
    fb, _ = _book(scene)
    fb.stations["L"].append({"point": "P2", "u": "100", "v": "150", "use": True})
    with pytest.raises(FieldBookError, match="P2"):
        match_book(fb, scene.images)


def test_a_control_point_is_searched_in_its_predicted_ellipse(scene):
    fb, _ = _book(scene)
    t = fb.stations["R"]
    i = t.column("point").index("C4")
    true_u, true_v = float(t.get(i, "u")), float(t.get(i, "v"))  # clicked, 0.1 px noise
    t.set(i, "u", "")
    t.set(i, "v", "")
    got = {m.point: m for m in match_book(fb, scene.images, to="R")}
    c4 = got["C4"]
    assert c4.search == "ellipse" and c4.status == MATCHED
    assert math.hypot(c4.u - true_u, c4.v - true_v) < 0.6


def test_without_stations_a_new_point_has_nowhere_to_be_searched(scene):
    fb, _ = _book(scene)
    fb.objects.keys = {}
    got = match_book(fb, scene.images)
    assert {m.status for m in got} == {"not found"}
    assert "stations" in got[0].message


def test_a_plate_without_a_scan_or_an_orientation_is_named(scene):
    fb, _ = _book(scene)
    with pytest.raises(MatchError, match="plate R has no scan"):
        match_book(fb, {"L": scene.images["L"]})
    t = fb.stations["R"]
    keep = [i for i, p in enumerate(t.cells("point")) if p in ("C1",)]
    fb.stations["R"] = t.take(keep)  # one point: too few to orient R
    with pytest.raises(MatchError, match="image R is not oriented"):
        match_book(fb, scene.images)


def test_fill_writes_empty_cells_only(result):
    fb, _, matches = result
    out, n = fill(fb, matches)
    assert n == sum(m.status == MATCHED for m in matches)
    r = out.stations["R"]
    names = r.column("point")
    for m in matches:
        if m.status == MATCHED:
            i = names.index(m.point)
            assert float(r.get(i, "u")) == pytest.approx(m.u, abs=1e-3)
    old = fb.stations["R"]
    for i in range(len(old)):
        for c in old.columns:
            assert r.get(i, c) == old.get(i, c)
    assert fb.stations["R"] is not r and len(fb.stations["R"]) == len(old)
    again, n2 = fill(out, matches)  # nothing left to fill: nothing changes
    assert n2 == 0 and len(again.stations["R"]) == len(r)


def test_nothing_to_match_is_an_empty_list(scene):
    fb, _ = _book(scene)
    t = fb.stations["L"]
    fb.stations["L"] = t.take([i for i, p in enumerate(t.cells("point")) if p.startswith("C")])
    assert match_book(fb, scene.images) == []


def test_only_some_points_with_progress(scene):
    fb, _ = _book(scene)
    seen = []
    got = match_book(fb, scene.images, only={"P2", "P5"}, progress=lambda i, n: seen.append((i, n)))
    assert [m.point for m in got] == ["P2", "P5"] and seen == [(1, 2), (2, 2)]


def test_the_epipolar_line_for_the_window_passes_through_the_truth(scene):
    from core.run.match_book import epipolar_of
    from core.run.pipeline import solve_fieldbook

    fb, truth = _book(scene)
    t = fb.stations["L"]
    i = t.column("point").index("P1")
    verts = epipolar_of(fb, solve_fieldbook(fb), "L", float(t.get(i, "u")), float(t.get(i, "v")))
    tu, tv = truth["points"]["P1"]
    assert np.hypot(verts[:, 0] - tu, verts[:, 1] - tv).min() < 0.5
    fb.objects.keys = {}
    assert epipolar_of(fb, solve_fieldbook(fb), "L", 100.0, 100.0) is None
