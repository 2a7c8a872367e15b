"""Object points of a field book: control directions from coordinates, and the intersection of
every point on both oriented images with its precision (§10).

What a book gives before anything is solved (stations, λ, β from coordinates, new points) is
``core.book.book_points``; ``object_points(fb, solution, observations)`` intersects.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from core.base.messages import msg
from core.base.vocab import RHO, STATIONS, Frame, Model
from core.book.book_points import Prepared, new_point_xz, prepare
from core.book.rows import BookRows
from core.book.stations import Stations
from core.photo import intersect as ix
from core.photo.geometry import rotation
from core.photo.interior import InteriorError
from core.solve.object_points import NUMBERS, ObjectPoints, PointKind, PointStatus

if TYPE_CHECKING:
    from core.book.fieldbook import FieldBook, Observations
    from core.solve.solver import ImageResult, Solution

#: point → (x, z, λ, β) on one image (mm, degrees; λ, β NaN for a new point)
Seen = dict[str, tuple[float, float, float, float]]

STATUS = {ix.OK: PointStatus.OK, ix.NOT_CONVERGED: PointStatus.NOT_CONVERGED,
          ix.BEHIND: PointStatus.BEHIND, ix.PARALLEL: PointStatus.PARALLEL,
          ix.NOT_FINITE: PointStatus.NOT_FINITE}


@dataclass
class ObjectResult:
    """The stations and one row per point seen on both images (``points``, an
    ``ObjectPoints``; ``points.to_frame()`` is its DataFrame)."""

    stations: Stations
    points: ObjectPoints
    message: str = ""
    computed: dict = field(default_factory=dict)  # Prepared.computed: λ, β from coordinates
    new_rows: dict = field(default_factory=dict)  # Prepared.new_rows: x, z only, intersected


def _angles(result: ImageResult, frame: str, base_azimuth: float) -> np.ndarray:
    """α, ω, κ (radians) of an image in the object frame (base-frame α turned back): (3,)."""
    alpha = result.alpha_deg + ((base_azimuth - 90.0) if frame == Frame.BASE else 0.0)
    return np.radians([alpha, result.omega_deg, result.kappa_deg])


def _theta_cov(result: ImageResult) -> np.ndarray:
    """σ0²Q of α, ω, κ (rad²) from the solution's σ and correlations; fixed angles count 0."""
    names = ("alpha", "omega", "kappa")
    free = [i for i, n in enumerate(names) if result.sigma_arcsec.get(n) is not None]
    cov = np.zeros((3, 3))
    if free:
        s = np.array([result.sigma_arcsec[names[i]] for i in free], dtype=float) / RHO
        corr = np.asarray(result.corr, dtype=float)
        if corr.shape != (len(free), len(free)):
            corr = np.eye(len(free))
        cov[np.ix_(free, free)] = s[:, None] * s[None, :] * corr
    return cov


def _image_points(table: BookRows | None, obs: Observations | None,
                  new_rows: Iterable[int]) -> Seen:
    """point → (x, z, λ, β) on one image: the valid rows of the solution and the new points
    (rows ``new_rows`` of the station's ``table``, None when the book has none)."""
    out = {}
    if obs is not None:
        measured = getattr(obs, "measured", None)  # §9: unmeasured rows have no x, z
        if measured is None:
            measured = np.ones(len(obs.point), bool)
        for name, x, z, lam, beta, m in zip(obs.point, obs.x, obs.z, obs.lam, obs.beta,
                                            measured, strict=True):
            if m:
                out[str(name)] = (x, z, lam, beta)
    interior = getattr(obs, "interior", None)
    if table is None:
        return out
    for i in sorted(new_rows):
        try:
            x, z = new_point_xz(table, i, interior)
        except (ValueError, InteriorError):
            continue  # the row's problem is already in the solution's skipped list
        out.setdefault(str(table.get(i, "point")).strip(), (x, z, math.nan, math.nan))
    return out


def object_points(fb: FieldBook, solution: Solution,
                  observations: dict[str, Observations] | None = None,
                  prep: Prepared | None = None,
                  cov_theta: np.ndarray | None = None) -> ObjectResult | None:
    """Intersect every point on both images; None when the book does not give both stations.

    ``cov_theta`` (6, 6): the covariance of α, ω, κ of L then R (rad²); by default from the
    solution's σ and correlations."""
    objects = getattr(fb, "objects", None)
    if prep is None and (objects is None or not objects.keys):
        return None  # no station keys, no stations: spare the orientation-only book a pass
    prep = prep or prepare(fb)
    if prep.stations is None:
        return None
    if observations is None:
        observations, _ = fb.observations()
    seen = {st: _image_points(prep.tables.get(st), observations.get(st),
                              prep.new_rows.get(st, ())) for st in STATIONS}
    names = [p for p in seen["L"] if p in seen["R"]]
    n = len(names)
    cols = {c: np.full(n, np.nan) for c in NUMBERS}
    has_dir = {st: np.array([math.isfinite(seen[st][p][2]) for p in names], bool)
               for st in STATIONS}
    kind = np.array([PointKind.CONTROL if (has_dir["L"][i] or has_dir["R"][i]
                                           or names[i] in prep.coords) else PointKind.NEW
                     for i in range(n)], dtype=object)
    status, message = np.full(n, "", dtype=object), np.full(n, "", dtype=object)
    for st in STATIONS:  # the control directions, object frame (degrees), for the plan view
        cols[f"lam_{st}"] = np.array([seen[st][p][2] for p in names], dtype=float)
    bad = [st for st in STATIONS if st not in solution.images
           or not solution.images[st].success]
    st_ = prep.stations
    if bad:
        said = msg("objects.not_oriented", station=bad[0])
        status[:], message[:] = PointStatus.NOT_ORIENTED, said
        points = ObjectPoints(point=np.array(names, dtype=object), kind=kind, status=status,
                              message=message, **cols)
        return ObjectResult(st_, points, said, prep.computed, prep.new_rows)
    img = solution.images
    theta = {st: _angles(img[st], solution.frame, solution.base_azimuth) for st in STATIONS}
    m = {st: rotation(*theta[st]) for st in STATIONS}
    obs = np.array([[*seen["L"][p][:2], *seen["R"][p][:2]] for p in names]).reshape(n, 4)
    res = ix.intersect(st_.L, m["L"], img["L"].f, st_.R, m["R"], img["R"].f, obs)
    ok = res.status == ix.OK
    if cov_theta is None:
        cov_theta = np.zeros((6, 6))
        cov_theta[:3, :3], cov_theta[3:, 3:] = _theta_cov(img["L"]), _theta_cov(img["R"])
        if solution.model == Model.UNIFORM:  # one α for both images: fully correlated
            cov_theta[0, 3] = cov_theta[3, 0] = cov_theta[0, 0]
    p = res.p[ok]
    b = np.zeros((int(ok.sum()), 4, 6))
    b[:, 0:2, 0:3] = ix.image_design(theta["L"], img["L"].f, st_.L, p)
    b[:, 2:4, 3:6] = ix.image_design(theta["R"], img["R"].f, st_.R, p)
    sigma_xz = fb.settings.sigma_xz_um / 1000.0
    s_img, s_tot = ix.covariances(res.a[ok], sigma_xz, b, cov_theta)
    d_l = np.hypot(*(p - st_.L)[:, :2].T)
    d_r = np.hypot(*(p - st_.R)[:, :2].T)
    enh = p.copy()
    enh[:, 2] += (st_.c(d_l) + st_.c(d_r)) / 2.0
    for j, c in enumerate("ENH"):
        cols[c][ok] = enh[:, j]
        cols[f"sigma_{c}"][ok] = np.sqrt(s_tot[:, j, j])
        cols[f"sigma_image_{c}"][ok] = np.sqrt(s_img[:, j, j])
    cols["ellipse_a"][ok], cols["ellipse_b"][ok], cols["ellipse_azimuth_deg"][ok] = \
        ix.ellipse(s_tot)
    for j, c in enumerate(("v_xL_um", "v_zL_um", "v_xR_um", "v_zR_um")):
        cols[c][ok] = res.resid[ok, j] * 1000.0
    cols["gamma_deg"] = res.gamma_deg
    for i in range(n):
        status[i] = STATUS[int(res.status[i])]
        message[i] = _message(names[i], int(res.status[i]), res.gamma_deg[i])
    _theodolite(cols, names, seen, has_dir, st_)
    for i, name in enumerate(names):
        if name in prep.coords and ok[i]:
            cols["known_d_m"][i] = float(np.linalg.norm(prep.coords[name] - [
                cols["E"][i], cols["N"][i], cols["H"][i]]))
    points = ObjectPoints(point=np.array(names, dtype=object), kind=kind, status=status,
                          message=message, **cols)
    return ObjectResult(st_, points, computed=prep.computed, new_rows=prep.new_rows)


def _message(name: str, status: int, gamma: float) -> str:
    if status == ix.OK:
        return ""
    if status == ix.PARALLEL:
        return msg("objects.parallel", point=name, gamma=float(gamma), limit=ix.MIN_ANGLE_DEG)
    if status == ix.BEHIND:
        return msg("objects.behind", point=name)
    if status == ix.NOT_FINITE:
        return msg("objects.not_determined", point=name)
    return msg("objects.not_converged", point=name)


def _theodolite(cols: dict[str, np.ndarray], names: list[str], seen: dict[str, Seen],
                has_dir: dict[str, np.ndarray], st_: Stations) -> None:
    """Planar intersection of λ_L, λ_R; H from β_L, β_R (mean, with c(D)); distance to the
    photogrammetric point."""
    both = has_dir["L"] & has_dir["R"]
    if not both.any():
        return
    idx = np.flatnonzero(both)
    lam_l = np.array([seen["L"][names[i]][2] for i in idx])
    lam_r = np.array([seen["R"][names[i]][2] for i in idx])
    beta_l = np.radians([seen["L"][names[i]][3] for i in idx])
    beta_r = np.radians([seen["R"][names[i]][3] for i in idx])
    en, dl, dr = ix.planar_intersection(st_.L, st_.R, lam_l, lam_r)
    h = ((st_.L[2] + dl * np.tan(beta_l) + st_.c(dl))
         + (st_.R[2] + dr * np.tan(beta_r) + st_.c(dr))) / 2.0
    cols["theo_E"][idx], cols["theo_N"][idx], cols["theo_H"][idx] = en[:, 0], en[:, 1], h
    d = np.sqrt((en[:, 0] - cols["E"][idx]) ** 2 + (en[:, 1] - cols["N"][idx]) ** 2
                + (h - cols["H"][idx]) ** 2)
    cols["theo_d_m"][idx] = d


def _num(v: float | None) -> float | None:
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def to_dict(result: ObjectResult) -> dict:
    """The JSON additions of §10: ``stations`` and ``object_points``."""
    st = result.stations
    out: dict[str, Any] = {"stations": {
        s: {"E": float(st[s][0]), "N": float(st[s][1]), "H": float(st[s][2])} for s in STATIONS}}
    pts = []
    for r in result.points.records():
        ok = r["status"] == PointStatus.OK
        theo = None
        if _num(r["theo_E"]) is not None:
            theo = {"E": _num(r["theo_E"]), "N": _num(r["theo_N"]), "H": _num(r["theo_H"]),
                    "d_m": _num(r["theo_d_m"])}
        pts.append({
            "point": str(r["point"]), "kind": str(r["kind"]),
            "E": _num(r["E"]), "N": _num(r["N"]), "H": _num(r["H"]),
            "sigma_E": _num(r["sigma_E"]), "sigma_N": _num(r["sigma_N"]),
            "sigma_H": _num(r["sigma_H"]),
            "sigma_image_E": _num(r["sigma_image_E"]), "sigma_image_N": _num(r["sigma_image_N"]),
            "sigma_image_H": _num(r["sigma_image_H"]),
            "ellipse": {"a": _num(r["ellipse_a"]), "b": _num(r["ellipse_b"]),
                        "azimuth_deg": _num(r["ellipse_azimuth_deg"])} if ok else None,
            "v_um": [_num(r[c]) for c in ("v_xL_um", "v_zL_um", "v_xR_um", "v_zR_um")]
            if ok else None,
            "theodolite": theo,
            "intersection_angle_deg": _num(r["gamma_deg"]),
            "known_d_m": _num(r["known_d_m"]),
            "status": str(r["status"]), "message": r["message"],
        })
    out["object_points"] = pts
    return out
