"""The surface's geometry against independent code: the rectified rows are epipolar, and every
match's point is the least-squares point of scipy on the scene's own projection (§10)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import least_squares

from core.photo.interior import fit_interior
from core.solve.epipolar import View
from core.surface.points import intersect_matches
from core.surface.rectify import rectify_geometry
from tests.synthetic.synth_match import Scene


@pytest.fixture(scope="module")
def pair():
    sc = Scene(width=480, height=348, pitch_mm=0.075)  # geometry only: nothing rendered
    interior = fit_interior("pitch", pixel_mm=sc.pitch_mm, principal_px=(sc.u0, sc.v0))
    views = tuple(View(sc.stations[s], tuple(np.radians(sc.angles_deg[s])), sc.f, interior,
                       np.diag([1e-10, 2e-10, 3e-10])) for s in ("L", "R"))
    rect = rectify_geometry(views[0], views[1], ((348, 480), (348, 480)), 0, 4000)
    return sc, rect


def _hill_matches(sc, rect, n=40):
    """Rectified L pixels on the hill and their exact disparities, from the scene."""
    rng = np.random.default_rng(1)
    col = rng.uniform(0, rect.width[0] - 1, 40 * n)
    row = rng.uniform(0, rect.height - 1, 40 * n)
    x, z, _ = rect.plate_mm(0, col, row)
    u, v = sc.to_px(x, z)
    ut, vt, seen = sc.correspondence("L", u, v, margin=5.0)
    xr, zr = sc.to_mm(ut, vt)
    ray = np.column_stack([xr, np.full(len(xr), sc.f), zr]) @ sc.m["R"] @ rect.m.T
    col_r = rect.f_px * ray[:, 0] / ray[:, 1] + rect.cu[1]
    row_r = rect.cv - rect.f_px * ray[:, 2] / ray[:, 1]
    keep = np.flatnonzero(seen)[:n]
    return col[keep], row[keep], (col - col_r)[keep], (row_r - row)[keep], u[keep], v[keep]


def test_rectified_rows_are_epipolar(pair):
    sc, rect = pair
    *_, drow, _, _ = _hill_matches(sc, rect)
    assert np.abs(drow).max() < 0.05  # c(D_L) ≠ c(D_R) only: hundredths of a pixel


def test_points_agree_with_scipy_on_the_scenes_projection(pair):
    sc, rect = pair
    col, row, d, _, u, v = _hill_matches(sc, rect)
    cloud = intersect_matches(rect, sc.stations, col, row, d)
    assert len(cloud) == len(col)
    truth, _ = sc.hit("L", sc.ray("L", u, v))
    for k in range(len(col)):
        meas = np.concatenate([[u[k], v[k]],
                               np.array(sc.project("R", truth[k:k + 1])[:2]).ravel()])

        def resid(p, meas=meas):
            ul, vl, _ = sc.project("L", p[None])
            ur, vr, _ = sc.project("R", p[None])
            return np.array([ul[0], vl[0], ur[0], vr[0]]) - meas
        fit = least_squares(resid, cloud.enh[k] + 5.0, xtol=1e-12, ftol=1e-12)
        assert np.linalg.norm(fit.x - cloud.enh[k]) < 0.02
        assert np.linalg.norm(truth[k] - cloud.enh[k]) < 0.05


def test_dp_dd_is_the_derivative_by_the_disparity(pair):
    sc, rect = pair
    col, row, d, *_ = _hill_matches(sc, rect, 10)
    a = intersect_matches(rect, sc.stations, col, row, d - 0.01)
    b = intersect_matches(rect, sc.stations, col, row, d + 0.01)
    c = intersect_matches(rect, sc.stations, col, row, d)
    np.testing.assert_allclose(c.dp_dd, (b.enh - a.enh) / 0.02, rtol=2e-3, atol=2e-3)
    assert (c.var_theta > 0).all()


def test_a_level_is_read_strip_by_strip_without_a_float_copy(tmp_path):
    import tracemalloc

    from core.surface.rectify import STRIP_ROWS, read_level, stretch_of

    h, w = 3000, 4000
    scan = np.lib.format.open_memmap(tmp_path / "scan.npy", "w+", np.uint16, (h, w))
    scan[:] = (np.arange(w, dtype=np.uint32)[None, :] * 7 + np.arange(h)[:, None] * 3) % 60000
    scan.flush()
    tracemalloc.start()
    level = read_level(scan, 1, stretch_of(scan))
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert level.shape == (h // 2, w // 2) and level.dtype == np.uint8
    # the level itself and two strips' floats at most, whatever the scan's height: a float32
    # copy of this scan alone would be 48 MB
    strip = 2 * STRIP_ROWS * w * 4
    assert peak < level.nbytes + 2 * strip < h * w * 4
    block = scan[:2, :2].astype(float).mean()
    lo, hi = stretch_of(scan)
    assert abs(level[0, 0] - np.clip((block - lo) * 255 / (hi - lo), 0, 255)) <= 1
