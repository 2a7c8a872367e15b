"""The numeric kernel: Gauss–Newton on image residuals, [vv] = min (§7).

Kept apart from ``solver`` (which turns a fit into result objects and tables) so that the loop
stays small, allocation-light and easy to check against the paper's equations (2), (3).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from core.base.messages import msg, term
from core.base.vocab import Model, SolveStatus
from core.photo import geometry as g

TOL = 1e-10  # rad: stop when every correction is below this (§7)
MAX_ITER = 50
COND_LIMIT = 1e10  # of the normal matrix: beyond it the directions do not fix the angles

CONVERGED, NOT_CONVERGED = SolveStatus.CONVERGED, SolveStatus.NOT_CONVERGED
TOO_FEW, SINGULAR = SolveStatus.TOO_FEW, SolveStatus.SINGULAR
BEHIND, NOT_FINITE = SolveStatus.BEHIND, SolveStatus.NOT_FINITE
MIN_POINTS: dict[str, int] = {Model.GENERAL: 2, Model.CONVERGENT: 1, Model.UNIFORM: 1}
FREE: dict[str, tuple[str, ...]] = {Model.GENERAL: ("alpha", "omega", "kappa"),
                                    Model.CONVERGENT: ("alpha",), Model.UNIFORM: ("alpha",)}


@dataclass
class Block:
    """One image of an adjustment: all its rows, radians, in the frame of the solution."""

    station: str
    point: np.ndarray
    lam: np.ndarray
    beta: np.ndarray
    x: np.ndarray
    z: np.ndarray
    use: np.ndarray
    f: float
    d: np.ndarray = field(init=False)  # object directions (sin λ, cos λ, tg β), used rows

    def __post_init__(self) -> None:
        u = self.use
        self.d = g.directions(self.lam[u], self.beta[u])
        self.lam_u, self.beta_u = self.lam[u], self.beta[u]
        self.x_u, self.z_u = self.x[u], self.z[u]


@dataclass
class Fit:
    """What the iteration ended with; ``design``/``resid`` are whitened, at the final angles."""

    status: int
    message: str
    theta: np.ndarray | None = None
    iterations: int = 0
    cond: float = math.nan
    bad_point: str = ""
    design: np.ndarray | None = None
    resid: np.ndarray | None = None
    computed: list = field(default_factory=list)  # per block (x0, z0) of the used rows


def full_angles(theta: np.ndarray, model: str) -> tuple[float, float, float]:
    """(α, ω, κ) in radians from the model's own unknowns ``theta`` (3,) or (1,)."""
    return (theta[0], theta[1], theta[2]) if model == Model.GENERAL else (theta[0], 0.0, 0.0)


def evaluate(b: Block, angles: Sequence[float], model: str
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """x°, z°, Y* (n,) and the (2n, u) design of the n used points, in the model's own
    formulas (u = 3 or 1 unknowns)."""
    if model == Model.GENERAL:
        x0, z0, ystar, a = g.project_design(angles, b.d, b.f)
    else:  # ω = κ = 0: the convergent formulas (4), (5)
        x0, z0, ystar = g.convergent_project(angles[0], b.lam_u, b.beta_u, b.f)
        dx, dz = g.convergent_jacobian(angles[0], b.lam_u, b.f, x0, z0)
        a = np.concatenate([dx, dz])[:, None]
    return x0, z0, ystar, a


def scales(b: Block, angles: Sequence[float], x0: np.ndarray, z0: np.ndarray, ystar: np.ndarray,
           sigma_xz: float, sigma_dir: float) -> tuple[np.ndarray, np.ndarray]:
    """Whitening σ_ref/σ_i (n,) of x and z: the direction σ propagated through ∂x°/∂λ, ∂x°/∂β;
    ``x0, z0, ystar`` (n,) of the used points."""
    dx_dl, dx_db, dz_dl, dz_db = g.jacobian_observations(angles, b.lam_u, b.beta_u, b.f,
                                                         x0, z0, ystar)
    sx = np.sqrt(sigma_xz ** 2 + sigma_dir ** 2 * (dx_dl ** 2 + dx_db ** 2))
    sz = np.sqrt(sigma_xz ** 2 + sigma_dir ** 2 * (dz_dl ** 2 + dz_db ** 2))
    return sigma_xz / sx, sigma_xz / sz


def start(blocks: list[Block], model: str) -> np.ndarray:
    """Closed-form start without approximate values (§7): the unknowns, (3,) or (1,)."""
    if model == Model.GENERAL:
        b = blocks[0]
        obj = b.d.copy()
        cam = np.column_stack([b.x_u, np.full(len(b.x_u), b.f), b.z_u])
        obj /= np.sqrt((obj * obj).sum(1))[:, None]
        cam /= np.sqrt((cam * cam).sum(1))[:, None]
        # Wahba's problem by SVD (Kabsch): the rotation M with cam ≈ M · obj.
        u, _, vt = np.linalg.svd(cam.T @ obj)
        d = 1.0 if np.linalg.det(u @ vt) > 0 else -1.0
        return np.array(g.angles_from_matrix(u @ np.diag([1.0, 1.0, d]) @ vt))
    # ω = κ = 0: each point says α = λ − atan(x/f); take their circular mean.
    a = np.concatenate([b.lam_u - np.arctan2(b.x_u, b.f) for b in blocks])
    return np.array([math.atan2(np.sin(a).mean(), np.cos(a).mean())])


def _check(blocks: list[Block], model: str) -> Fit | None:
    used = sum(len(b.x_u) for b in blocks)
    if used < MIN_POINTS[model]:
        return Fit(TOO_FEW, msg("solve.too_few", model=term("model", model),
                                need=MIN_POINTS[model], used=used))
    for b in blocks:
        for arr, name in ((b.lam_u, "λ"), (b.beta_u, "β"), (b.x_u, "x"), (b.z_u, "z")):
            bad = ~np.isfinite(arr)
            if bad.any():
                pt = str(b.point[b.use][np.argmax(bad)])
                return Fit(NOT_FINITE, msg("solve.not_finite", point=pt, column=name),
                           bad_point=pt)
    return None


def _condition(n: np.ndarray) -> float:
    ev = np.linalg.eigvalsh(n)
    return float(ev[-1] / ev[0]) if ev[0] > 0 else math.inf


def adjust(blocks: list[Block], model: str, sigma_xz: float, sigma_dir: float | None = None,
           max_iter: int = MAX_ITER) -> Fit:
    """Gauss–Newton for one parameter vector shared by ``blocks`` (one image, or two for the
    uniformly deviated case). Unweighted unless ``sigma_dir`` (rad) is given."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return _adjust(blocks, model, sigma_xz, sigma_dir, max_iter)


def _adjust(blocks: list[Block], model: str, sigma_xz: float, sigma_dir: float | None,
            max_iter: int) -> Fit:
    failed = _check(blocks, model)
    if failed:
        return failed
    theta = start(blocks, model)
    it, step = 0, math.inf
    while True:
        angles = full_angles(theta, model)
        rows, res, comp = [], [], []
        done = step < TOL or it >= max_iter
        for b in blocks:
            x0, z0, ystar, ab = evaluate(b, angles, model)
            # Judged at the start and at the solution only: a wild step on the way may swing
            # some good point behind the camera, and naming that one would blame the wrong point.
            if (it == 0 or done) and not (ystar > 0).all():
                pt = str(b.point[b.use][np.argmin(ystar)])
                return Fit(BEHIND, msg("solve.behind", point=pt, station=b.station),
                           iterations=it, bad_point=pt)
            rb = np.concatenate([x0 - b.x_u, z0 - b.z_u])
            if sigma_dir is not None:
                s = np.concatenate(scales(b, angles, x0, z0, ystar, sigma_xz, sigma_dir))
                ab, rb = ab * s[:, None], rb * s
            rows.append(ab)
            res.append(rb)
            comp.append((x0, z0))
        a = np.concatenate(rows) if len(rows) > 1 else rows[0]
        r = np.concatenate(res) if len(res) > 1 else res[0]
        n = a.T @ a
        if it == 0 or done:  # at the start and at the solution: is the geometry determined?
            cond = _condition(n)
            if not math.isfinite(cond) or cond > COND_LIMIT:
                return Fit(SINGULAR, msg("solve.singular_cond", cond=cond), iterations=it)
        if done:
            break
        try:
            dtheta = np.linalg.solve(n, -(a.T @ r))  # (2): v = A dθ + (x° − x), [vv] = min
        except np.linalg.LinAlgError:  # singular on the way, though not at the start
            return Fit(SINGULAR, msg("solve.singular"), iterations=it)
        if not np.isfinite(dtheta).all():
            return Fit(NOT_CONVERGED, msg("solve.diverged"), iterations=it)
        theta = theta + dtheta
        step = float(np.abs(dtheta).max())
        it += 1
    ok = step < TOL
    return Fit(CONVERGED if ok else NOT_CONVERGED,
               msg("solve.converged" if ok else "solve.not_converged", n=it),
               theta, it, cond, design=a, resid=r, computed=comp)
