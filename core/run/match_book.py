"""§13 for a field book: every point measured on one scanned plate and not on the other, found
on the other — or told why not.

``match_book(fb, images)`` orients both images (§7), intersects what can be (§10, for the depths
the scene allows), and for each such point searches the other plate along the epipolar line
(both stations known) or, for a control point with λ, β at the target station, in its
predicted 3σ ellipse (§9). ``fill(fb, matches)`` writes the matched u, v into empty cells only.
The scans are given as grey arrays: reading them is the application's (``app.scan``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from core.base.errors import PhotoTheoError
from core.base.messages import Msg, msg
from core.base.vocab import STATIONS, other
from core.base.vocab import is_blank as _blank
from core.book.fieldbook import FieldBook, Observations
from core.book.plate import fit_or_problem
from core.photo.interior import InteriorError
from core.photo.match_point import AMBIGUOUS, MATCHED, NOT_FOUND, PointMatch, match_point
from core.photo.matching import noise_sigma
from core.photo.predict import angles_rad, predict_image
from core.solve.epipolar import Line, View, depth_range, ellipse_pixels, epipolar, local_affine

if TYPE_CHECKING:
    from core.book.book_points import Prepared
    from core.book.stations import Stations
    from core.solve.objects import ObjectResult
    from core.solve.solver import Solution

BAND_MIN_PX = 1.5  # the epipolar band's half-width at least, for a line known exactly
DUPLICATE_PX = 1.5  # two points found this close on one plate: the same place


class MatchError(PhotoTheoError):
    """A book that cannot be matched at all (no scan, no interior orientation, not oriented)."""


@dataclass
class Match:
    """One point of §13's ``matches``: a position only when ``status`` is ``matched``."""

    point: str
    src: str
    dst: str
    status: str
    message: Msg
    u: float = math.nan
    v: float = math.nan
    sigma_u: float = math.nan
    sigma_v: float = math.nan
    score: float = math.nan
    epipolar_px: float = math.nan
    search: str = ""  # "epipolar" or "ellipse"
    detail: PointMatch | None = field(default=None, repr=False)


def _num(v: float) -> float | None:
    return float(v) if v is not None and math.isfinite(v) else None


def to_dict(m: Match) -> dict:
    """One match as §13's JSON object (keys may be added, never renamed)."""
    ok = m.status == MATCHED
    return {"point": m.point, "from": str(m.src), "to": str(m.dst),
            "u": _num(m.u) if ok else None, "v": _num(m.v) if ok else None,
            "sigma_u_px": _num(m.sigma_u) if ok else None,
            "sigma_v_px": _num(m.sigma_v) if ok else None,
            "score": _num(m.score), "status": m.status,
            "epipolar_px": _num(m.epipolar_px) if ok else None,
            "search": m.search or None, "message": str(m.message)}


def _measured(obs: Observations | None) -> dict[str, int]:
    if obs is None:
        return {}
    return {str(p): i for i, (p, m) in enumerate(zip(obs.point, obs.measured, strict=True))
            if m}


def pending(obs: dict[str, Observations], src: str) -> list[str]:
    """Points measured on plate ``src`` and not on the other, in the book's order."""
    dst = other(src)
    there = _measured(obs.get(dst))
    return [p for p in _measured(obs.get(src)) if p not in there]


def _view(fb: FieldBook, sol: Solution, obs: dict[str, Observations], st: str,
          stations: Stations | None) -> View:
    r = sol.images.get(st)
    if r is None or not r.success:
        why = r.message if r is not None else msg("match.no_points", station=st)
        raise MatchError(msg("match.not_oriented", station=st, why=why))
    interior = obs[st].interior if st in obs else None
    if interior is None:
        interior, _ = fit_or_problem(fb.plates.get(st))
    if interior is None:
        raise MatchError(msg("match.no_interior", station=st))
    pos = stations[st] if stations is not None else np.zeros(3)
    return View(pos, angles_rad(r, sol.base_azimuth), r.f, interior,
                np.nan_to_num(r.cov if r.cov is not None else np.zeros((3, 3))))


def _epipolar_candidates(line: Line, band: float, shape: tuple[int, ...]
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Integer pixels of the plate within ``band`` px of the line."""
    r = int(math.ceil(band))
    h, w = shape
    base = np.round(line.vertices).astype(np.int64)
    inside = ((base[:, 0] > -r) & (base[:, 1] > -r) & (base[:, 0] < w + r)
              & (base[:, 1] < h + r))
    base = base[inside]
    if not len(base):
        return np.zeros(0, int), np.zeros(0, int)
    du, dv = np.meshgrid(np.arange(-r, r + 1), np.arange(-r, r + 1))
    cu = (base[:, 0:1] + du.ravel()[None]).ravel()
    cv = (base[:, 1:2] + dv.ravel()[None]).ravel()
    ok = (cu >= 0) & (cv >= 0) & (cu < w) & (cv < h)
    key = np.unique(cv[ok] * w + cu[ok])
    cu, cv = key % w, key // w
    keep = line.distance(cu, cv) <= band
    return cu[keep], cv[keep]


def _message(m: Match, d: PointMatch, other: str = "") -> Msg:
    args = {"point": m.point, "to": m.dst, "src": m.src}
    why = d.why
    if why == "matched":
        return msg("match.matched", su=m.sigma_u, sv=m.sigma_v, score=m.score, **args)
    if why == "ambiguous":
        return msg("match.ambiguous", score=d.score, second=d.second, u2=d.second_uv[0],
                   v2=d.second_uv[1], **args)
    if why == "duplicate":
        return msg("match.duplicate", other=other, **args)
    if why == "featureless":
        return msg("match.featureless", contrast=d.extra["contrast"], noise=d.extra["noise"],
                   **args)
    if why == "weak":
        return msg("match.weak", sigma=d.extra["sigma"], **args)
    if why == "low":
        return msg("match.low", score=d.score, **args)
    if why == "part_featureless":
        return msg("match.part_featureless", share=d.extra["share"], **args)
    if why == "inconsistent":
        return msg("match.inconsistent", back=d.extra["round_trip"], **args)
    if why in ("outside", "outside_source", "not_converged", "left_region", "no_region"):
        return msg(f"match.{why}", **args)
    return msg("match.not_converged", **args)


def match_book(fb: FieldBook, images: dict[str, np.ndarray], to: str | None = None,
               source: str = "", only: Collection[str] | None = None,
               progress: Callable[[int, int], None] | None = None) -> list[Match]:
    """Find every point measured on one plate only on the other.

    Parameters
    ----------
    fb : FieldBook
        The book (its rows with problems make it a ``FieldBookError``, as for ``solve``).
    images : dict
        Station → its scan as a 2-D grey array (only the plates ``fb`` needs).
    to : {"L", "R"}, optional
        Only the points still missing on this plate.
    source : str
        The book's file, for messages.
    only : collection of str, optional
        Only these points (the others still pending are left alone).
    progress : callable, optional
        ``progress(done, total)`` after each point (a window's progress bar).

    Returns
    -------
    list of Match
        One per point, in the book's order (L's points first); raises ``MatchError`` for a
        plate without a scan, an interior orientation or an orientation.
    """
    from core.book.book_points import prepare
    from core.solve.objects import object_points
    from core.solve.solver import solve

    obs = fb.checked_observations(source)
    pairs = [(s, other(s)) for s in STATIONS if to is None or to != s]
    work = [(s, t, [p for p in pending(obs, s) if only is None or p in only]) for s, t in pairs]
    work = [(s, t, pts) for s, t, pts in work if pts]
    if not work:
        return []
    sol = solve(obs, fb.settings)
    prep = prepare(fb)
    stations = prep.stations
    objects = object_points(fb, sol, obs, prep) if stations is not None else None
    out: list[Match] = []
    total = sum(len(pts) for _, _, pts in work)
    for s, t, pts in work:
        for st in (s, t):
            if st not in images:
                raise MatchError(msg("match.no_scan", station=st))
        src, dst = _view(fb, sol, obs, s, stations), _view(fb, sol, obs, t, stations)
        depths = _depths(prep, objects, src)
        o_s, o_t = obs[s], obs.get(t)
        pair = _Pair(s, t, images[s], images[t], src, dst, stations, depths,
                     noise_sigma(images[s]), sol, o_t)
        row_t = {str(p): i for i, p in enumerate(o_t.point)} if o_t is not None else {}
        at = {str(p): i for i, p in enumerate(o_s.point)}
        for name in pts:
            i = at[name]
            u, v = float(o_s.u[i]), float(o_s.v[i])
            if not (math.isfinite(u) and math.isfinite(v)):
                pu, pv = src.interior.to_px(o_s.x[i], o_s.z[i])
                u, v = float(pu), float(pv)
            out.append(_one(pair, name, u, v, row_t.get(name)))
            if progress is not None:
                progress(len(out), total)
    _duplicates(out)
    return out


@dataclass
class _Pair:
    """What matching from plate ``s`` to plate ``t`` needs, once for all its points."""

    s: str
    t: str
    source: np.ndarray
    target: np.ndarray
    src: View
    dst: View
    stations: Stations | None
    depths: tuple[float, float] | None
    noise: float
    sol: Solution
    o_t: Observations | None


def _depths(prep: Prepared, objects: ObjectResult | None, src: View
            ) -> tuple[float, float] | None:
    """The horizontal distances from ``src``'s station the scene allows (None: no stations)."""
    if prep.stations is None:
        return None
    known = [np.asarray(p, float) for p in prep.coords.values()]
    if objects is not None:
        p = objects.points
        known += list(np.column_stack([p.E, p.N, p.H])[p.ok].astype(float))
    dist = [math.hypot(*(p - src.station)[:2]) for p in known]
    return depth_range(np.array(dist), prep.stations.base)


class Epipolar:
    """Epipolar lines of one book and its solution, for a window that draws the line of every
    selected point: the views and the depths are worked out once (None where they cannot be).

    Parameters
    ----------
    fb : FieldBook
        The book (its valid rows are used).
    sol : Solution
        Its solution (``solve_fieldbook``), with ``objects`` for the depths.
    """

    def __init__(self, fb: FieldBook, sol: Solution) -> None:
        from core.book.book_points import prepare

        obs, _ = fb.observations()
        prep = prepare(fb)
        self.stations = prep.stations
        self.views: dict[str, View] = {}
        self.depths: dict[str, tuple[float, float] | None] = {}
        for st in STATIONS:
            try:
                self.views[st] = _view(fb, sol, obs, st, prep.stations)
            except (MatchError, InteriorError):
                continue
            self.depths[st] = _depths(prep, sol.objects, self.views[st])

    def line(self, station: str, u: float, v: float) -> np.ndarray | None:
        """The line (n, 2) px on the other plate of pixel (u, v) of plate ``station``; None
        without both orientations, both interior orientations or the stations."""
        dst = other(station)
        depths = self.depths.get(station)
        if self.stations is None or depths is None or dst not in self.views:
            return None
        line = epipolar(self.views[station], self.views[dst], self.stations, u, v, depths)
        return None if line is None else line.vertices


def epipolar_of(fb: FieldBook, sol: Solution, station: str, u: float, v: float
                ) -> np.ndarray | None:
    """``Epipolar(fb, sol).line(station, u, v)``: the epipolar line (n, 2) px on the other
    plate of pixel (u, v) of plate ``station``, between the depths the scene allows, or None."""
    return Epipolar(fb, sol).line(station, u, v)


def _one(pair: _Pair, name: str, u: float, v: float, j: int | None) -> Match:
    """One point (u, v) of plate s; ``j`` its row among t's observations (λ, β), if any."""
    s, t, src, dst, stations, depths = pair.s, pair.t, pair.src, pair.dst, pair.stations, \
        pair.depths
    o_t, sol = pair.o_t, pair.sol
    line = None
    if stations is not None and depths is not None:
        line = epipolar(src, dst, stations, u, v, depths)
    lam = float(o_t.lam[j]) if j is not None and o_t is not None else math.nan
    beta = float(o_t.beta[j]) if j is not None and o_t is not None else math.nan
    shape = pair.target.shape
    if math.isfinite(lam) and math.isfinite(beta):  # a control point: its predicted place
        pred = predict_image(sol.images[t], [lam], [beta], base_azimuth=sol.base_azimuth,
                             interior=dst.interior)
        cov = pred.cov_px[0] if pred.cov_px is not None else np.full((2, 2), np.nan)
        u0 = float(pred.u0[0]) if pred.u0 is not None else math.nan
        v0 = float(pred.v0[0]) if pred.v0 is not None else math.nan
        search = "ellipse"
        if not (math.isfinite(u0) and math.isfinite(v0)):
            cu = cv = np.zeros(0, int)
        else:
            cu, cv = ellipse_pixels(u0, v0, cov)
            cu, cv = cu.astype(int), cv.astype(int)
            keep = (cu >= 0) & (cv >= 0) & (cu < shape[1]) & (cv < shape[0])
            cu, cv = cu[keep], cv[keep]
        region = set(zip(cu.tolist(), cv.tolist(), strict=True))

        def accept(uu: float, vv: float) -> bool:
            return (int(round(uu)), int(round(vv))) in region
        a0 = local_affine(src, dst, stations, u, v, float(line.depths[len(line.depths) // 2])
                          if line is not None else None)
    elif line is not None:
        search = "epipolar"
        band = max(BAND_MIN_PX, 3.0 * line.sigma_px + 1.0)
        cu, cv = _epipolar_candidates(line, band, shape)

        def accept(uu: float, vv: float) -> bool:
            return bool(line.distance(np.array([uu]), np.array([vv]))[0] <= band + 1.0)
        a0 = local_affine(src, dst, stations, u, v, float(np.median(line.depths)))
    else:
        d = PointMatch(NOT_FOUND, "no_region")
        m = Match(name, s, t, NOT_FOUND, msg("match.no_region", point=name, to=t, src=s))
        m.detail = d
        return m
    along = None
    if line is not None and len(line.vertices) > 1:
        e = line.vertices[-1] - line.vertices[0]
        along = e / np.hypot(*e) if np.hypot(*e) > 0 else None
    d = match_point(pair.source, pair.target, u, v, cu, cv, a0, pair.noise, accept, along)
    m = Match(name, s, t, d.status, msg("match.not_converged", point=name, to=t, src=s),
              d.u, d.v, d.sigma_u, d.sigma_v, d.score, search=search, detail=d)
    if line is not None and math.isfinite(d.u):
        m.epipolar_px = float(line.distance(np.array([d.u]), np.array([d.v]))[0])
    m.message = _message(m, d)
    return m


def _duplicates(matches: list[Match]) -> None:
    """Two points found at one place of a plate: neither is trusted."""
    found = [m for m in matches if m.status == MATCHED]
    for i, a in enumerate(found):
        for b in found[i + 1:]:
            if a.dst == b.dst and math.hypot(a.u - b.u, a.v - b.v) < DUPLICATE_PX:
                for x, y in ((a, b), (b, a)):
                    x.status = AMBIGUOUS
                    if x.detail is not None:
                        x.detail.why = "duplicate"
                    x.message = msg("match.duplicate", point=x.point, to=x.dst, src=x.src,
                                    other=y.point)


def fill(fb: FieldBook, matches: list[Match]) -> tuple[FieldBook, int]:
    """A copy of ``fb`` with the u, v of the matched points written into their empty cells
    (a new row where the target table has none); a cell with anything typed stays as it is.
    Returns the copy and how many points it filled."""
    out = fb.copy()
    n = 0
    for m in matches:
        if m.status != MATCHED:
            continue
        t = out.stations.get(m.dst)
        if t is None:
            continue
        names = [str(p).strip() for p in t.cells("point")]
        cells = {"u": f"{m.u:.3f}", "v": f"{m.v:.3f}"}
        if m.point in names:
            i = names.index(m.point)
            if all(_blank(t.get(i, c)) for c in ("x", "z", "u", "v")):
                t.set(i, "u", cells["u"])
                t.set(i, "v", cells["v"])
                n += 1
        else:
            t.append({"point": m.point, **cells})
            n += 1
    return out, n
