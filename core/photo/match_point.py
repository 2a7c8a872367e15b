"""One point from one plate onto the other (§13): correlation over the search region's pixels,
then least-squares matching from the best, and a status for every outcome.

The thresholds are the method's, in one place (docs/matching.md gives what they do to the
benchmark): a best correlation below ``MIN_SCORE`` is *low correlation*; a second local maximum
farther than ``SEPARATION_PX`` whose misfit 1 − ρ is less than ``AMBIGUITY`` times the best's is
*ambiguous* (1 − ρ is the residual variance of the fit relative to the patch's, so this is a
ratio of residuals, as Lowe's ratio test is for descriptor distances); a template whose
contrast is below ``MIN_SNR`` times the plate's noise is featureless (low correlation, with its
own message), and so is one with more than ``MAX_FLAT_SHARE`` of it at noise level (sky, water);
LSM that does not converge, walks off, ends outside the region or is not confirmed by the match
back from the target (``ROUND_TRIP_PX``) is *not found*.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from core.photo.matching import HALF, lsm, ncc_maps, parabola_peak, patch, warped_templates

MIN_SCORE = 0.6
AMBIGUITY = 2.0
SEPARATION_PX = 4.0
MIN_SNR = 3.0
#: a template with more than this share of its 5 × 5 blocks featureless (their σ below
#: ``FLAT_SNR`` times the noise: nothing but noise) straddles sky or water: the edge there is
#: an occluding contour or a shoreline, which moves unlike the surface (not matched)
MAX_FLAT_SHARE = 0.2
FLAT_SNR = 1.5
MAX_SIGMA_PX = 0.5  # an LSM position less certain than this is no better than a click
#: matched back from the target, the point must come home within this (px): a fit that the
#: reverse fit does not confirm has found a minimum of the model's misfit, not the point
ROUND_TRIP_PX = 0.3
TILE = 256  # candidates are correlated tile by tile: small FFTs along a long line
#: gradients (per px of the source) of the shift along the epipolar direction that the
#: correlation tries: a surface receding or turning away shears the patch along the line
#: (on a hillside from 1 to 3 km the shear reaches 0.4)
GRADIENTS = tuple((gu, gv) for gu in (-0.2, 0.0, 0.2) for gv in (-0.5, -0.25, 0.0, 0.25, 0.5))

MATCHED, AMBIGUOUS, LOW, OUTSIDE, NOT_FOUND = ("matched", "ambiguous", "low correlation",
                                               "outside", "not found")
STATUSES = (MATCHED, AMBIGUOUS, LOW, OUTSIDE, NOT_FOUND)


@dataclass
class PointMatch:
    """What matching one point gave: a position only when ``status`` is matched."""

    status: str
    why: str  # the reason's key: matched, ambiguous, duplicate, low, featureless, outside, …
    u: float = math.nan
    v: float = math.nan
    sigma_u: float = math.nan
    sigma_v: float = math.nan
    score: float = math.nan  # best correlation (NCC); LSM's ρ for a matched point
    second: float = math.nan  # the runner-up's correlation
    second_uv: tuple[float, float] = (math.nan, math.nan)
    ncc_uv: tuple[float, float] = (math.nan, math.nan)  # correlation alone: peak + parabola
    lsm_uv: tuple[float, float] = (math.nan, math.nan)  # LSM wherever it ended
    extra: dict = field(default_factory=dict)


def correlate(templates: list[np.ndarray], target: np.ndarray, cu: np.ndarray,
              cv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The best NCC over ``templates`` centred at each integer target pixel (cu, cv) (n,), and
    which template gave it; NaN where the window leaves the target or the target is flat."""
    h, w = target.shape
    out = np.full(len(cu), np.nan)
    which = np.zeros(len(cu), int)
    inside = (cu >= HALF) & (cv >= HALF) & (cu < w - HALF) & (cv < h - HALF)
    idx = np.flatnonzero(inside)
    if not len(idx):
        return out, which
    tiles = (cu[idx] // TILE) * 100_003 + cv[idx] // TILE
    for key in np.unique(tiles):
        sel = idx[tiles == key]
        u0, u1 = int(cu[sel].min()), int(cu[sel].max())
        v0, v1 = int(cv[sel].min()), int(cv[sel].max())
        region = np.asarray(target[v0 - HALF:v1 + HALF + 1, u0 - HALF:u1 + HALF + 1], float)
        scores = ncc_maps(region, templates)[:, cv[sel] - v0, cu[sel] - u0]
        best = np.argmax(np.nan_to_num(scores, nan=-2.0), axis=0)
        out[sel] = scores[best, np.arange(len(sel))]
        which[sel] = best
    return out, which


def _local_maxima(cu: np.ndarray, cv: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Indices of candidates not beaten by any of their 8 neighbours among the candidates."""
    w = int(cu.max()) + 3
    keys = (cv + 1) * w + (cu + 1)
    order = np.argsort(keys)
    sk, ss = keys[order], s[order]
    best = np.ones(len(s), bool)
    for du in (-1, 0, 1):
        for dv in (-1, 0, 1):
            if du == dv == 0:
                continue
            nk = keys + dv * w + du
            j = np.clip(np.searchsorted(sk, nk), 0, len(sk) - 1)
            there = sk[j] == nk
            best &= ~(there & (ss[j] > s))
    return np.flatnonzero(best & np.isfinite(s))


def match_point(source: np.ndarray, target: np.ndarray, u: float, v: float, cu: np.ndarray,
                cv: np.ndarray, affine0: np.ndarray, noise: float,
                accept: Callable[[float, float], bool] | None = None,
                along: np.ndarray | None = None) -> PointMatch:
    """Match the point (u, v) of ``source`` among candidate target pixels (cu, cv).

    Parameters
    ----------
    source, target : ndarray (H, W)
        The two plates as grey images.
    u, v : float
        The point on ``source`` (px).
    cu, cv : ndarray (n,) of int
        Target pixels where the centre of the template may fall (the search region).
    affine0 : ndarray (2, 2)
        Approximate local map of source offsets onto the target (LSM's start).
    noise : float
        White noise σ of the source plate (grey values), for the featureless test.
    accept : callable, optional
        ``accept(u, v) -> bool``: whether LSM's end position still lies in the search region.
    along : ndarray (2,), optional
        The epipolar direction on the target (unit): the correlation also tries the patch
        sheared along it (``GRADIENTS``); without it, ``affine0`` alone.

    Returns
    -------
    PointMatch
    """
    c0u, c0v = int(round(u)), int(round(v))
    template = patch(source, c0u, c0v, HALF)
    if template is None:
        return PointMatch(OUTSIDE, "outside_source")
    cu, cv = np.asarray(cu, int), np.asarray(cv, int)
    h, w = target.shape
    if not ((cu >= HALF) & (cv >= HALF) & (cu < w - HALF) & (cv < h - HALF)).any():
        return PointMatch(OUTSIDE, "outside")
    contrast = float(template.std())
    if contrast < MIN_SNR * noise or contrast == 0.0:
        return PointMatch(LOW, "featureless", extra={"contrast": contrast, "noise": noise})
    blocks = template[:25, :25].reshape(5, 5, 5, 5).std(axis=(1, 3)) if template.shape[0] >= 25 \
        else np.full((1, 1), contrast)
    flat = float((blocks < FLAT_SNR * noise).mean())
    if flat > MAX_FLAT_SHARE:
        return PointMatch(LOW, "part_featureless", extra={"share": flat})
    maps = [affine0] if along is None else [affine0 + np.outer(along, g) for g in GRADIENTS]
    maps = [a for a in maps if np.linalg.det(a) > 0.25]
    templates = warped_templates(source, c0u, c0v, HALF, maps)
    if templates is None:
        return PointMatch(OUTSIDE, "outside_source")
    s, which = correlate(templates, target, cu, cv)
    if not np.isfinite(s).any():
        return PointMatch(OUTSIDE, "outside")
    peaks = _local_maxima(cu, cv, s)
    peaks = peaks[np.argsort(-s[peaks])]
    b = int(peaks[0])
    far = np.hypot(cu[peaks] - cu[b], cv[peaks] - cv[b]) > SEPARATION_PX
    second = int(peaks[far][0]) if far.any() else -1
    out = PointMatch(NOT_FOUND, "", score=float(s[b]))
    if second >= 0:
        out.second, out.second_uv = float(s[second]), (float(cu[second]), float(cv[second]))
    off = np.array([u - c0u, v - c0v])
    a_best = maps[int(which[b])]
    # correlation alone: integer peak, a parabola through its neighbours, the offset mapped
    around, _ = correlate([templates[int(which[b])]], target,
                          cu[b] + np.array([-1, 0, 1, 0, 0]), cv[b] + np.array([0, -1, 0, 1, 0]))
    grid = np.full((3, 3), np.nan)
    grid[1, 0], grid[0, 1], grid[1, 2], grid[2, 1], grid[1, 1] = around
    di, dj = parabola_peak(grid, 1, 1)
    shift = a_best @ off
    out.ncc_uv = (cu[b] + dj + shift[0], cv[b] + di + shift[1])
    if out.score < MIN_SCORE:
        out.status, out.why = LOW, "low"
        return out
    if second >= 0 and 1.0 - out.second < AMBIGUITY * (1.0 - out.score):
        out.status, out.why = AMBIGUOUS, "ambiguous"
        return out
    r = lsm(template, target, float(cu[b] + dj), float(cv[b] + di), a_best, (off[0], off[1]))
    out.lsm_uv = (r.u, r.v)
    if not r.converged or not (math.isfinite(r.u) and math.isfinite(r.v)):
        out.why = "not_converged"
        return out
    if accept is not None and not accept(r.u, r.v):
        out.why = "left_region"
        return out
    if not r.rho >= MIN_SCORE:
        out.status, out.why = LOW, "low"
        out.score = r.rho
        return out
    back = _round_trip(source, target, u, v, r.u, r.v, r.affine)
    out.extra["round_trip"] = back
    if not back <= ROUND_TRIP_PX:
        out.why = "inconsistent"
        return out
    if max(r.sigma_u, r.sigma_v) > MAX_SIGMA_PX:
        out.status, out.why = LOW, "weak"
        out.extra = {"sigma": max(r.sigma_u, r.sigma_v)}
        return out
    out.status, out.why = MATCHED, "matched"
    out.u, out.v, out.sigma_u, out.sigma_v, out.score = r.u, r.v, r.sigma_u, r.sigma_v, r.rho
    return out


def _round_trip(source: np.ndarray, target: np.ndarray, u: float, v: float, tu: float,
                tv: float, affine: np.ndarray) -> float:
    """How far (px) from (u, v) the target's patch at (tu, tv) is matched back on the source
    (inf when the reverse fit fails)."""
    cu, cv = int(round(tu)), int(round(tv))
    tpl = patch(target, cu, cv, HALF)
    if tpl is None:
        return math.inf
    inv = np.linalg.inv(affine)
    off = np.array([tu - cu, tv - cv])
    start = np.array([u, v]) - inv @ off
    r = lsm(tpl, source, float(start[0]), float(start[1]), inv, (off[0], off[1]))
    if not r.converged:
        return math.inf
    return math.hypot(r.u - u, r.v - v)
