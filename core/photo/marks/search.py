"""The coarse search for fiducial marks: templates, their consensus, a robust similarity (§12).

Around each predicted position a window of a few hundred px is reduced (block means) so that a
mark of the size tried is 4.5–9 px across its half, and correlated with the template of every
shape (a corner in each of its four turns), normalised so that one map answers both polarities:
+1 dark on bright… −1 the reverse, as the template's ink is the mark's. For every shape, size and
polarity a similarity from the calibrated layout to the peaks is chosen by RANSAC over pairs of
marks (each with its few best peaks); the plate's are those with the best median peak where
their similarity puts the marks, so the picture's own structure beside a mark does not decide.
That similarity predicts every mark to a few px; a mark whose peak is not there is searched for
again close to where the others put it.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import fft

from core.photo.marks.locate import Pixels, grey_window
from core.photo.marks.shapes import TYPES, WIDTH_RATIO, template

HALF_AT_LEVEL = 6.0  # px: a mark's half-size on the reduced window is 4.5 … 9 px
M_MAX = 2 * (math.ceil(1.5 * 1.5 * HALF_AT_LEVEL) + 2) + 1  # the largest template (shapes.py)
PEAKS = 3  # best peaks kept per mark for the consensus of the similarity


@dataclass(frozen=True)
class Config:
    """A plate's kind of mark: the shape, its half-size in px, the polarity (+1 dark ink)."""

    kind: str
    half: float
    polarity: int

    @property
    def width(self) -> float:
        return max(2.0, WIDTH_RATIO * 2 * self.half)


@dataclass
class Peak:
    u: float
    v: float
    score: float  # the normalised correlation, in the plate's polarity
    quadrant: int = 0


def level_of(half: float) -> int:
    return max(1, round(half / HALF_AT_LEVEL))


def reduced(image: Pixels, u: float, v: float, radius: float,
            k: int) -> tuple[np.ndarray, int, int]:
    """Block means k×k of the window of ``radius`` px around (u, v), and its corner (u0, v0) in
    full-scale px; empty when the window misses the scan."""
    h, w = image.shape[:2]
    u0 = max(int(u - radius) // k * k, 0)
    v0 = max(int(v - radius) // k * k, 0)
    u1, v1 = min(int(u + radius) + 1, w), min(int(v + radius) + 1, h)
    u1, v1 = u0 + (u1 - u0) // k * k, v0 + (v1 - v0) // k * k
    if u1 <= u0 or v1 <= v0:
        return np.zeros((0, 0)), u0, v0
    a = grey_window(image, u0, v0, u1, v1)
    return a.reshape(a.shape[0] // k, k, a.shape[1] // k, k).mean(axis=(1, 3)), u0, v0


class Correlator:
    """Normalised correlation of one picture with templates up to ``m_max`` px square: the
    picture's FFT made once for all of them, its box sums once per template size."""

    def __init__(self, picture: np.ndarray, m_max: int) -> None:
        self.picture, (h, w) = picture, picture.shape
        self.ok = h >= m_max and w >= m_max
        if not self.ok:
            return
        # size ≥ h + m − 1: no template of up to m_max wraps round into the valid region
        self.size = (fft.next_fast_len(h + m_max, real=True),
                     fft.next_fast_len(w + m_max, real=True))
        # less its mean: the rounding error of the product scales with the picture, not with
        # the contrast of the window. In single precision the transforms take a third of the
        # time; their error in a product is below eps·‖p‖·‖t‖ (0.35 of it measured on the
        # bench's windows), so r is left out (0) where the window's own σ·√n is not a hundred
        # times that: there r could be off by more than 0.004
        centred = picture - picture.mean()
        self.spec = fft.rfft2(centred.astype(np.float32), self.size)
        self._resolved = 100.0 * float(np.finfo(np.float32).eps) * math.sqrt(
            float((centred * centred).sum()))
        self._c1 = np.pad(centred, ((1, 0), (1, 0))).cumsum(0).cumsum(1)
        self._c2 = np.pad(centred * centred, ((1, 0), (1, 0))).cumsum(0).cumsum(1)
        self._boxes: dict[int, np.ndarray] = {}

    def _box(self, m: int) -> np.ndarray:
        """1 / (σ·√n) of the picture under an m × m template at each place; 0 where it is flat
        or too smooth for the product to be resolved."""
        if m not in self._boxes:
            def box(c: np.ndarray) -> np.ndarray:
                return c[m:, m:] - c[:-m, m:] - c[m:, :-m] + c[:-m, :-m]

            var = box(self._c2) - box(self._c1) ** 2 / (m * m)
            floor = max(1e-6 * max(float(var.max()), 1e-300) + 1e-12, self._resolved ** 2)
            den = np.sqrt(np.maximum(var, floor))
            self._boxes[m] = np.where(var > floor, 1.0 / den, 0.0).astype(np.float32)
        return self._boxes[m]

    def ncc(self, t: np.ndarray) -> np.ndarray:
        """The map of correlation coefficients with the (zero-mean, m × m) template ``t``; entry
        (i, j) puts its centre at (j + (m − 1)/2, i + (m − 1)/2) of the picture."""
        inv = self._box(t.shape[0])
        full = fft.irfft2(self.spec * _spectrum(t, self.size), self.size, overwrite_x=True)
        out = full[:inv.shape[0], :inv.shape[1]] * inv
        out *= np.float32(1.0 / math.sqrt(float((t * t).sum())))
        return np.clip(out, -1.0, 1.0, out=out)


@functools.lru_cache(maxsize=64)
def _templates(kind: str, half_level: float, width_level: float
               ) -> tuple[tuple[int, np.ndarray], ...]:
    quads = range(4) if kind == "corner" else range(1)
    # −template: its ink dark on bright, polarity +1
    return tuple((q, -template(kind, half_level, width_level, q)) for q in quads)


_SPECTRA: dict[tuple[int, tuple[int, int]], tuple[np.ndarray, np.ndarray]] = {}


def _spectrum(t: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """conj(FFT) of a template, cached (the same few templates meet windows of one size); the
    entry keeps its template, so that its id is not reused by another array."""
    key = (id(t), size)
    got = _SPECTRA.get(key)
    if got is None or got[0] is not t:
        if len(_SPECTRA) > 256:
            _SPECTRA.clear()
        got = _SPECTRA[key] = (t, np.conj(fft.rfft2(t.astype(np.float32), size)))
    return got[1]


def _peaks(score: np.ndarray, n: int, sep: int) -> list[tuple[int, int, float]]:
    """The n best local maxima of ``score``, at least ``sep`` cells apart (``score`` is
    overwritten)."""
    out: list[tuple[int, int, float]] = []
    s = score
    for _ in range(n):
        i = int(np.argmax(s))
        iy, ix = divmod(i, s.shape[1])
        best = float(s[iy, ix])
        if not best > 0:
            break
        out.append((ix, iy, best))
        s[max(iy - sep, 0):iy + sep + 1, max(ix - sep, 0):ix + sep + 1] = -np.inf
    return out


class Windows:
    """The reduced windows around the predicted marks and their correlators, made once for
    all the shapes tried at one size."""

    def __init__(self, image: Pixels) -> None:
        self.image = image
        self._cache: dict[tuple[float, float, float, float], tuple[Correlator, int, int]] = {}

    def correlator(self, u: float, v: float, radius: float,
                   half: float) -> tuple[Correlator, int, int]:
        k = level_of(half)
        key = (u, v, radius, k)  # the sizes that share a level share its correlator
        if key not in self._cache:
            pic, u0, v0 = reduced(self.image, u, v, radius, k)
            self._cache[key] = (Correlator(pic, M_MAX), u0, v0)
        return self._cache[key]


def mark_peaks(image: Pixels, u: float, v: float, radius: float, kind: str, half: float,
               n: int = PEAKS, windows: Windows | None = None) -> dict[int, list[Peak]]:
    """Per polarity (+1, −1): the n best peaks of the shape ``kind`` of half-size ``half`` px in
    the window of ``radius`` around (u, v), as full-scale px (best turn of a corner)."""
    k = level_of(half)
    cor, u0, v0 = (windows or Windows(image)).correlator(u, v, radius, half)
    hl = half / k
    wl = max(1.5, WIDTH_RATIO * 2 * hl)
    out: dict[int, list[Peak]] = {1: [], -1: []}
    if not cor.ok:
        return out
    temps = _templates(kind, hl, wl)
    m = temps[0][1].shape[0]
    maps = [cor.ncc(t) for _, t in temps]
    top, low = maps[0].copy(), maps[0].copy()
    for a in maps[1:]:  # pairwise in place: a stack of the turns would be copied whole
        np.maximum(top, a, out=top)
        np.minimum(low, a, out=low)
    for pol, score in ((1, top), (-1, np.negative(low, out=low))):
        for ix, iy, s in _peaks(score, n, max(2, int(hl))):
            pu = u0 + (ix + (m - 1) / 2) * k + (k - 1) / 2
            pv = v0 + (iy + (m - 1) / 2) * k + (k - 1) / 2
            which = int(np.argmax([pol * a[iy, ix] for a in maps]))
            out[pol].append(Peak(pu, pv, s, temps[which][0]))
    return out


def choose_config(image: Pixels, predicted: np.ndarray, layout: np.ndarray,
                  nominal: complex, radius: float, tol_of: Callable[[float], float],
                  kinds: Sequence[str], halves: Sequence[float]
                  ) -> tuple[Config, list[list[Peak]], float, Fit | None]:
    """The plate's shape, size and polarity by the consensus of its marks: the median over the
    marks of the peak each one has where the robust similarity of that shape puts it (0 for a
    mark without one), so that a blob or an edge beside one mark, or beside all of them at
    places that do not agree, does not decide. Returns the shape, every mark's peaks for it,
    the consensus and the similarity (None when no pair of marks agreed)."""
    best: tuple[float, Config, list[list[Peak]], Fit | None] | None = None
    windows = Windows(image)
    for half in halves:
        for kind in kinds:
            found = [mark_peaks(image, u, v, radius, kind, half, windows=windows)
                     for u, v in predicted]
            for pol in (1, -1):
                peaks = [p[pol] for p in found]
                fit = robust_similarity(layout, peaks, nominal, tol_of(half))
                tops = [0.0 if fit is None or c is None else peaks[i][c].score
                        for i, c in enumerate(fit[2] if fit else [None] * len(peaks))]
                s = float(np.median(tops))
                if best is None or s > best[0]:
                    best = (s, Config(kind, half, pol), peaks, fit)
    assert best is not None  # kinds and halves are never empty
    return best[1], best[2], best[0], best[3]


Fit = tuple[complex, complex, list[int | None]]


def _similarity(p: np.ndarray, w: np.ndarray) -> tuple[complex, complex]:
    """w ≈ a·p + b in the least-squares sense (complex numbers: a rotation and scale)."""
    pm, wm = p.mean(), w.mean()
    dp = p - pm
    a = complex((np.conj(dp) * (w - wm)).sum() / (np.abs(dp) ** 2).sum())
    return a, complex(wm - a * pm)


def robust_similarity(layout: np.ndarray, peaks: list[list[Peak]], nominal: complex,
                      tol: float) -> Fit | None:
    """The similarity (u + iv) = a·(x − iz) + b best agreed on by the peaks: RANSAC over pairs of
    marks and their peaks, scale within 5 % and turn within 6° of ``nominal`` (a of the nominal
    pitch); per mark the peak it chose (an index) or None. None when no pair agrees."""
    p = layout[:, 0] - 1j * layout[:, 1]
    n = len(p)
    most = max((len(q) for q in peaks), default=0)
    if most == 0:
        return None
    # every mark's peaks as a padded table: place and score, and which entries are peaks
    where = np.zeros((n, most), complex)
    score = np.zeros((n, most))
    real = np.zeros((n, most), bool)
    for k, q in enumerate(peaks):
        where[k, :len(q)] = [complex(e.u, e.v) for e in q]
        score[k, :len(q)] = [e.score for e in q]
        real[k, :len(q)] = True
    # every pair of marks and a peak of each, in the order of nested loops over them
    combos = [(i, j, a, b) for i in range(n) for j in range(i + 1, n)
              if abs(p[i] - p[j]) >= 1e-9
              for a in range(len(peaks[i])) for b in range(len(peaks[j]))]
    if not combos:
        return None
    i, j, qi, qj = np.array(combos).T
    wi, wj = where[i, qi], where[j, qj]
    a_all = (wi - wj) / (p[i] - p[j])
    ratio = a_all / nominal
    ok = (np.abs(np.abs(ratio) - 1) <= 0.05) & (np.abs(np.angle(ratio)) <= 0.105)
    if not ok.any():
        return None
    a_ok, b_ok = a_all[ok], (wi - a_all * p[i])[ok]
    pred = a_ok[:, None] * p[None, :] + b_ok[:, None]  # (candidates, marks)
    # each candidate's score: the sum over the marks of their best peak within tol of it
    near = real[None] & (np.abs(where[None] - pred[:, :, None]) < tol)
    total = np.where(near, score[None], 0.0).max(axis=2).sum(axis=1)
    c = int(np.argmax(total))  # the first of the best
    a, b = complex(a_ok[c]), complex(b_ok[c])
    for _ in range(2):  # least squares on the agreeing peaks, then choose again
        chosen = _choose(p, peaks, a, b, tol)
        idx = [k for k in range(n) if chosen[k] is not None]
        if len(idx) < 2:
            break
        w = np.array([complex(peaks[k][chosen[k]].u, peaks[k][chosen[k]].v)  # type: ignore[index]
                      for k in idx])
        a, b = _similarity(p[idx], w)
    return a, b, _choose(p, peaks, a, b, tol)


def _choose(p: np.ndarray, peaks: list[list[Peak]], a: complex, b: complex,
            tol: float) -> list[int | None]:
    out: list[int | None] = []
    for k in range(len(p)):
        pred = a * p[k] + b
        near = [(q.score, i) for i, q in enumerate(peaks[k]) if abs(complex(q.u, q.v) - pred) < tol]
        out.append(max(near)[1] if near else None)
    return out


__all__ = ["TYPES", "Config", "Peak", "choose_config", "mark_peaks", "robust_similarity",
           "level_of"]
