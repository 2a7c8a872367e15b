"""Angular exterior orientation α, ω, κ by iterative least squares, [vv] = min (SPEC §7).

``solve(observations, settings)`` orients every image of a field book; ``solve_image`` is the same
for one image given as arrays. Both return result objects (``success``, ``status``, ``message``)
rather than raising for geometry that cannot be solved: a point behind the camera, directions that
are nearly all the same, too few points or no convergence are results a person reads. Arguments of
the wrong kind raise ``ValueError`` naming the argument.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.spatial.transform import Rotation

from . import geometry as g
from . import stats
from .angles import wrap180, wrap360
from .fieldbook import MODELS, STATIONS, Observations, Settings

RHO = 180.0 / math.pi * 3600.0  # arc-seconds per radian
TOL = 1e-10  # rad: stop when every correction is below this (SPEC §7)
MAX_ITER = 50
COND_LIMIT = 1e10  # of the normal matrix: beyond it the directions do not fix the angles

CONVERGED, NOT_CONVERGED = 1, 0
TOO_FEW, SINGULAR, BEHIND, NOT_FINITE = -1, -2, -3, -4
STATUS_TEXT = {
    CONVERGED: "converged",
    NOT_CONVERGED: "did not converge",
    TOO_FEW: "too few points",
    SINGULAR: "singular geometry",
    BEHIND: "point behind the camera",
    NOT_FINITE: "numbers are not finite",
}
MIN_POINTS = {"general": 2, "convergent": 1, "uniform": 1}
FREE = {"general": ("alpha", "omega", "kappa"), "convergent": ("alpha",), "uniform": ("alpha",)}


@dataclass
class ImageResult:
    """Orientation of one image: angles in degrees, σ in arc-seconds, lengths in mm."""

    station: str
    model: str
    frame: str
    status: int
    message: str
    f: float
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
    points: pd.DataFrame = field(default_factory=pd.DataFrame)
    bad_point: str = ""  # the point a failure is about, if any

    @property
    def success(self) -> bool:
        return self.status == CONVERGED

    @property
    def converged(self) -> bool:
        return self.status == CONVERGED

    @property
    def outliers(self) -> list[str]:
        if self.points.empty:
            return []
        return [str(p) for p in self.points.loc[self.points["outlier"], "point"]]


@dataclass
class Solution:
    """All images of a field book and the parallaxes of the points on both."""

    model: str
    frame: str
    base_azimuth: float
    images: dict[str, ImageResult]
    parallax: pd.DataFrame
    skipped: list = field(default_factory=list)  # Problems of rows left out

    @property
    def success(self) -> bool:
        return bool(self.images) and all(r.success for r in self.images.values())

    @property
    def status(self) -> int:
        return min((r.status for r in self.images.values()), default=TOO_FEW)


@dataclass
class _Image:
    """One image's numbers in radians, in the frame of the solution."""

    station: str
    point: np.ndarray
    lam: np.ndarray
    beta: np.ndarray
    x: np.ndarray
    z: np.ndarray
    use: np.ndarray
    f: float


def _prepare(obs: Observations, frame: str, base_azimuth: float) -> _Image:
    lam = obs.lam if frame == "azimuth" else g.to_base_frame(obs.lam, base_azimuth)
    return _Image(obs.station, obs.point, np.radians(lam), np.radians(obs.beta),
                  obs.x, obs.z, obs.use.copy(), obs.f)


def _full(theta, model):
    return tuple(theta) if model == "general" else (theta[0], 0.0, 0.0)


def _evaluate(img: _Image, angles, model, sel):
    """x°, z°, Y* and the design rows of the selected points, in the model's own formulas."""
    lam, beta = img.lam[sel], img.beta[sel]
    if model == "general":
        x0, z0, ystar = g.project(angles, lam, beta, img.f)
        jx, jz = g.jacobian(angles, lam, beta, img.f, x0, z0, ystar)
    else:  # ω = κ = 0: the convergent formulas (4), (5)
        x0, z0, ystar = g.convergent_project(angles[0], lam, beta, img.f)
        dx, dz = g.convergent_jacobian(angles[0], lam, img.f, x0, z0)
        jx, jz = dx[:, None], dz[:, None]
    return x0, z0, ystar, jx, jz


def _scales(img, angles, sel, x0, z0, ystar, sigma_xz, sigma_dir):
    """Whitening factors σ_ref/σ_i of x and z: the direction σ propagated through ∂x°/∂λ, ∂x°/∂β."""
    if sigma_dir is None:
        ones = np.ones(int(np.count_nonzero(sel)))
        return ones, ones
    dx_dl, dx_db, dz_dl, dz_db = g.jacobian_observations(
        angles, img.lam[sel], img.beta[sel], img.f, x0, z0, ystar)
    sx = np.sqrt(sigma_xz ** 2 + sigma_dir ** 2 * (dx_dl ** 2 + dx_db ** 2))
    sz = np.sqrt(sigma_xz ** 2 + sigma_dir ** 2 * (dz_dl ** 2 + dz_db ** 2))
    return sigma_xz / sx, sigma_xz / sz


def _start(images, model):
    """Closed-form start without approximate values (SPEC §7)."""
    if model == "general":
        img = images[0]
        u = img.use
        obj = g.directions(img.lam[u], img.beta[u])
        cam = np.column_stack([img.x[u], np.full(u.sum(), img.f), img.z[u]])
        obj /= np.linalg.norm(obj, axis=1)[:, None]
        cam /= np.linalg.norm(cam, axis=1)[:, None]
        with warnings.catch_warnings():  # nearly parallel directions: the normal matrix says so
            warnings.simplefilter("ignore", UserWarning)
            rot, _ = Rotation.align_vectors(cam, obj)  # Wahba: cam ≈ M · obj
        return np.array(g.angles_from_matrix(rot.as_matrix()))
    # ω = κ = 0: each point says α = λ − atan(x/f); take their circular mean.
    a = np.concatenate([img.lam[img.use] - np.arctan2(img.x[img.use], img.f) for img in images])
    return np.array([math.atan2(np.sin(a).mean(), np.cos(a).mean())])


def _fail(images, model, frame, status, message, sigma_xz, point="", iterations=0):
    return {img.station: ImageResult(img.station, model, frame, status, message, img.f,
                                     sigma_apriori_mm=sigma_xz, iterations=iterations,
                                     bad_point=point, points=_empty_points(img))
            for img in images}


def _empty_points(img):
    nan = np.full(len(img.point), np.nan)
    return pd.DataFrame({"point": img.point.astype(str), "used": img.use, "x": img.x, "z": img.z,
                         "x0": nan, "z0": nan, "v_x": nan, "v_z": nan, "r_x": nan, "r_z": nan,
                         "w_x": nan, "w_z": nan, "outlier": np.zeros(len(img.point), bool)})


def _adjust(images, model, frame, sigma_xz, sigma_dir, max_iter=MAX_ITER):
    """Gauss–Newton on the image residuals of all ``images`` with one parameter vector."""
    used = sum(int(img.use.sum()) for img in images)
    if used < MIN_POINTS[model]:
        return _fail(images, model, frame, TOO_FEW,
                     f"the {model} model needs at least {MIN_POINTS[model]} used points, "
                     f"this image has {used}", sigma_xz)
    for img in images:
        for arr, name in ((img.lam, "λ"), (img.beta, "β"), (img.x, "x"), (img.z, "z")):
            bad = ~np.isfinite(arr)
            if bad.any():
                pt = str(img.point[np.argmax(bad)])
                return _fail(images, model, frame, NOT_FINITE,
                             f"point {pt!r}: {name} is not a finite number", sigma_xz, pt)
    theta = _start(images, model)
    status, it, dtheta = NOT_CONVERGED, 0, np.array([np.inf])
    while True:
        blocks = []
        for img in images:
            angles = _full(theta, model)
            x0, z0, ystar, jx, jz = _evaluate(img, angles, model, img.use)
            behind = ~(ystar > 0)
            if behind.any():
                pt = str(img.point[img.use][np.argmax(behind)])
                return _fail(images, model, frame, BEHIND,
                             f"point {pt!r} lies behind camera {img.station} (Y* ≤ 0): "
                             f"check its λ, β and x, z", sigma_xz, pt, it)
            sx, sz = _scales(img, angles, img.use, x0, z0, ystar, sigma_xz, sigma_dir)
            a = np.vstack([jx * sx[:, None], jz * sz[:, None]])
            r = np.concatenate([(x0 - img.x[img.use]) * sx, (z0 - img.z[img.use]) * sz])
            blocks.append((a, r, x0, z0, sx, sz))
        a = np.vstack([b[0] for b in blocks])
        r = np.concatenate([b[1] for b in blocks])
        n = a.T @ a
        cond = float(np.linalg.cond(n))
        if not math.isfinite(cond) or cond > COND_LIMIT:
            return _fail(images, model, frame, SINGULAR,
                         "the normal matrix is singular (condition "
                         f"{cond:.3g}): the control directions are nearly all the same",
                         sigma_xz, "", it)
        if abs(dtheta).max() < TOL or it >= max_iter:
            status = CONVERGED if abs(dtheta).max() < TOL else NOT_CONVERGED
            break
        dtheta = np.linalg.solve(n, -(a.T @ r))
        if not np.all(np.isfinite(dtheta)):
            return _fail(images, model, frame, NOT_CONVERGED,
                         "the iteration diverged", sigma_xz, "", it)
        theta = theta + dtheta
        it += 1
    return _results(images, model, frame, theta, blocks, a, r, cond, status, it, sigma_xz)


def _results(images, model, frame, theta, blocks, a, r, cond, status, it, sigma_xz):
    q, red, _ = stats.cofactors(a)
    dof = a.shape[0] - a.shape[1]
    vtpv = float(r @ r)
    sigma0 = math.sqrt(vtpv / dof) if dof > 0 else math.nan
    test = stats.chi_square_test(vtpv / sigma_xz ** 2, dof)
    w_all = stats.standardized(r, sigma_xz, red)
    names = FREE[model]
    sig = {k: None for k in ("alpha", "omega", "kappa")}
    for i, k in enumerate(names):
        sig[k] = float(sigma0 * math.sqrt(q[i, i]) * RHO) if dof > 0 else math.nan
    corr = stats.correlation(q)
    angles = _full(theta, model)
    alpha = math.degrees(angles[0])
    alpha = float(wrap360(alpha) if frame == "azimuth" else wrap180(alpha))
    message = (f"converged in {it} iterations" if status == CONVERGED
               else f"did not converge in {it} iterations")
    out, offset = {}, 0
    for img, (_a, _r, x0u, z0u, _sx, _sz) in zip(images, blocks, strict=True):
        m = int(img.use.sum())
        rx, rz = red[offset:offset + m], red[offset + m:offset + 2 * m]
        wx, wz = w_all[offset:offset + m], w_all[offset + m:offset + 2 * m]
        offset += 2 * m
        pts = _point_table(img, angles, model, x0u, z0u, rx, rz, wx, wz)
        out[img.station] = ImageResult(
            img.station, model, frame, status, message, img.f,
            alpha_deg=alpha, omega_deg=float(wrap180(math.degrees(angles[1]))),
            kappa_deg=float(wrap180(math.degrees(angles[2]))), sigma_arcsec=dict(sig),
            corr=corr, sigma0_mm=sigma0, sigma_apriori_mm=sigma_xz, dof=dof, iterations=it,
            cond=cond, chi2=test, points=pts)
    return out


def _point_table(img, angles, model, x0u, z0u, rx, rz, wx, wz):
    t = _empty_points(img)
    u = img.use
    t.loc[u, "x0"], t.loc[u, "z0"] = x0u, z0u
    t.loc[u, "r_x"], t.loc[u, "r_z"] = rx, rz
    t.loc[u, "w_x"], t.loc[u, "w_z"] = wx, wz
    if (~u).any():  # excluded points: where the solution puts them, to show what they would say
        x0, z0, ystar, _, _ = _evaluate(img, angles, model, ~u)
        x0 = np.where(ystar > 0, x0, np.nan)
        z0 = np.where(ystar > 0, z0, np.nan)
        t.loc[~u, "x0"], t.loc[~u, "z0"] = x0, z0
    t["v_x"] = t["x0"] - t["x"]
    t["v_z"] = t["z0"] - t["z"]
    w = np.fmax(np.abs(t["w_x"].to_numpy()), np.abs(t["w_z"].to_numpy()))
    t["outlier"] = np.nan_to_num(w, nan=0.0) > stats.OUTLIER_W
    if model != "general":
        dx, dz = g.quick_dalpha(angles[0], img.lam, img.f, img.x, img.z,
                                t["x0"].to_numpy(), t["z0"].to_numpy())
        t["dalpha_x_arcsec"], t["dalpha_z_arcsec"] = dx * RHO, dz * RHO
    return t


def _parallax(obs: dict[str, Observations], images: dict[str, ImageResult]) -> pd.DataFrame:
    cols = ["point", "p", "p0", "v_p", "used"]
    if not all(s in images for s in STATIONS):
        return pd.DataFrame({c: [] for c in cols})
    left = images["L"].points.set_index("point")
    right = images["R"].points.set_index("point")
    common = [p for p in left.index if p in right.index]
    lt, rt = left.loc[common], right.loc[common]
    p = lt["x"].to_numpy() - rt["x"].to_numpy()
    p0 = lt["x0"].to_numpy() - rt["x0"].to_numpy()
    return pd.DataFrame({"point": common, "p": p, "p0": p0, "v_p": p0 - p,
                         "used": lt["used"].to_numpy() & rt["used"].to_numpy()})


def solve(observations: dict[str, Observations], settings: Settings | None = None,
          skipped=(), max_iter: int = MAX_ITER) -> Solution:
    """Orient every image in ``observations`` (``FieldBook.observations()``) by ``settings``."""
    settings = settings or Settings()
    errors = settings.validate()
    if errors:
        raise ValueError(f"settings: {errors[0]}")
    for key, obs in observations.items():
        if key not in STATIONS or not isinstance(obs, Observations):
            raise ValueError(f"observations: {key!r} must be 'L' or 'R' with Observations")
    sigma_xz = settings.sigma_xz_um / 1000.0
    sigma_dir = (settings.sigma_dir_arcsec / RHO if settings.weighted
                 and settings.sigma_dir_arcsec > 0 else None)
    images = [_prepare(observations[s], settings.frame, settings.base_azimuth)
              for s in STATIONS if s in observations]
    results: dict[str, ImageResult] = {}
    if settings.model == "uniform":
        results = _adjust(images, "uniform", settings.frame, sigma_xz, sigma_dir, max_iter)
    else:
        for img in images:
            results.update(_adjust([img], settings.model, settings.frame, sigma_xz, sigma_dir,
                                   max_iter))
    return Solution(settings.model, settings.frame, settings.base_azimuth, results,
                    _parallax(observations, results), list(skipped))


def solve_fieldbook(fb) -> Solution:
    """Solve the valid rows of a ``FieldBook``; the rows left out are in ``Solution.skipped``."""
    obs, problems = fb.observations()
    return solve(obs, fb.settings, problems)


def solve_image(lam, beta, x, z, f, *, model="general", use=None, points=None,
                sigma_xz_um=10.0, sigma_dir_arcsec=None, frame="azimuth", base_azimuth=90.0,
                max_iter=MAX_ITER) -> ImageResult:
    """Orient one image from arrays: λ, β in degrees, x, z and f in mm."""
    if model not in ("general", "convergent"):
        raise ValueError(f"model must be 'general' or 'convergent' for one image, not {model!r}")
    arrays = {}
    for name, arr in (("lam", lam), ("beta", beta), ("x", x), ("z", z)):
        arrays[name] = np.asarray(arr, dtype=float).ravel()
    n = len(arrays["lam"])
    for name, arr in arrays.items():
        if len(arr) != n:
            raise ValueError(f"{name} has {len(arr)} values, lam has {n}")
    if not (isinstance(f, (int, float)) and f > 0 and math.isfinite(f)):
        raise ValueError(f"f must be a positive focal length in mm, not {f!r}")
    use = np.ones(n, bool) if use is None else np.asarray(use, bool)
    if len(use) != n:
        raise ValueError(f"use has {len(use)} values, lam has {n}")
    points = np.arange(1, n + 1).astype(str) if points is None else np.asarray(points, object)
    obs = Observations("L", points, arrays["lam"], arrays["beta"], arrays["x"], arrays["z"],
                       use, float(f))
    settings = Settings(model=model, frame=frame, base_azimuth=base_azimuth,
                        sigma_xz_um=sigma_xz_um, weighted=sigma_dir_arcsec is not None,
                        sigma_dir_arcsec=sigma_dir_arcsec or 0.0)
    return solve({"L": obs}, settings, max_iter=max_iter).images["L"]


assert set(MODELS) == set(MIN_POINTS)
