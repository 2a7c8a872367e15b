"""Angular exterior orientation α, ω, κ of the images of a field book (§7).

``solve(observations, settings)`` orients every image; ``solve_image`` is the same for one image
given as arrays. Both return result objects (``success``, ``status``, ``message``) rather than
raising for geometry that cannot be solved: a point behind the camera, directions that are nearly
all the same, too few points or no convergence are results a person reads. Arguments of the
wrong kind raise ``ValueError`` naming the argument. The iteration itself is ``core.photo.adjust``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from core.base.angles import wrap180, wrap360
from core.base.errors import Problem
from core.base.messages import msg
from core.base.vocab import MODELS, RHO, STATIONS, Frame, Model, SolveStatus, coerce
from core.book.fieldbook import Observations, Settings
from core.photo import adjust as k
from core.photo import geometry as g
from core.photo import predict, stats
from core.photo.adjust import (  # noqa: F401 — the status codes are part of this module's API
    BEHIND,
    CONVERGED,
    MAX_ITER,
    NOT_CONVERGED,
    NOT_FINITE,
    SINGULAR,
    TOL,
    TOO_FEW,
)
from core.photo.interior import InteriorResult
from core.solve.points import ImagePoints, Parallax

if TYPE_CHECKING:
    from core.run.combined_result import CombinedInfo
    from core.solve.objects import ObjectResult


@dataclass
class ImageResult:
    """Orientation of one image: angles in degrees, σ in arc-seconds, lengths in mm."""

    station: str
    model: str
    frame: str
    status: SolveStatus
    message: str
    f: float
    points: ImagePoints  # per point, in the book's order
    alpha_deg: float = math.nan
    omega_deg: float = math.nan
    kappa_deg: float = math.nan
    sigma_arcsec: dict = field(default_factory=dict)  # alpha, omega, kappa (None when fixed)
    corr: np.ndarray = field(default_factory=lambda: np.full((0, 0), np.nan))
    sigma0_mm: float = math.nan
    sigma_apriori_mm: float = math.nan
    dof: int = 0
    iterations: int = 0
    cond: float = math.nan
    chi2: stats.ChiSquareTest | None = None
    bad_point: str = ""  # the point a failure is about, if any
    #: covariance σ0²Q of (α, ω, κ) in rad², zeros for the angles the model fixes (§9)
    cov: np.ndarray | None = field(default=None, repr=False)
    interior: InteriorResult | None = None  # the plate's, when defined

    @property
    def success(self) -> bool:
        return self.status == CONVERGED

    @property
    def converged(self) -> bool:
        return self.status == CONVERGED

    @property
    def outliers(self) -> list[str]:
        """The names of the points flagged as outliers, in the book's order."""
        p = self.points
        return [str(name) for name in p.point[p.outlier]]


@dataclass
class Solution:
    """All images of a field book and the parallaxes of the points on both."""

    model: str
    frame: str
    base_azimuth: float
    images: dict[str, ImageResult]
    skipped: list = field(default_factory=list)  # Problems of rows left out
    objects: ObjectResult | None = None  # when the book gives both stations
    combined: CombinedInfo | None = None  # §14: set by core.run.combined_result, else separate

    @property
    def success(self) -> bool:
        return bool(self.images) and all(r.success for r in self.images.values())

    @property
    def status(self) -> int:
        return min((r.status for r in self.images.values()), default=TOO_FEW)

    @property
    def one_image(self) -> list[tuple[str, str]]:
        """(station, point) of the new points measured on one image only: not intersected."""
        out = []
        for st, r in self.images.items():
            p = r.points
            out += [(st, str(name)) for name in p.point[p.one_image]]
        return out

    @cached_property
    def parallax(self) -> Parallax:
        """p = x_L − x_R, p° = x°_L − x°_R, v_p = p° − p for the points on both images (mm);
        ``parallax.to_frame()`` is its DataFrame."""
        if not all(s in self.images for s in STATIONS):
            return Parallax.empty()
        left, right = self.images["L"].points, self.images["R"].points
        li, ri = _pairs(left.point.astype(str), right.point.astype(str))
        p, p0 = left.x[li] - right.x[ri], left.x0[li] - right.x0[ri]
        return Parallax(point=left.point.astype(object)[li], p=p, p0=p0, v_p=p0 - p,
                        used=left.used[li] & right.used[ri])


def _pairs(left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices (i, j) with left[i] == right[j], in the order of ``left`` (the last j of a name
    given twice), by sorting: a dict a name a row took 0.4 s of the window's thread at 200 000
    points."""
    if not len(left) or not len(right):
        return np.array([], dtype=int), np.array([], dtype=int)
    order = np.argsort(right, kind="stable")
    ranked = right[order]
    pos = np.searchsorted(ranked, left, side="right") - 1
    found = (pos >= 0) & (ranked[np.clip(pos, 0, None)] == left)
    return np.flatnonzero(found), order[pos[found]]


def _block(obs: Observations, frame: str, base_azimuth: float) -> k.Block:
    lam = obs.lam if frame == Frame.AZIMUTH else g.to_base_frame(obs.lam, base_azimuth)
    # A point not yet measured on the image is predicted, never used (§9).
    return k.Block(obs.station, obs.point, np.radians(lam), np.radians(obs.beta), obs.x, obs.z,
                   obs.use & obs.measured, obs.f)


def _points(b: k.Block, model: str, angles: Sequence[float] | None = None,
             x0u: np.ndarray | None = None, z0u: np.ndarray | None = None,
             red: np.ndarray | None = None, w: np.ndarray | None = None) -> ImagePoints:
    """The per point results of the adjustment; the predictions (``core.photo.predict``) and
    ``one_image`` are NaN and False until ``solve`` sets them."""
    n, u = len(b.point), b.use
    nan = np.full(n, np.nan)
    cols = {"point": b.point.astype(str), "used": u.copy(), "x": b.x, "z": b.z,
            "x0": nan.copy(), "z0": nan.copy()}
    for key in ("r_x", "r_z", "w_x", "w_z"):
        cols[key] = nan.copy()
    if angles is not None:
        cols["x0"][u], cols["z0"][u] = x0u, z0u
        m = int(u.sum())
        cols["r_x"][u], cols["r_z"][u] = red[:m], red[m:]  # type: ignore[index]  # given with angles
        cols["w_x"][u], cols["w_z"][u] = w[:m], w[m:]  # type: ignore[index]
        if (~u).any():  # excluded points: where the solution puts them, to show what they'd say
            ex = k.Block(b.station, b.point, b.lam, b.beta, b.x, b.z, ~u, b.f)
            with np.errstate(divide="ignore", invalid="ignore"):
                x0, z0, ystar, _ = k.evaluate(ex, angles, model)
            cols["x0"][~u] = np.where(ystar > 0, x0, np.nan)
            cols["z0"][~u] = np.where(ystar > 0, z0, np.nan)
    cols["v_x"], cols["v_z"] = cols["x0"] - b.x, cols["z0"] - b.z
    worst = np.fmax(np.abs(cols["w_x"]), np.abs(cols["w_z"]))
    cols["outlier"] = np.nan_to_num(worst, nan=0.0) > stats.OUTLIER_W
    dx_arcsec = dz_arcsec = None
    if model != Model.GENERAL:
        a = angles[0] if angles is not None else math.nan
        dx, dz = g.quick_dalpha(a, b.lam, b.f, b.x, b.z, cols["x0"], cols["z0"])
        dx_arcsec, dz_arcsec = dx * RHO, dz * RHO
    return ImagePoints(**cols, dalpha_x_arcsec=dx_arcsec, dalpha_z_arcsec=dz_arcsec,
                       measured=np.ones(n, bool), u=nan.copy(), v=nan.copy(),
                       sigma_x0=nan.copy(), sigma_z0=nan.copy(), cov_x0z0=nan.copy(),
                       one_image=np.zeros(n, bool))


def _results(blocks: list[k.Block], model: str, frame: str, fit: k.Fit,
             sigma_xz: float) -> dict[str, ImageResult]:
    if fit.theta is None:  # failed before a solution existed
        return {b.station: ImageResult(b.station, model, frame, SolveStatus(fit.status),
                                       fit.message, b.f, _points(b, model),
                                       sigma_apriori_mm=sigma_xz, iterations=fit.iterations,
                                       bad_point=fit.bad_point)
                for b in blocks}
    a, r = fit.design, fit.resid
    assert a is not None and r is not None  # a fit with angles has its design and residuals
    q, red, _ = stats.cofactors(a)
    dof = a.shape[0] - a.shape[1]
    vtpv = float(r @ r)
    sigma0 = math.sqrt(vtpv / dof) if dof > 0 else math.nan
    test = stats.chi_square_test(vtpv / sigma_xz ** 2, dof)
    w_all = stats.standardized(r, sigma_xz, red)
    sig = dict.fromkeys(("alpha", "omega", "kappa"))
    for i, name in enumerate(k.FREE[model]):
        sig[name] = float(sigma0 * math.sqrt(q[i, i]) * RHO) if dof > 0 else math.nan
    corr = stats.correlation(q)
    cov = np.zeros((3, 3))
    free = [("alpha", "omega", "kappa").index(name) for name in k.FREE[model]]
    cov[np.ix_(free, free)] = (sigma0 ** 2 * q) if dof > 0 else np.nan
    angles = k.full_angles(fit.theta, model)
    alpha = math.degrees(angles[0])
    alpha = float(wrap360(alpha) if frame == Frame.AZIMUTH else wrap180(alpha))
    out, offset = {}, 0
    for b, (x0u, z0u) in zip(blocks, fit.computed, strict=True):
        m2 = 2 * len(b.x_u)
        points = _points(b, model, angles, x0u, z0u, red[offset:offset + m2],
                         w_all[offset:offset + m2])
        offset += m2
        out[b.station] = ImageResult(
            b.station, model, frame, SolveStatus(fit.status), fit.message, b.f, points,
            alpha_deg=alpha, omega_deg=float(wrap180(math.degrees(angles[1]))),
            kappa_deg=float(wrap180(math.degrees(angles[2]))), sigma_arcsec=dict(sig),
            corr=corr, sigma0_mm=sigma0, sigma_apriori_mm=sigma_xz, dof=dof,
            iterations=fit.iterations, cond=fit.cond, chi2=test, cov=cov.copy())
    return out


def solve(observations: dict[str, Observations], settings: Settings | None = None,
          skipped: Iterable[Problem] = (), max_iter: int = MAX_ITER) -> Solution:
    """Orient every image of a pair (or one) by ``settings`` (§7).

    Parameters
    ----------
    observations : dict of str to Observations
        Per station (``"L"``, ``"R"``), the numbers of its valid rows, as
        ``FieldBook.observations()`` gives them.
    settings : Settings, optional
        Model, frame, angle unit, a-priori σ and weighting; the defaults when None.
    skipped : iterable of Problem, optional
        Rows left out of ``observations``, kept in ``Solution.skipped`` to be reported.
    max_iter : int, optional
        Gauss–Newton iterations at most, per image.

    Returns
    -------
    Solution
        ``images``: an ``ImageResult`` per station (see ``solve_image``); ``parallax``: the
        parallaxes of the points on both images; ``success`` when every image converged.

    Raises
    ------
    ValueError
        For settings out of their sets, or observations of a station that is not L or R.
    """
    settings = settings or Settings()
    errors = settings.validate()
    if errors:
        raise ValueError(msg("solve.settings", error=errors[0]))
    for key, obs in observations.items():
        if key not in STATIONS or not isinstance(obs, Observations):
            raise ValueError(msg("solve.observations", key=key))
    sigma_xz = settings.sigma_xz_um / 1000.0
    sigma_dir = (settings.sigma_dir_arcsec / RHO if settings.weighted
                 and settings.sigma_dir_arcsec > 0 else None)
    blocks = [_block(observations[s], settings.frame, settings.base_azimuth)
              for s in STATIONS if s in observations]
    groups = [blocks] if settings.model == Model.UNIFORM else [[b] for b in blocks]
    results: dict[str, ImageResult] = {}
    for group in groups:
        fit = k.adjust(group, settings.model, sigma_xz, sigma_dir, max_iter)
        results.update(_results(group, settings.model, settings.frame, fit, sigma_xz))
    for b in blocks:
        obs = observations[b.station]
        r = predict.annotate(results[b.station], b.lam, b.beta, obs)
        results[b.station] = replace(r, points=replace(r.points, one_image=obs.lone.copy()))
    return Solution(settings.model, settings.frame, settings.base_azimuth, results, list(skipped))


def solve_image(lam: ArrayLike, beta: ArrayLike, x: ArrayLike, z: ArrayLike, f: float, *,
                model: str = Model.GENERAL, use: ArrayLike | None = None,
                points: ArrayLike | None = None, sigma_xz_um: float = 10.0,
                sigma_dir_arcsec: float | None = None, frame: str = Frame.AZIMUTH,
                base_azimuth: float = 90.0, max_iter: int = MAX_ITER) -> ImageResult:
    """Orient one image by least squares from its control directions (§4, §7).

    Parameters
    ----------
    lam, beta : array_like, shape (n,)
        Horizontal direction λ and vertical angle β of each control point, degrees, as the
        theodolite measured them (λ in ``frame``).
    x, z : array_like, shape (n,)
        Image coordinates of the same points, mm, from the principal point.
    f : float
        Focal length (principal distance), mm.
    model : {"general", "convergent"}, optional
        ``"general"`` solves α, ω, κ; ``"convergent"`` solves α with ω = κ = 0 (§5).
    use : array_like of bool, shape (n,), optional
        False leaves a point out of the adjustment (its residual is still computed).
    points : array_like of str, shape (n,), optional
        The points' names, for the messages and ``ImageResult.points``.
    sigma_xz_um : float, optional
        A-priori σ of x and z, µm (10); the unit weight of the χ² test.
    sigma_dir_arcsec : float or None, optional
        A-priori σ of λ and β, arc-seconds; None or 0 weighs the directions as exact.
    frame : {"azimuth", "base"}, optional
        What λ is measured from: north (azimuths) or the base, whose direction angle is
        ``base_azimuth`` (degrees).
    max_iter : int, optional
        Gauss–Newton iterations at most.

    Returns
    -------
    ImageResult
        α, ω, κ in degrees, their σ in arc-seconds and correlations, σ0 in mm, the
        redundancy and χ² test, and per point (``points``, an ``ImagePoints``) the residuals
        v, redundancy numbers r and standardized residuals w. ``status`` is a ``SolveStatus``
        (1 converged, 0 the iteration limit, negative: no solution) and ``message`` says it in
        words.

    Raises
    ------
    ValueError
        For a model other than the two, arrays of different lengths, or a σ out of range.
    """
    if model not in (Model.GENERAL, Model.CONVERGENT):
        raise ValueError(msg("solve.image_model", model=model))
    arrays = {}
    for name, arr in (("lam", lam), ("beta", beta), ("x", x), ("z", z)):
        arrays[name] = np.asarray(arr, dtype=float).ravel()
    n = len(arrays["lam"])
    for name, arr in arrays.items():
        if len(arr) != n:
            raise ValueError(msg("solve.length", name=name, count=len(arr), n=n))
    if not (isinstance(f, (int, float)) and f > 0 and math.isfinite(f)):
        raise ValueError(msg("solve.focal", f=f))
    use = np.ones(n, bool) if use is None else np.asarray(use, bool)
    if len(use) != n:
        raise ValueError(msg("solve.length", name="use", count=len(use), n=n))
    points = np.arange(1, n + 1).astype(str) if points is None else np.asarray(points, object)
    obs = Observations("L", points, arrays["lam"], arrays["beta"], arrays["x"], arrays["z"],
                       use, float(f))
    settings = Settings(model=coerce(Model, model), frame=coerce(Frame, frame),
                        base_azimuth=base_azimuth,
                        sigma_xz_um=sigma_xz_um, weighted=sigma_dir_arcsec is not None,
                        sigma_dir_arcsec=sigma_dir_arcsec or 0.0)
    return solve({"L": obs}, settings, max_iter=max_iter).images["L"]


assert set(MODELS) == set(k.MIN_POINTS)
