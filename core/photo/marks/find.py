"""Every fiducial mark of a plate found on its scan, with a verdict on each (§12).

From the calibrated layout (x_F, z_F), the nominal pitch and the scan's size (the principal point
near its centre) every mark is predicted; the coarse search (search.py) finds the plate's shape,
size and polarity and a similarity that predicts each mark to a few px; each is then located to
sub-pixel (locate.py) and judged: *not found* when nothing mark-like is there (too faint, flat,
covered, cut off by the scan's edge, or another shape than the plate's), *rejected* when its
position contradicts the others by more than 3σ (a leave-one-out affine fit of the rest, σ the
mark's own and the fit's robust scatter, χ² with 2 degrees of freedom). Never invented: a mark
without its own evidence has no position.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from core.base.errors import PhotoTheoError
from core.base.messages import Msg, msg, term
from core.photo.interior import Fiducial
from core.photo.marks.locate import MIN_SIGNAL, Located, Pixels, corner_fit, symmetric_centre
from core.photo.marks.search import TYPES, Config, Peak, choose_config, level_of, mark_peaks
from core.photo.marks.shapes import SYMMETRIC

FOUND, NOT_FOUND, REJECTED = "found", "not found", "rejected"
HALVES_MM = tuple(0.2 * 2 ** (k / 2) for k in range(7))  # halves 0.2 … 1.6 mm, steps of √2
MIN_CONSENSUS = 0.35  # median best correlation of a plate's marks below which it has none
MIN_PEAK = 0.3  # a mark's own correlation with the plate's template
MIN_SCORE = 0.8  # its symmetry (or its model's correlation) after the sub-pixel fit
CHI2_2_3SIGMA = 11.83  # χ²(2) at the probability of 3σ (99.73 %)
SHIFT_PX = 300.0  # how far the plate may lie from the scan's centre, besides its turn
MAX_SIGMA = 0.2  # px: a mark located worse than this is a smudge, not a mark
FLOOR_PX = 0.1  # the scatter a fit of the marks may have even when each is exact


class MarksError(PhotoTheoError, ValueError):
    """A plate whose marks cannot be looked for (no pitch, a layout that does not fit the scan)."""


@dataclass
class MarkResult:
    name: str
    status: str
    message: Msg | str
    u: float | None = None
    v: float | None = None
    sigma_u: float | None = None
    sigma_v: float | None = None
    score: float = 0.0

    @property
    def found(self) -> bool:
        return self.status == FOUND


@dataclass
class PlateMarks:
    """The marks of one plate: the shape found (``config``) and one result per calibrated mark,
    in the layout's order; ``fiducials`` the layout with the found marks' (u, v) filled."""

    marks: list[MarkResult]
    config: Config | None
    consensus: float
    layout: list[Fiducial] = field(default_factory=list)

    @property
    def all_found(self) -> bool:
        return all(m.found for m in self.marks)

    @property
    def fiducials(self) -> list[Fiducial]:
        by = {m.name: m for m in self.marks}
        return [Fiducial(f.name, f.x_mm, f.z_mm, by[f.name].u, by[f.name].v)
                if by[f.name].found else Fiducial(f.name, f.x_mm, f.z_mm) for f in self.layout]


def check_scale(layout: np.ndarray, pitch: float, width: int, height: int) -> None:
    """The layout at the pitch must fit the scan, and fill a fair part of it (else the pitch or
    the scan is not what the book says: a scan reduced 2×, a pitch in the wrong unit)."""
    span = np.ptp(layout, axis=0) / pitch
    ratio = max(span[0] / width, span[1] / height)
    if ratio > 1.05 or ratio < 0.5:
        raise MarksError(msg("marks.scale", span_u=span[0], span_v=span[1], width=width,
                             height=height, pitch=pitch, ratio=ratio))


def find_marks(image: Pixels, layout: Sequence[Fiducial], pitch: float, *,
               kind: str | None = None,
               size_mm: float | None = None, search_px: float | None = None) -> PlateMarks:
    """The marks of ``layout`` on ``image`` (array-like (h, w) or (h, w, 3), read by windows).

    ``kind`` (cross, dot, ring, corner) and ``size_mm`` (the mark's full size) are hints; without
    them every shape and size is tried. ``search_px``: how far (px) the plate may lie off the
    scan's centre (default SHIFT_PX); a turn of 3° of the layout's farthest mark is searched
    besides. ``MarksError`` for one that is not positive or is wider than the scan."""
    if not layout:
        raise MarksError(msg("marks.no_layout"))
    if kind is not None and kind not in TYPES:
        raise MarksError(msg("marks.kind", kind=kind, choices=", ".join(TYPES)))
    h, w = image.shape[:2]
    xz = np.array([[f.x_mm, f.z_mm] for f in layout], float)
    check_scale(xz, pitch, w, h)
    centre = complex((w - 1) / 2, (h - 1) / 2)
    nominal = complex(1 / pitch, 0)
    p = xz[:, 0] - 1j * xz[:, 1]
    pred = nominal * p + centre
    reach = float(np.abs(p).max()) / pitch
    shift = SHIFT_PX if search_px is None else float(search_px)
    if not (0 < shift <= max(w, h) and math.isfinite(shift)):
        raise MarksError(msg("marks.search_px", value=shift, width=w, height=h))
    radius = math.radians(3.0) * reach + shift
    kinds = [kind] if kind else list(TYPES)
    halves = [size_mm / 2 / pitch] if size_mm else [hm / pitch for hm in HALVES_MM]
    predicted = np.column_stack([pred.real, pred.imag])
    config, peaks, consensus, fit = choose_config(image, predicted, xz, nominal, radius,
                                                  _tolerance, kinds, halves)
    results: list[MarkResult | None] = [None] * len(layout)
    if consensus < MIN_CONSENSUS:
        why = msg("marks.none_on_scan", score=consensus)
        return PlateMarks([MarkResult(f.name, NOT_FOUND, why) for f in layout], None, consensus,
                          list(layout))
    tol = _tolerance(config.half)
    a, b, chosen = fit if fit is not None else (nominal, centre, [None] * len(layout))
    where = a * p + b
    for i, f in enumerate(layout):
        pu, pv = where[i].real, where[i].imag
        peak = peaks[i][chosen[i]] if chosen[i] is not None else None  # type: ignore[index]
        if peak is None and fit is not None:  # look again close to where the others put it
            again = mark_peaks(image, pu, pv, 2 * tol + 2 * config.half, config.kind,
                               config.half, 1)
            near = [q for q in again[config.polarity] if abs(complex(q.u - pu, q.v - pv)) < tol]
            peak = near[0] if near else None
        results[i] = _judge(image, f.name, config, peak, pu, pv, tol, w, h)
        # a mark much less like the plate's template than the others may be another shape:
        # the symmetric centre alone would locate a dot on a plate of crosses just as well
        doubt = peak is None or peak.score < consensus - 0.15
        if doubt or not results[i].found:  # type: ignore[union-attr]
            # every shape, hinted or not: a hint says what the plate's marks are, not that a
            # mark of another shape cannot be there
            other = _other_shape(image, config, pu, pv, tol, TYPES)
            if other:
                results[i] = MarkResult(f.name, NOT_FOUND, msg(
                    "marks.other_shape", shape=term("mark", other),
                    plate=term("mark", config.kind)))
    marks = [r for r in results if r is not None]
    _agree(marks, xz, max(3.0, 2e-3 * reach))
    _reject(marks, xz)
    _widen(marks, xz)
    return PlateMarks(marks, config, consensus, list(layout))


def _tolerance(half: float) -> float:
    """How far (px) a coarse peak may be from where the similarity puts it."""
    return max(6.0 * level_of(half), 0.5 * half, 8.0)


def _judge(image: Pixels, name: str, config: Config, peak: Peak | None, pu: float, pv: float,
           tol: float, w: int, h: int) -> MarkResult:
    r_need = 1.5 * config.half + 4
    if not (r_need <= pu < w - r_need and r_need <= pv < h - r_need):
        inside = 0 <= pu < w and 0 <= pv < h
        return MarkResult(name, NOT_FOUND, msg("marks.edge" if inside else "marks.outside",
                                               u=pu, v=pv))
    if peak is None or peak.score < MIN_PEAK:
        return MarkResult(name, NOT_FOUND, msg("marks.nothing", u=pu, v=pv,
                                               score=0.0 if peak is None else peak.score))
    got: Located | None
    if not SYMMETRIC[config.kind]:
        got = corner_fit(image, peak.u, peak.v, config.half, config.width, peak.quadrant)
    else:
        got = symmetric_centre(image, peak.u, peak.v, r_need,
                               max_shift=max(3.0, 1.5 * max(1, int(config.half // 8))))
    if got is None:
        return MarkResult(name, NOT_FOUND, msg("marks.no_fit", u=peak.u, v=peak.v))
    if got.score < MIN_SCORE or got.signal < MIN_SIGNAL or max(got.sigma_u,
                                                               got.sigma_v) > MAX_SIGMA:
        return MarkResult(name, NOT_FOUND, msg("marks.faint", score=got.score,
                                               signal=got.signal,
                                               sigma=max(got.sigma_u, got.sigma_v)),
                          score=got.score)
    if abs(complex(got.u - pu, got.v - pv)) > tol:
        return MarkResult(name, NOT_FOUND, msg("marks.elsewhere", d=abs(complex(got.u - pu,
                                                                             got.v - pv))))
    return MarkResult(name, FOUND, msg("marks.found", score=got.score), got.u, got.v,
                      got.sigma_u, got.sigma_v, got.score)


def _other_shape(image: Pixels, config: Config, pu: float, pv: float, tol: float,
                 kinds: Sequence[str]) -> str | None:
    """Another shape that is clearly there where the plate's one is not (two shapes on a
    plate: the user is told, never given the wrong point)."""
    if len(kinds) < 2:
        return None
    reach = tol + 2 * config.half  # the window must hold a whole template around the place
    here = mark_peaks(image, pu, pv, reach, config.kind, config.half, 1)[config.polarity]
    mine = here[0].score if here else 0.0
    best, which = mine, None
    for k in kinds:
        if k == config.kind:
            continue
        got = mark_peaks(image, pu, pv, reach, k, config.half, 1)[config.polarity]
        if got and got[0].score > max(best + 0.15, MIN_CONSENSUS + 0.2):
            best, which = got[0].score, k
    return which


def _agree(marks: list[MarkResult], xz: np.ndarray, tol: float) -> None:
    """Keep the found marks that one similarity puts within ``tol`` px (the most of them, by
    trying every pair): a few px for real marks, whose film and scanner differ from a
    similarity by parts per thousand; patches or stains that only resemble marks do not agree
    to that. Fewer than three that agree are none (a pair alone fixes the similarity)."""
    idx = [k for k, m in enumerate(marks) if m.found]
    if len(idx) < 2:
        return
    p = xz[idx, 0] - 1j * xz[idx, 1]
    w = np.array([complex(marks[k].u, marks[k].v) for k in idx])  # type: ignore[arg-type]
    best: tuple[int, float, np.ndarray] | None = None
    for i in range(len(idx)):
        for j in range(i + 1, len(idx)):
            if abs(p[i] - p[j]) < 1e-9:
                continue
            a = (w[i] - w[j]) / (p[i] - p[j])
            d = np.abs(w - (a * p + w[i] - a * p[i]))
            key = (int((d < tol).sum()), -float(np.median(d)), d)
            if best is None or key[:2] > best[:2]:
                best = key
    if best is None:
        return
    need = min(3, len(marks))
    for j, k in enumerate(idx):
        if best[0] < need or best[2][j] >= tol:
            marks[k] = MarkResult(marks[k].name, NOT_FOUND,
                                  msg("marks.disagree", d=float(best[2][j]), n=best[0]),
                                  score=marks[k].score)


def _leave_one_out(xz: np.ndarray, uv: np.ndarray, i: int) -> tuple[np.ndarray, float] | None:
    """(u, v) of mark i less the affine map (x, z) → (u, v) fitted to the others, and their own
    scatter about it (px per coordinate, from their residuals and its redundancy; 0 for three,
    which the affine fits exactly); None below three others. Not a similarity: film shrinks
    differently in x and z, 300 ppm is 0.2 px at 600 px from the centre."""
    rest = [k for k in range(len(xz)) if k != i]
    if len(rest) < 3:
        return None
    a = np.column_stack([xz[rest], np.ones(len(rest))])
    coef, *_ = np.linalg.lstsq(a, uv[rest], rcond=None)
    own = uv[rest] - a @ coef
    dof = 2 * len(rest) - 6
    scatter = math.sqrt(float((own ** 2).sum()) / dof) if dof > 0 else 0.0
    return uv[i] - np.array([*xz[i], 1.0]) @ coef, scatter


def _reject(marks: list[MarkResult], xz: np.ndarray) -> None:
    """Reject, one at a time and worst first, the found marks that contradict the rest: a
    mark's leave-one-out residual against its σ and the others' scatter (at least FLOOR_PX)."""
    while True:
        idx = [k for k, m in enumerate(marks) if m.found]
        if len(idx) < 4:
            return
        uv = np.array([[marks[k].u, marks[k].v] for k in idx], float)
        loo = [_leave_one_out(xz[idx], uv, j) for j in range(len(idx))]
        if any(r is None for r in loo):
            return
        chi = []
        for j, k in enumerate(idx):
            r, scatter = loo[j]  # type: ignore[misc]
            m = marks[k]
            s2 = max(scatter, FLOOR_PX) ** 2
            chi.append(r[0] ** 2 / ((m.sigma_u or 0.0) ** 2 + s2)
                       + r[1] ** 2 / ((m.sigma_v or 0.0) ** 2 + s2))
        worst = int(np.argmax(chi))
        if chi[worst] <= CHI2_2_3SIGMA:
            return
        if len(idx) == 4:
            # four marks and an affine leave one misclosure: every leave-one-out residual is
            # the same misfit seen from another mark, so χ² cannot say which is wrong; the one
            # least like a whole mark (a label over its edge) is the suspect
            failing = [j for j in range(4) if chi[j] > CHI2_2_3SIGMA]
            worst = min(failing, key=lambda j: marks[idx[j]].score)
        m = marks[idx[worst]]
        d = float(np.hypot(*loo[worst][0]))  # type: ignore[index]
        marks[idx[worst]] = MarkResult(m.name, REJECTED, msg(
            "marks.rejected", d=d, chi=math.sqrt(chi[worst])), score=m.score)


def _widen(marks: list[MarkResult], xz: np.ndarray) -> None:
    """Add to every found mark's σ the error its noise does not explain: the marks' scatter
    about the affine map (x, z) → (u, v) fitted to them, less what their own σ accounts for.
    A mark's fit sees its noise; it cannot see a mark drawn or etched a little off its point,
    a line a little thicker on one side, or the pixels' aliasing: on a noise-free scan that is
    all the error there is, and σ from the noise alone was 10–35× too small. Below five
    found marks the affine leaves too few degrees of freedom (≤ 2) to say: σ is left as is."""
    idx = [k for k, m in enumerate(marks) if m.found]
    if len(idx) < 5:
        return
    a = np.column_stack([xz[idx], np.ones(len(idx))])
    uv = np.array([[marks[k].u, marks[k].v] for k in idx], float)
    coef, *_ = np.linalg.lstsq(a, uv, rcond=None)
    res = uv - a @ coef
    lev = np.einsum("ij,jk,ik->i", a, np.linalg.pinv(a.T @ a), a)  # the fit's leverage
    own = np.array([[marks[k].sigma_u or 0.0, marks[k].sigma_v or 0.0] for k in idx]) ** 2
    dof = 2 * len(idx) - 6
    # E Σ v² = Σ (1 − h)·(σ² + σ_model²) per coordinate: σ_model² is what is left over
    extra = max(0.0, float((res ** 2).sum() - ((1 - lev)[:, None] * own).sum()) / dof)
    for k, (su, sv) in zip(idx, own, strict=True):
        m = marks[k]
        m.sigma_u, m.sigma_v = math.sqrt(su + extra), math.sqrt(sv + extra)
