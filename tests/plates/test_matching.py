"""Correlation and least-squares matching (core.photo.matching) against a warped texture whose truth
is known to the pixel's thousandth, and LSM's σ against the scatter of a Monte Carlo run."""

import math

import numpy as np
import pytest
from scipy import ndimage

from core.photo.matching import (
    HALF,
    lsm,
    ncc_map,
    ncc_maps,
    noise_sigma,
    parabola_peak,
    patch,
    warped_templates,
)

A = np.array([[1.08, 0.21], [-0.02, 0.97]])  # target offsets per source offset
SHIFT = np.array([3.3, -2.7])


@pytest.fixture(scope="module")
def pair():
    """A texture (source) and its affine image (target): target(p) = source(A⁻¹(p) …)."""
    rng = np.random.default_rng(1)
    tex = ndimage.gaussian_filter(rng.normal(size=(260, 260)), 2.0)
    tex = 128 + 40 * tex / tex.std()
    ai = np.linalg.inv(A)
    vv, uu = np.mgrid[0:200, 0:200].astype(float)
    # target pixel p shows source point s = A⁻¹·(p − SHIFT) … so source s lands at A·s + SHIFT
    su = ai[0, 0] * (uu - SHIFT[0]) + ai[0, 1] * (vv - SHIFT[1])
    sv = ai[1, 0] * (uu - SHIFT[0]) + ai[1, 1] * (vv - SHIFT[1])
    target = ndimage.map_coordinates(tex, [sv, su], order=3)
    return tex[:200, :200].copy(), target


def _truth(u, v):
    return A @ np.array([u, v]) + SHIFT


def test_ncc_map_is_the_direct_correlation():
    rng = np.random.default_rng(2)
    region = rng.normal(size=(30, 40))
    t = rng.normal(size=(7, 7))
    got = ncc_map(region, t)
    i, j = 5, 11
    w = region[i:i + 7, j:j + 7]
    direct = np.corrcoef(w.ravel(), t.ravel())[0, 1]
    assert got.shape == (24, 34) and got[i, j] == pytest.approx(direct, abs=1e-10)
    assert np.allclose(ncc_maps(region, [t, 2 * t + 5])[1], got)  # gain and offset: the same


def test_ncc_of_a_flat_region_is_nan_not_a_crash():
    assert np.isnan(ncc_map(np.full((20, 20), 7.0), np.arange(25.0).reshape(5, 5))).all()


def test_parabola_peak_of_a_sampled_parabola():
    y, x = np.mgrid[-2:3, -2:3].astype(float)
    s = -((x - 0.3) ** 2) - 2 * (y + 0.2) ** 2
    di, dj = parabola_peak(s, 2, 2)
    assert (di, dj) == (pytest.approx(-0.2), pytest.approx(0.3))


def test_lsm_finds_the_affine_image_to_a_thousandth(pair):
    src, tgt = pair
    c = (100, 90)
    tu, tv = _truth(100.4, 89.7)
    r = lsm(patch(src, *c, HALF), tgt, tu - 0.4 * 1.08 + 0.8, tv + 0.6, np.eye(2),
            (0.4, -0.3))
    assert r.converged and math.hypot(r.u - tu, r.v - tv) < 2e-3
    assert np.allclose(r.affine, A, atol=2e-3) and r.rho > 0.999


def test_lsm_that_cannot_fit_says_so(pair):
    src, tgt = pair
    r = lsm(patch(src, 100, 90, HALF), tgt, 3.0, 3.0)  # the window leaves the target
    assert not r.converged and math.isnan(r.u)


def test_warped_template_is_what_the_target_shows(pair):
    src, tgt = pair
    (t,) = warped_templates(src, 100, 90, HALF, [A])
    tu, tv = _truth(100, 90)
    ref = ndimage.map_coordinates(tgt, np.mgrid[-HALF:HALF + 1, -HALF:HALF + 1]
                                  + np.array([tv, tu])[:, None, None], order=3)
    assert np.corrcoef(t.ravel(), ref.ravel())[0, 1] > 0.999


def test_noise_estimate():
    rng = np.random.default_rng(4)
    smooth = ndimage.gaussian_filter(rng.normal(size=(300, 300)), 4.0) * 400
    assert noise_sigma(smooth + rng.normal(0, 2.0, smooth.shape)) == pytest.approx(2.0, rel=0.1)


def test_lsm_sigma_is_the_scatter_of_a_monte_carlo_run(pair):
    """200 noise realisations of both images (σ 2 grey values after a 0.7 px blur): LSM's σ_u,
    σ_v agree with the actual scatter of its positions within 20 %, and the bias is below
    0.01 px (0.003 here: each image blurred in its own pixels is not quite an affine image of
    the other, a model error that no σ from noise covers)."""
    src0, tgt0 = (ndimage.gaussian_filter(p, 0.7) for p in pair)
    rng = np.random.default_rng(5)
    c = (100, 90)
    tu, tv = _truth(*c)
    got, sig = [], []
    for _ in range(200):
        src = src0[60:140, 50:130] + rng.normal(0, 2.0, (80, 80))
        tgt = tgt0 + rng.normal(0, 2.0, tgt0.shape)
        r = lsm(patch(src, c[0] - 50, c[1] - 60, HALF), tgt, round(tu) + 0.4, round(tv) - 0.3,
                np.eye(2))
        assert r.converged
        got.append((r.u - tu, r.v - tv))
        sig.append((r.sigma_u, r.sigma_v))
    got, sig = np.array(got), np.array(sig)
    ratio = got.std(axis=0) / sig.mean(axis=0)
    assert np.all((ratio > 0.8) & (ratio < 1.2)), ratio
    assert np.all(np.abs(got.mean(axis=0)) < 0.01)
