"""core.run.serialize builds the §8–§9 JSON column by column; it must give, byte for byte, what the
row-by-row code it replaced gave (kept here as the oracle, unchanged)."""

import json
import math

import numpy as np
import pytest

from core.run import io
from core.run.pipeline import solve_fieldbook
from core.run.serialize import solution_to_dict
from resources import samples
from tests.synthetic.synth import synthetic_pair

SAMPLES = io.Path(samples.__file__).parent


def _num(v):
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def _plate_point(row, oriented):
    out = {"measured": bool(row.get("measured", True))}
    u, v = _num(row.get("u")), _num(row.get("v"))
    if u is not None and v is not None:
        out["u"], out["v"] = u, v
    out["sigma_x0_mm"] = _num(row.get("sigma_x0"))
    out["sigma_z0_mm"] = _num(row.get("sigma_z0"))
    if oriented:
        out["u0"], out["v0"] = _num(row.get("u0")), _num(row.get("v0"))
        out["sigma_u0_px"] = _num(row.get("sigma_u0"))
        out["sigma_v0_px"] = _num(row.get("sigma_v0"))
        out["ellipse_px"] = {"a": _num(row.get("ellipse_a_px")),
                             "b": _num(row.get("ellipse_b_px")),
                             "angle_deg": _num(row.get("ellipse_angle_deg"))}
    return out


def _oracle_points(r):
    return [{"point": str(row["point"]), "x": _num(row["x"]), "z": _num(row["z"]),
             "x0": _num(row["x0"]), "z0": _num(row["z0"]),
             "v_x": _num(row["v_x"]), "v_z": _num(row["v_z"]),
             "r_x": _num(row["r_x"]), "r_z": _num(row["r_z"]),
             "w_x": _num(row["w_x"]), "w_z": _num(row["w_z"]),
             "outlier": bool(row["outlier"]), "used": bool(row["used"]),
             **_plate_point(row, r.interior is not None)}
            for row in r.points.to_frame().to_dict("records")]


def _oracle_parallax(sol):
    return [{"point": str(row["point"]), "p": _num(row["p"]), "p0": _num(row["p0"]),
             "v_p": _num(row["v_p"]), "used": bool(row["used"])}
            for row in sol.parallax.to_frame().to_dict("records")]


def _same_as_oracle(sol):
    doc = solution_to_dict(sol, "book.csv")
    for st, r in sol.images.items():
        old = json.dumps(_oracle_points(r), ensure_ascii=False, allow_nan=False)
        assert json.dumps(doc["images"][st]["points"], ensure_ascii=False,
                          allow_nan=False) == old, st
    assert json.dumps(doc["parallax"], allow_nan=False) == \
        json.dumps(_oracle_parallax(sol), allow_nan=False)
    return doc


def _blunder_and_holes(fb):
    """An outlier, a point not on the right image, an unused row: NaN, False and None cells."""
    left, right = fb.stations["L"], fb.stations["R"]
    left.set(3, "x", str(float(left.get(3, "x")) + 0.2))
    right.set(5, "x", "")
    right.set(5, "z", "")
    left.set(7, "use", False)
    return fb


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_seeded_book_serialises_as_the_row_by_row_code_did(seed):
    fb, _ = synthetic_pair(seed, 40)
    doc = _same_as_oracle(solve_fieldbook(_blunder_and_holes(fb)))
    points = doc["images"]["L"]["points"]
    assert any(p["outlier"] for p in points)  # the oracle was compared on an outlier too
    assert any(not p["used"] for p in points)


@pytest.mark.parametrize("name", ["scanned_pair.csv", "survey_pair.csv", "blunder_pair.csv"])
def test_the_samples_serialise_as_the_row_by_row_code_did(name):
    sol = solve_fieldbook(io.load(SAMPLES / name))
    doc = _same_as_oracle(sol)
    if name == "scanned_pair.csv":  # pixel rows, unmeasured rows and the ellipse were compared
        points = [p for img in doc["images"].values() for p in img["points"]]
        assert any("u" in p for p in points) and any("u" not in p for p in points)
        assert any(not p["measured"] for p in points)
        assert all("ellipse_px" in p for p in points)


def test_a_missing_or_none_cell_becomes_null_as_before():
    fb, _ = synthetic_pair(0, 12)
    sol = solve_fieldbook(fb)
    assert len(sol.parallax)  # computed (and kept) before the cells below are spoiled
    p = sol.images["L"].points
    p.x = p.x.astype(object)
    p.x[0] = None
    p.v_x[1] = np.inf
    p.u, p.v = np.full(len(p), np.nan), np.full(len(p), np.nan)
    p.u[2], p.v[2] = 10.5, 20.25
    p.u[3] = 1.0  # u without v: neither is written
    doc = _same_as_oracle(sol)
    pts = doc["images"]["L"]["points"]
    assert pts[0]["x"] is None and pts[1]["v_x"] is None
    assert (pts[2]["u"], pts[2]["v"]) == (10.5, 20.25) and "u" not in pts[3]
