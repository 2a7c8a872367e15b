"""The combined adjustment (§14) as a ``Solution``: images, object points and the JSON keys.

``solve_combined(fb, observations, separate)`` runs ``core.solve.combined`` on the book and returns
a ``Solution`` shaped like the separate one (so the text summary, the report and the JSON read it
the same way), with the image angles, σ and residuals, the catalogue's coordinates and σ from
the combined covariance, and ``Solution.combined`` for what only this adjustment has: σ0, the
variance factors per group, and the points that could not be unknowns.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from core.base.angles import wrap180, wrap360
from core.base.errors import FieldBookError
from core.base.messages import Msg, msg
from core.base.vocab import RHO, STATIONS, Frame, SolveStatus
from core.photo import geometry as g
from core.photo import intersect as ix
from core.photo import predict, stats
from core.run.combined_book import Book, network
from core.solve import combined as c
from core.solve.object_points import ObjectPoints, PointKind, PointStatus

if TYPE_CHECKING:
    from core.book.fieldbook import FieldBook, Observations
    from core.solve.objects import ObjectResult
    from core.solve.solver import ImageResult, Solution

_NAMES = ("alpha", "omega", "kappa")
_DIR_COLUMNS = ("v_lambda_arcsec", "v_beta_arcsec", "r_lambda", "r_beta", "w_lambda", "w_beta")
COORD_COLUMNS = ("v_E", "v_N", "v_H", "r_E", "r_N", "r_H", "w_E", "w_N", "w_H")


@dataclass
class CombinedInfo:
    """What the combined adjustment adds to a solution."""

    fit: c.Fit
    book: Book
    variance_components: bool
    left_out: list[Msg] = field(default_factory=list)

    def groups(self) -> dict[str, dict[str, Any]]:
        """Per group: observations, redundancy, a-priori σ, variance factor (σ_g² / σ_a²)."""
        f, net = self.fit, self.book.net
        out = {}
        for k, name in enumerate(c.GROUPS):
            factor = f.factors[k] * f.variance_factor[k] if self.variance_components \
                else f.variance_factor[k]
            out[name] = {"observations": int(f.group_count[k]),
                         "redundancy": float(f.group_redundancy[k]),
                         "sigma_apriori": float(net.sigma[k]) if f.group_count[k] else None,
                         "variance_factor": _num(factor)}
        return out


def solve_combined(fb: FieldBook, observations: dict[str, Observations],
                   separate: Solution) -> Solution:
    """The combined adjustment of ``fb`` from the separate solution ``separate``; raises
    ``FieldBookError`` (one line naming the point) for a book it cannot adjust."""
    book = network(fb, observations, separate)
    vc = bool(fb.settings.variance_components)
    fit = c.adjust(book.net, vc)
    if fit.status in (c.SINGULAR, c.BEHIND) or fit.theta is None or not len(fit.v):
        raise FieldBookError(msg(fit.message_code, point=fit.point))
    info = CombinedInfo(fit, book, vc, list(book.left_out))
    images = {st: _image(separate.images[st], i, info, observations[st], separate)
              for i, st in enumerate(STATIONS)}
    sol = dataclasses.replace(separate, images=images, objects=None)
    sol.combined = info
    from core.solve.objects import object_points

    objects = object_points(fb, sol, observations, book.prep, fit.cov_theta)
    sol.objects = _objects(objects, info) if objects is not None else None
    return sol


def _rows_of(info: CombinedInfo, group: int, first: bool) -> np.ndarray:
    """Indices into the fit's rows of one group: the first half (x, λ) or the second (z, β)."""
    idx = np.flatnonzero(info.fit.group == group)
    half = len(idx) // 2
    return idx[:half] if first else idx[half:]


def _image(sep: ImageResult, i: int, info: CombinedInfo, obs: Observations,
           solution: Solution) -> ImageResult:
    fit, st = info.fit, STATIONS[i]
    theta = fit.theta[3 * i:3 * i + 3]
    cov = fit.cov_theta[3 * i:3 * i + 3, 3 * i:3 * i + 3]
    free = [k for k, n in enumerate(_NAMES) if sep.sigma_arcsec.get(n) is not None]
    sig = {n: (float(math.sqrt(cov[k, k]) * RHO) if k in free else None)
           for k, n in enumerate(_NAMES)}
    sub = cov[np.ix_(free, free)]
    corr = stats.correlation(sub) if len(free) else np.full((0, 0), np.nan)
    offset = (solution.base_azimuth - 90.0) if solution.frame == Frame.BASE else 0.0
    alpha = math.degrees(theta[0]) - offset
    alpha = float(wrap360(alpha) if solution.frame == Frame.AZIMUTH else wrap180(alpha))
    cols = {k: v.copy() for k, v in sep.points.arrays().items()}
    n = len(obs)
    nan = np.full(n, np.nan)
    for key in ("x0", "z0", "r_x", "r_z", "w_x", "w_z", *_DIR_COLUMNS):
        cols[key] = nan.copy()
    cols["used"] = np.zeros(n, bool)
    cols["adjusted"] = np.zeros(n, bool)
    lam = np.radians(obs.lam)
    with np.errstate(divide="ignore", invalid="ignore"):
        x0, z0, ystar = g.project(tuple(theta), lam, np.radians(obs.beta), sep.f)
    seen = obs.measured & np.isfinite(lam) & (ystar > 0)
    cols["x0"][seen], cols["z0"][seen] = x0[seen], z0[seen]  # where its λ, β put it
    book = info.book
    for group, where, keys, scale in ((c.IMAGE, book.img_rows, ("x0", "r_x", "w_x"), None),
                                      (c.IMAGE, book.img_rows, ("z0", "r_z", "w_z"), None),
                                      (c.DIRECTION, book.dir_rows,
                                       ("v_lambda_arcsec", "r_lambda", "w_lambda"), RHO),
                                      (c.DIRECTION, book.dir_rows,
                                       ("v_beta_arcsec", "r_beta", "w_beta"), RHO)):
        _put(cols, info, st, obs, group, where, keys, scale)
    cols["v_x"], cols["v_z"] = cols["x0"] - obs.x, cols["z0"] - obs.z
    cols["used"] &= sep.points.used | ~obs.measured
    w_dir = np.fmax(np.abs(cols["w_lambda"]), np.abs(cols["w_beta"]))
    cols["outlier_direction"] = np.nan_to_num(w_dir, nan=0.0) > stats.OUTLIER_W
    w_xz = np.fmax(np.abs(cols["w_x"]), np.abs(cols["w_z"]))
    cols["outlier"] = (np.nan_to_num(w_xz, nan=0.0) > stats.OUTLIER_W) | cols["outlier_direction"]
    vtpv = fit.sigma0 ** 2 * fit.dof if fit.dof > 0 else math.nan
    status = SolveStatus.CONVERGED if fit.success else SolveStatus.NOT_CONVERGED
    code = "combined.converged" if fit.success else "combined.not_converged"
    res = dataclasses.replace(
        sep, status=status, message=msg(code, n=fit.iterations), alpha_deg=alpha,
        omega_deg=float(wrap180(math.degrees(theta[1]))),
        kappa_deg=float(wrap180(math.degrees(theta[2]))), sigma_arcsec=sig, corr=corr,
        sigma0_mm=fit.sigma0 * sep.sigma_apriori_mm, dof=fit.dof, iterations=fit.iterations,
        cond=fit.cond, chi2=stats.chi_square_test(vtpv, fit.dof),
        points=dataclasses.replace(sep.points, **cols), cov=cov.copy())
    lam_f = obs.lam if solution.frame == Frame.AZIMUTH else g.to_base_frame(obs.lam,
                                                                       solution.base_azimuth)
    return predict.annotate(res, np.radians(lam_f), np.radians(obs.beta), obs)


def _put(cols: dict[str, np.ndarray], info: CombinedInfo, st: str, obs: Observations,
         group: int, where: list[tuple[str, int]], keys: tuple[str, str, str],
         scale: float | None) -> None:
    """One observation's columns of a station's rows: value (x° or v), redundancy, w."""
    fit = info.fit
    first = keys[0] in ("x0", "v_lambda_arcsec")
    idx = _rows_of(info, group, first)
    mine = np.array([s == st and row >= 0 for s, row in where], bool)
    if not mine.any():
        return
    r_idx = idx[mine]
    rows = np.array([row for s, row in where if s == st and row >= 0], int)
    if scale is None:  # image rows: the adjusted coordinate, x° = x + v
        base = obs.x if keys[0] == "x0" else obs.z
        cols[keys[0]][rows] = base[rows] + fit.v[r_idx]
        cols["used"][rows] = True
    else:
        cols[keys[0]][rows] = fit.v[r_idx] * scale
    cols[keys[1]][rows], cols[keys[2]][rows] = fit.red[r_idx], fit.w[r_idx]
    cols["adjusted"][rows] = True


def _objects(obj: ObjectResult, info: CombinedInfo) -> ObjectResult:
    """The catalogue with the adjusted coordinates and their σ from the combined covariance."""
    fit, net, st_ = info.fit, info.book.net, obj.stations
    names = [str(v) for v in obj.points.point.tolist()]
    at = {nm: i for i, nm in enumerate(names)}
    xyz = np.flatnonzero(net.kind == c.XYZ)
    extra = [j for j in xyz if str(net.names[j]) not in at]
    cols: dict[str, np.ndarray] = {}
    for col, v in obj.points.arrays().items():
        fill = {"kind": PointKind.CONTROL, "status": PointStatus.OK}.get(col, "")
        pad = np.array([fill] * len(extra), dtype=object) if v.dtype == object \
            else np.full(len(extra), np.nan)
        cols[col] = np.concatenate([v, pad])
    for j in extra:
        at[str(net.names[j])] = len(at)
    cols["point"][len(names):] = [str(net.names[j]) for j in extra]
    n = len(at)
    for col in COORD_COLUMNS:
        cols[col] = np.full(n, np.nan)
    cols["adjustment"] = np.full(n, "", dtype=object)
    cols["outlier"] = np.zeros(n, bool)
    rows = np.array([at[str(net.names[j])] for j in xyz], int)
    cov = fit.cov_p[xyz]
    for jj, name in enumerate("ENH"):
        cols[name][rows] = fit.p[xyz, jj]
        cols[f"sigma_{name}"][rows] = np.sqrt(cov[:, jj, jj])
    cols["status"][rows], cols["message"][rows] = PointStatus.OK, ""
    a, b, az = ix.ellipse(cov)
    cols["ellipse_a"][rows], cols["ellipse_b"][rows], cols["ellipse_azimuth_deg"][rows] = a, b, az
    cols["adjustment"][rows] = np.where(net.fixed[xyz], "fixed", "adjusted")
    # image residuals (µm) of the adjusted points, in the catalogue's order xL zL xR zR
    img = np.flatnonzero(fit.group == c.IMAGE)
    kx = len(img) // 2
    for kk, (s, _row) in enumerate(info.book.img_rows):
        jp = int(net.img_pt[kk])
        if net.kind[jp] != c.XYZ:
            continue
        ri = at[str(net.names[jp])]
        cols[f"v_x{s}_um"][ri] = fit.v[img[kk]] * 1000.0
        cols[f"v_z{s}_um"][ri] = fit.v[img[kx + kk]] * 1000.0
    crd = np.flatnonzero(fit.group == c.COORDINATE)
    kc = len(net.crd_pt)
    at_c = np.array([at[str(net.names[j])] for j in net.crd_pt], int)
    for jj, name in enumerate("ENH"):
        sel = crd[jj * kc:(jj + 1) * kc]
        if len(at_c):
            cols[f"v_{name}"][at_c], cols[f"w_{name}"][at_c] = fit.v[sel], fit.w[sel]
            cols[f"r_{name}"][at_c] = fit.red[sel]
    w = np.fmax(np.fmax(np.abs(cols["w_E"]), np.abs(cols["w_N"])), np.abs(cols["w_H"]))
    cols["outlier"] = np.nan_to_num(w, nan=0.0) > stats.OUTLIER_W
    for nm, ri in at.items():
        given = info.book.prep.coords.get(nm)
        if given is not None and math.isfinite(cols["E"][ri]):
            cols["known_d_m"][ri] = float(np.linalg.norm(
                np.asarray(given) - [cols["E"][ri], cols["N"][ri], cols["H"][ri]]))
    return dataclasses.replace(obj, points=ObjectPoints(**cols), stations=st_)


def json_additions(sol: Solution, doc: dict) -> None:
    """§14's keys in the JSON object ``doc`` of ``sol`` (only for a combined solution)."""
    info = getattr(sol, "combined", None)
    if info is None:
        return
    fit = info.fit
    doc["adjustment"] = "combined"
    doc["sigma0"] = _num(fit.sigma0)
    doc["dof"] = int(fit.dof)
    doc["iterations"] = int(fit.iterations)
    doc["variance_components"] = info.variance_components
    doc["groups"] = info.groups()
    doc["not_adjusted"] = [str(m) for m in info.left_out]
    # the full covariance: of the angles (α, ω, κ of L, then R) and of each point's E, N, H
    doc["covariance_angles_arcsec2"] = [[_num(v) for v in row]
                                        for row in fit.cov_theta * RHO ** 2]
    t = sol.objects.points if sol.objects is not None else None
    if t is None or "object_points" not in doc or t.outlier is None or t.adjustment is None:
        return
    by_name = {str(p): i for i, p in enumerate(t.point.tolist())}
    net = info.book.net
    index = {str(n): j for j, n in enumerate(net.names)}
    for p in doc["object_points"]:
        i = by_name.get(p["point"])
        if i is None:
            continue
        for k in COORD_COLUMNS:
            p[k] = _num(getattr(t, k)[i])
        p["outlier"] = bool(t.outlier[i])
        p["adjustment"] = str(t.adjustment[i]) or None
        j = index.get(p["point"])
        p["covariance_m2"] = None if j is None or net.kind[j] != c.XYZ else \
            [[_num(v) for v in row] for row in fit.cov_p[j]]


def _num(v: Any) -> float | None:
    v = float(v)
    return v if math.isfinite(v) else None
