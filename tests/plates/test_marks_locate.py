"""Sub-pixel location of one mark against anti-aliased synthetic truth
(core/photo/marks/locate.py)."""

import math

import numpy as np
import pytest
from scipy import ndimage

from app.scan.centring import refine_mark
from core.photo.marks.locate import centre_on_click, corner_fit, symmetric_centre
from core.photo.marks.shapes import ink


def _mark(kind, u, v, *, half=20.0, width=4.0, blur=1.0, noise=0.0, seed=0, dark=True,
          shape=(120, 120), quadrant=0, turn=0.02):
    a = ink(kind, u, v, shape, half, width, turn, quadrant)
    img = ndimage.gaussian_filter(a, blur)
    img = (200 - 150 * img) if dark else (40 + 170 * img)
    if noise:
        img = img + np.random.default_rng(seed).normal(0, noise, shape)
    return img


@pytest.mark.parametrize("kind", ["cross", "dot", "ring"])
@pytest.mark.parametrize("dark", [True, False])
def test_the_symmetric_centre_is_the_truth_to_a_hundredth_of_a_pixel(kind, dark):
    rng = np.random.default_rng(3)
    for _ in range(4):
        u, v = 60 + rng.uniform(-0.5, 0.5), 60 + rng.uniform(-0.5, 0.5)
        got = symmetric_centre(_mark(kind, u, v, dark=dark), u + 2.3, v - 1.7, 34,
                               max_shift=4)
        assert math.hypot(got.u - u, got.v - v) < 0.01
        assert got.score > 0.99


@pytest.mark.parametrize("kind", ["cross", "dot", "ring"])
def test_sigma_of_the_symmetric_centre_agrees_with_monte_carlo(kind):
    """The σ each fit reports against the scatter of 60 fits with fresh white noise."""
    u, v = 60.37, 59.81
    base = _mark(kind, u, v)
    rng = np.random.default_rng(7)
    err, sig = [], []
    for _ in range(60):
        img = base + rng.normal(0, 6.0, base.shape)
        got = symmetric_centre(img, 61, 59, 34, max_shift=4)
        err.append((got.u - u, got.v - v))
        sig.append((got.sigma_u, got.sigma_v))
    err, sig = np.array(err), np.array(sig)
    ratio = err.std(axis=0) / sig.mean(axis=0)
    assert np.all((ratio > 0.7) & (ratio < 1.5)), ratio
    assert np.all(np.abs(err.mean(axis=0)) < 3 * err.std(axis=0) / math.sqrt(60))  # no bias


def test_sigma_takes_film_grain_s_correlation_into_account():
    u, v = 60.37, 59.81
    base = _mark("cross", u, v)
    rng = np.random.default_rng(8)
    err, sig = [], []
    for _ in range(60):
        grain = ndimage.gaussian_filter(rng.normal(0, 1, base.shape), 1.0)
        img = base + 6.0 * grain / grain.std()
        got = symmetric_centre(img, 61, 59, 34, max_shift=4)
        err.append((got.u - u, got.v - v))
        sig.append((got.sigma_u, got.sigma_v))
    ratio = np.array(err).std(axis=0) / np.array(sig).mean(axis=0)
    assert np.all((ratio > 0.6) & (ratio < 1.7)), ratio


def test_a_corner_mark_is_matched_to_a_few_hundredths():
    rng = np.random.default_rng(4)
    for quadrant in range(4):
        u, v = 60 + rng.uniform(-0.5, 0.5), 60 + rng.uniform(-0.5, 0.5)
        img = _mark("corner", u, v, quadrant=quadrant, noise=2.0, seed=quadrant)
        got = corner_fit(img, u + 1.5, v - 1.0, 20.0, 4.0, quadrant)
        assert math.hypot(got.u - u, got.v - v) < 0.05
        assert got.sigma_u < 0.05 and got.score > 0.95


@pytest.mark.parametrize("off", [(3, 0), (0, -3), (3, 3), (8, 1), (1, 15), (-17, 0)])
def test_click_centring_on_a_cross_is_unbiased_anywhere_on_the_mark(off):
    """A centroid is 0.86 px off on a cross clicked 3 px off; the symmetric centre
    is within 0.1 px wherever on the cross (its arms are 20 px long) the click falls."""
    u, v = 100.3, 99.6
    img = _mark("cross", u, v, shape=(200, 200), noise=2.0)
    got = centre_on_click(img, u + off[0], v + off[1])
    assert math.hypot(got.u - u, got.v - v) < 0.1
    uu, vv = refine_mark(np.clip(np.round(img), 0, 255).astype(np.uint8), u + off[0],
                         v + off[1])
    assert math.hypot(uu - u, vv - v) < 0.1


def test_a_click_on_nothing_finds_nothing():
    flat = np.full((200, 200), 120.0) + np.random.default_rng(1).normal(0, 2, (200, 200))
    assert centre_on_click(flat, 100, 100) is None


def test_sigma_of_the_corner_model_agrees_with_monte_carlo():
    u, v = 60.37, 59.81
    base = _mark("corner", u, v, quadrant=1)
    rng = np.random.default_rng(9)
    err, sig = [], []
    for _ in range(30):
        got = corner_fit(base + rng.normal(0, 6.0, base.shape), 61, 59, 20.0, 4.0, 1)
        err.append((got.u - u, got.v - v))
        sig.append((got.sigma_u, got.sigma_v))
    ratio = np.array(err).std(axis=0) / np.array(sig).mean(axis=0)
    assert np.all((ratio > 0.6) & (ratio < 1.6)), ratio
