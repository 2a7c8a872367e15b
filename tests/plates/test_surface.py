"""The surface of a synthetic hillside (§15) against its truth: 1–3 km, base 250 m, plates of
0.075 mm pixels, orientation solved from 12 control points (λ, β ± 2″, clicks ± 0.1 px)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from core.surface import SurfaceCancelled, surface
from core.surface.contours import contours
from tests.surface_scene import book, nmad, rendered, seen_by_both, true_height

CELL = 5.0


@pytest.fixture(scope="module")
def hill():
    sc = rendered()
    res = surface(book(sc), sc.images, CELL)
    ce, cn = res.grid.centres()
    return sc, res, ce, cn


def test_the_dem_agrees_with_the_true_surface(hill):
    sc, res, ce, cn = hill
    both = seen_by_both(sc, ce, cn)
    ok = both & np.isfinite(res.dem.height)
    err = res.dem.height[ok] - true_height(sc, ce[ok], cn[ok])
    assert ok.sum() > 500
    assert nmad(err) <= 0.3
    assert abs(float(np.median(err))) <= 0.15
    assert ok.sum() / both.sum() >= 0.8  # heights in 80 % of the cells both plates see


def test_sigma_h_describes_the_errors(hill):
    sc, res, ce, cn = hill
    ok = seen_by_both(sc, ce, cn) & np.isfinite(res.dem.height)
    err = res.dem.height[ok] - true_height(sc, ce[ok], cn[ok])
    ratio = nmad(err) / float(np.median(res.dem.sigma[ok]))
    assert 0.5 <= ratio <= 2.0
    assert np.isfinite(res.dem.sigma[np.isfinite(res.dem.height)]).all()
    assert (res.sigma_enh > 0).all()


def test_no_data_outside_the_area_both_plates_see(hill):
    _, res, _, _ = hill
    assert not np.isfinite(res.dem.height[~res.seen]).any()
    assert 0.0 < res.coverage <= 1.0


def test_contours_lie_at_their_height(hill):
    sc, res, ce, cn = hill
    lines = contours(res.dem, 10.0)
    assert lines and any(c.index for c in lines) and any(not c.index for c in lines)
    assert all((c.height / 10.0) % 5 == 0 for c in lines if c.index)
    # the DEM, interpolated at every vertex, is the contour's height
    dem = RegularGridInterpolator((cn[::-1, 0], ce[0]), res.dem.height[::-1].astype(float))
    en = np.concatenate([c.en for c in lines])
    level = np.concatenate([np.full(len(c.en), c.height) for c in lines])
    at = dem(np.column_stack([en[:, 1], en[:, 0]]))
    fin = np.isfinite(at)
    assert np.abs(at[fin] - level[fin]).max() < 1e-6 * max(1.0, np.abs(level).max())
    # and the true surface is there too, to the DEM's accuracy
    truth = true_height(sc, en[:, 0], en[:, 1])
    seen = seen_by_both(sc, en[:, 0], en[:, 1])
    assert nmad(truth[seen] - level[seen]) < 0.5


def test_progress_and_cancel(hill):
    sc, _, _, _ = hill
    seen = []
    with pytest.raises(SurfaceCancelled):
        surface(book(sc), sc.images, CELL, progress=lambda d, t: seen.append((d, t)),
                cancelled=lambda: len(seen) >= 1)
    assert seen and seen[0][1] >= 1


def test_uint16_scans_give_the_same_surface(hill):
    sc, res, _, _ = hill
    images = {s: np.clip(np.round(img * 256.0), 0, 65535).astype(np.uint16)
              for s, img in sc.images.items()}
    res16 = surface(book(sc), images, CELL)
    both = np.isfinite(res.dem.height) & np.isfinite(res16.dem.height)
    assert both.sum() > 0.95 * np.isfinite(res.dem.height).sum()
    assert nmad(res.dem.height[both] - res16.dem.height[both]) < 0.1


def test_a_finer_scan_matched_at_its_pyramid_level_gives_the_same_dem(hill, monkeypatch):
    """The pair upsampled 4× (uint16, pixels of 0.01875 mm, the clicks and the principal point
    carried over) and matched at level 2 sees what the pair itself does at level 0: the level's
    pixel centres, (u + 0.5)/4 − 0.5, are where the scan's are."""
    import cv2

    sc, res, ce, cn = hill
    k = 4
    fine = book(sc)
    for st in ("L", "R"):
        fine.plates[st].pixel_mm = sc.pitch_mm / k
        fine.plates[st].principal_px = ((sc.u0 + 0.5) * k - 0.5, (sc.v0 + 0.5) * k - 0.5)
        t = fine.stations[st]
        for i in range(len(t)):
            for c in ("u", "v"):
                t.set(i, c, f"{(float(t.get(i, c)) + 0.5) * k - 0.5:.3f}")
    images = {st: np.clip(cv2.resize(img.astype(np.float32), None, fx=k, fy=k,
                                     interpolation=cv2.INTER_CUBIC) * 256, 0, 65535
                          ).astype(np.uint16) for st, img in sc.images.items()}
    monkeypatch.setattr("core.surface.level_for", lambda *a, **kw: 2)
    res4 = surface(fine, images, CELL)
    assert res4.level == 2
    ok = seen_by_both(sc, ce, cn) & np.isfinite(res.dem.height)
    err = res.dem.height[ok] - true_height(sc, ce[ok], cn[ok])
    ce4, cn4 = res4.grid.centres()
    ok4 = seen_by_both(sc, ce4, cn4) & np.isfinite(res4.dem.height)
    err4 = res4.dem.height[ok4] - true_height(sc, ce4[ok4], cn4[ok4])
    assert abs(float(np.median(err4) - np.median(err))) < 0.03
    assert abs(nmad(err4) - nmad(err)) < 0.05
    assert abs(ok4.sum() - ok.sum()) < 0.05 * ok.sum()
