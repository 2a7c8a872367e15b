"""The combined adjustment of both images (§14): one Gauss–Newton on every observation.

Unknowns: the angles of both images (α, ω, κ each, or what the model leaves free) and one block
of three per point. A point seen from both stations or given by coordinates is an *object point*
(E, N, H); a point seen from one station only, with λ, β there and x, z on its image, is a *ray*
(its true λ, β at that station, the third unknown a dummy held by a unit weight on its own
diagonal: nothing observes it, nothing else moves). Both kinds of observation from a station see
a point along one apparent vector a = (ΔE, ΔN, ΔH − c(D)) (a ray: (sin λ, cos λ, tg β)):
λ = atan2(a_E, a_N), β = atan(a_H / D), x = f (M a)_1 / (M a)_2, z = f (M a)_3 / (M a)_2.

The normal matrix is [N_θθ N_θp; N_pθ N_pp] with N_pp block-diagonal (3×3 per point, since each
observation sees one point): the point blocks are reduced (the Schur complement
S = N_θθ − Σ N_θp N_pp⁻¹ N_pθ), so an iteration costs O(points), never a dense solve.
All arrays are radians, metres, millimetres; observations are whitened by their σ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from core.book.stations import EARTH_RADIUS
from core.photo import geometry as g

IMAGE, DIRECTION, COORDINATE = 0, 1, 2
GROUPS = ("image", "direction", "coordinate")
XYZ, RAY = 0, 1
TOL_ANGLE = 1e-10  # rad, as §7
TOL_M = 1e-7  # m
MAX_ITER = 30
COND_LIMIT = 1e10
BLOCK_COND_LIMIT = 1e12
MAX_VC_ROUNDS = 30  # variance-component re-weightings
CONVERGED, NOT_CONVERGED, SINGULAR, BEHIND = 1, 0, -2, -3


@dataclass
class Network:
    """What is adjusted. Observation arrays are (k,) per kind; stations are indices 0 (L), 1 (R).

    ``stations`` (2, 3) m; ``f`` (2,) mm; ``theta`` (6,) start, α ω κ of L then R (object frame);
    ``free`` (6, u) maps the model's unknowns onto the six angles; ``names`` (n,), ``kind`` (n,)
    XYZ or RAY, ``ray_station`` (n,), ``fixed`` (n,) bool, ``p`` (n, 3) start (E N H, or λ β 0);
    image: ``img_st, img_pt, img_x, img_z``; direction: ``dir_st, dir_pt, dir_lam, dir_beta``;
    coordinate: ``crd_pt, crd_enh`` (k, 3); ``sigma`` (3,) a-priori σ per group (mm, rad, m);
    ``ck`` = (1 − k)/R, or 0 with curvature off.
    """

    stations: np.ndarray
    f: np.ndarray
    theta: np.ndarray
    free: np.ndarray
    names: np.ndarray
    kind: np.ndarray
    ray_station: np.ndarray
    fixed: np.ndarray
    p: np.ndarray
    img_st: np.ndarray
    img_pt: np.ndarray
    img_x: np.ndarray
    img_z: np.ndarray
    dir_st: np.ndarray
    dir_pt: np.ndarray
    dir_lam: np.ndarray
    dir_beta: np.ndarray
    crd_pt: np.ndarray
    crd_enh: np.ndarray
    sigma: np.ndarray
    ck: float = (1.0 - 0.13) / EARTH_RADIUS


@dataclass
class Fit:
    """The adjustment's result. Per observation row i (images: x rows then z rows; directions:
    λ then β; coordinates: E, N, H): ``group``, ``point``, ``v`` (computed − observed, units of
    the group), ``red`` redundancy numbers, ``w`` standardized residuals. ``cov_theta`` (6, 6),
    ``cov_p`` (n, 3, 3) and ``cov_theta_p`` (n, 6, 3) are σ0²Q; ``q_*`` the cofactors."""

    status: int
    message_code: str
    point: str = ""
    theta: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    p: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    iterations: int = 0
    cond: float = math.nan
    sigma0: float = math.nan
    dof: int = 0
    group: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    row_point: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    v: np.ndarray = field(default_factory=lambda: np.zeros(0))
    red: np.ndarray = field(default_factory=lambda: np.zeros(0))
    w: np.ndarray = field(default_factory=lambda: np.zeros(0))
    sigma_row: np.ndarray = field(default_factory=lambda: np.zeros(0))
    q_theta: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    q_p: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))
    q_theta_p: np.ndarray = field(default_factory=lambda: np.zeros((0, 6, 3)))
    factors: np.ndarray = field(default_factory=lambda: np.ones(3))  # σ_g² / σ_g,a-priori²
    variance_factor: np.ndarray = field(default_factory=lambda: np.full(3, np.nan))
    group_redundancy: np.ndarray = field(default_factory=lambda: np.zeros(3))
    group_count: np.ndarray = field(default_factory=lambda: np.zeros(3, int))

    @property
    def success(self) -> bool:
        return self.status == CONVERGED

    @property
    def cov_theta(self) -> np.ndarray:
        return self.sigma0 ** 2 * self.q_theta

    @property
    def cov_p(self) -> np.ndarray:
        return self.sigma0 ** 2 * self.q_p


def apparent(net: Network, st: np.ndarray, pt: np.ndarray,
             p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The apparent vector a (k, 3) from station ``st`` (k,) to point ``pt`` (k,) and ∂a/∂p
    (k, 3, 3); ``p`` (n, 3) the current point unknowns."""
    k = len(pt)
    q = p[pt]
    jac = np.zeros((k, 3, 3))
    ray = net.kind[pt] == RAY
    rel = q - net.stations[st]
    d = np.hypot(rel[:, 0], rel[:, 1])
    a = rel.copy()
    a[:, 2] -= 0.5 * net.ck * d * d  # c(D) = (1 − k) D² / (2R)
    jac[:, 0, 0] = jac[:, 1, 1] = jac[:, 2, 2] = 1.0
    jac[:, 2, 0], jac[:, 2, 1] = -net.ck * rel[:, 0], -net.ck * rel[:, 1]
    if ray.any():
        lam, beta = q[ray, 0], q[ray, 1]
        a[ray] = np.column_stack([np.sin(lam), np.cos(lam), np.tan(beta)])
        jr = np.zeros((int(ray.sum()), 3, 3))
        jr[:, 0, 0], jr[:, 1, 0] = np.cos(lam), -np.sin(lam)
        jr[:, 2, 1] = 1.0 / np.cos(beta) ** 2
        jac[ray] = jr
    return a, jac


Arrays = tuple[np.ndarray, ...]


def _image_rows(net: Network, theta: np.ndarray, p: np.ndarray) -> Arrays:
    """Computed x, z; their design by the six angles (2k, 6) and by the point (2k, 3); Y*."""
    k = len(net.img_pt)
    comp, a_th, a_p = np.empty(2 * k), np.zeros((2 * k, 6)), np.empty((2 * k, 3))
    ystar = np.empty(k)
    a, jac = apparent(net, net.img_st, net.img_pt, p)
    for s in (0, 1):
        idx = np.flatnonzero(net.img_st == s)
        if not len(idx):
            continue
        th = theta[3 * s:3 * s + 3]
        f = float(net.f[s])
        x0, z0, ys, des = g.project_design(th, a[idx], f)
        n = len(idx)
        comp[idx], comp[k + idx], ystar[idx] = x0, z0, ys
        a_th[idx, 3 * s:3 * s + 3], a_th[k + idx, 3 * s:3 * s + 3] = des[:n], des[n:]
        m = g.rotation(*th)
        dx = (f * m[0] - x0[:, None] * m[1]) / ys[:, None]  # ∂x/∂a (n, 3)
        dz = (f * m[2] - z0[:, None] * m[1]) / ys[:, None]
        a_p[idx] = np.einsum("ij,ijk->ik", dx, jac[idx])
        a_p[k + idx] = np.einsum("ij,ijk->ik", dz, jac[idx])
    return comp, a_th, a_p, ystar


def _direction_rows(net: Network, p: np.ndarray) -> Arrays:
    """Computed λ, β (2k,), their design by the point (2k, 3)."""
    a, jac = apparent(net, net.dir_st, net.dir_pt, p)
    d2 = a[:, 0] ** 2 + a[:, 1] ** 2
    d = np.sqrt(d2)
    lam = np.arctan2(a[:, 0], a[:, 1])
    beta = np.arctan2(a[:, 2], d)
    dl = np.column_stack([a[:, 1], -a[:, 0], np.zeros(len(d))]) / d2[:, None]
    s2 = d2 + a[:, 2] ** 2
    db = np.column_stack([-a[:, 2] * a[:, 0] / d, -a[:, 2] * a[:, 1] / d, d]) / s2[:, None]
    return (np.concatenate([lam, beta]),
            np.concatenate([np.einsum("ij,ijk->ik", dl, jac), np.einsum("ij,ijk->ik", db, jac)]))


def rows(net: Network, theta: np.ndarray, p: np.ndarray) -> Arrays:
    """Every observation at (θ, p): group (m,), point (m,), v = computed − observed (m,), the
    design by the six angles (m, 6) and by the point (m, 3), and Y* of the image rows."""
    comp_i, ath_i, ap_i, ystar = _image_rows(net, theta, p)
    comp_d, ap_d = _direction_rows(net, p)
    kc = len(net.crd_pt)
    v_i = comp_i - np.concatenate([net.img_x, net.img_z])
    v_d = comp_d - np.concatenate([net.dir_lam, net.dir_beta])
    kd = len(net.dir_pt)
    v_d[:kd] = (v_d[:kd] + math.pi) % (2 * math.pi) - math.pi  # λ is an angle of the circle
    v_c = (p[net.crd_pt] - net.crd_enh).T.ravel()  # E rows, then N, then H
    ap_c = np.zeros((3 * kc, 3))
    for j in range(3):
        ap_c[j * kc:(j + 1) * kc, j] = 1.0
    group = np.concatenate([np.full(len(v_i), IMAGE), np.full(len(v_d), DIRECTION),
                            np.full(len(v_c), COORDINATE)])
    point = np.concatenate([net.img_pt, net.img_pt, net.dir_pt, net.dir_pt,
                            np.tile(net.crd_pt, 3)]).astype(int)
    a_th = np.concatenate([ath_i, np.zeros((2 * kd + 3 * kc, 6))])
    a_p = np.concatenate([ap_i, ap_d, ap_c])
    return group, point, np.concatenate([v_i, v_d, v_c]), a_th, a_p, ystar


@dataclass
class Normals:
    s: np.ndarray  # reduced normal matrix (u, u)
    rhs: np.ndarray  # its right-hand side (u,)
    ninv: np.ndarray  # N_pp⁻¹ (n, 3, 3)
    h: np.ndarray  # N_θp N_pp⁻¹ (n, u, 3)
    n_tp: np.ndarray  # N_θp (n, u, 3)
    g_p: np.ndarray  # (n, 3)
    bad_block: int  # index of a point whose block is singular, or −1


def _scaled(n: np.ndarray) -> np.ndarray:
    """n (…, k, k) with unit diagonal (Jacobi scaling): its condition is then that of the
    geometry, not of the units and weights."""
    d = np.sqrt(np.abs(np.einsum("...ii->...i", n)))
    d = np.where(d > 0, d, 1.0)
    return n / (d[..., :, None] * d[..., None, :])


def normals(net: Network, point: np.ndarray, r: np.ndarray, a_th: np.ndarray,
            a_p: np.ndarray) -> Normals:
    """The reduced normal equations from whitened rows: ``point`` (m,), residuals ``r`` (m,),
    designs ``a_th`` (m, u) and ``a_p`` (m, 3). Fixed points' columns are left out."""
    n, u = len(net.names), a_th.shape[1]
    a_p = np.where(net.fixed[point][:, None], 0.0, a_p)
    nb = np.empty((n, 3, 3))
    for i in range(3):
        for j in range(i, 3):
            nb[:, i, j] = nb[:, j, i] = np.bincount(point, a_p[:, i] * a_p[:, j], n)
    nb[net.fixed] = np.eye(3)  # no unknowns: a block that changes nothing
    ray = (net.kind == RAY) & ~net.fixed
    # The ray's dummy: a weight on its own diagonal, as large as the others so that the block's
    # condition says something about λ, β alone.
    nb[ray, 2, 2] = np.fmax(nb[ray, 0, 0], nb[ray, 1, 1])
    n_tp = np.empty((n, u, 3))
    for i in range(u):
        for j in range(3):
            n_tp[:, i, j] = np.bincount(point, a_th[:, i] * a_p[:, j], n)
    g_p = np.column_stack([np.bincount(point, a_p[:, j] * r, n) for j in range(3)])
    ev = np.linalg.eigvalsh(_scaled(nb))
    cond = np.where(ev[:, 0] > 0, ev[:, 2] / np.where(ev[:, 0] > 0, ev[:, 0], 1.0), np.inf)
    bad = np.flatnonzero(~(cond < BLOCK_COND_LIMIT))
    if len(bad):
        return Normals(np.zeros((u, u)), np.zeros(u), nb, n_tp, n_tp, g_p, int(bad[0]))
    ninv = np.linalg.inv(nb)
    h = n_tp @ ninv
    s = a_th.T @ a_th - np.einsum("jak,jbk->ab", h, n_tp)
    rhs = a_th.T @ r - np.einsum("jak,jk->a", h, g_p)
    return Normals(s, rhs, ninv, h, n_tp, g_p, -1)


def _whitened(net: Network, group: np.ndarray, v: np.ndarray, a_th: np.ndarray,
              a_p: np.ndarray, sigma: np.ndarray) -> Arrays:
    s = sigma[group]
    return v / s, (a_th @ net.free) / s[:, None], a_p / s[:, None], s


def _fail(status: int, code: str, point: str = "", it: int = 0) -> Fit:
    return Fit(status, code, point, iterations=it)


def adjust(net: Network, variance_components: bool = False, max_iter: int = MAX_ITER) -> Fit:
    """Gauss–Newton from ``net.theta``, ``net.p`` until the corrections are below
    ``TOL_ANGLE`` / ``TOL_M``; with ``variance_components`` the groups' σ are re-estimated
    (σ_g² ← σ_g² · v_gᵀP_g v_g / r_g) and the adjustment repeated until they settle."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return _adjust(net, variance_components, max_iter)


def _adjust(net: Network, variance_components: bool, max_iter: int) -> Fit:
    theta, p = net.theta.astype(float).copy(), net.p.astype(float).copy()
    sigma = net.sigma.astype(float).copy()
    u = net.free.shape[1]
    n_unknown = u + int(3 * ((net.kind == XYZ) & ~net.fixed).sum()
                        + 2 * ((net.kind == RAY) & ~net.fixed).sum())
    it, rounds, total = 0, 0, 0
    while True:
        group, point, v, a_th, a_p, ystar = rows(net, theta, p)
        if total == 0 and not (ystar > 0).all():
            j = int(net.img_pt[np.argmin(ystar)])
            return _fail(BEHIND, "combined.behind", str(net.names[j]))
        r, ath, ap, s_row = _whitened(net, group, v, a_th, a_p, sigma)
        nm = normals(net, point, r, ath, ap)
        if nm.bad_block >= 0:
            return _fail(SINGULAR, "combined.singular_point", str(net.names[nm.bad_block]), it)
        ev = np.linalg.eigvalsh(_scaled(nm.s))
        cond = float(ev[-1] / ev[0]) if ev[0] > 0 else math.inf
        if not cond < COND_LIMIT:
            return _fail(SINGULAR, "combined.singular", "", it)
        dtheta = np.linalg.solve(nm.s, -nm.rhs)
        dp = -np.einsum("jkl,jl->jk", nm.ninv, nm.g_p + np.einsum("jak,a->jk", nm.n_tp, dtheta))
        dp[net.fixed] = 0.0
        if not (np.isfinite(dtheta).all() and np.isfinite(dp).all()):
            return _fail(NOT_CONVERGED, "combined.diverged", "", it)
        theta = theta + net.free @ dtheta
        p = p + dp
        it += 1
        total += 1
        xyz = net.kind == XYZ
        small = (float(np.abs(dtheta).max(initial=0.0)) < TOL_ANGLE
                 and float(np.abs(dp[xyz]).max(initial=0.0)) < TOL_M
                 and float(np.abs(dp[~xyz][:, :2]).max(initial=0.0)) < TOL_ANGLE)
        if not small and it < max_iter:
            continue
        fit = _statistics(net, theta, p, sigma, n_unknown, it, cond)
        if not small:
            fit.status, fit.message_code = NOT_CONVERGED, "combined.not_converged"
            return fit
        if not variance_components or rounds >= MAX_VC_ROUNDS or fit.status != CONVERGED:
            fit.factors = (sigma / net.sigma) ** 2
            return fit
        est = fit.variance_factor
        ok = np.isfinite(est) & (fit.group_redundancy > 0.5)
        if (np.abs(est[ok] - 1.0) < 1e-4).all():
            fit.factors = (sigma / net.sigma) ** 2
            return fit
        sigma[ok] = sigma[ok] * np.sqrt(est[ok])
        rounds += 1
        it = 0


def _statistics(net: Network, theta: np.ndarray, p: np.ndarray, sigma: np.ndarray,
                n_unknown: int, it: int, cond: float) -> Fit:
    """σ0, cofactors, redundancy numbers and standardized residuals at the solution."""
    group, point, v, a_th, a_p, ystar = rows(net, theta, p)
    if not (ystar > 0).all():
        j = int(net.img_pt[np.argmin(ystar)])
        return _fail(BEHIND, "combined.behind", str(net.names[j]), it)
    r, ath, ap, s_row = _whitened(net, group, v, a_th, a_p, sigma)
    nm = normals(net, point, r, ath, ap)
    if nm.bad_block >= 0:
        return _fail(SINGULAR, "combined.singular_point", str(net.names[nm.bad_block]), it)
    ap = np.where(net.fixed[point][:, None], 0.0, ap)
    q_tt = np.linalg.inv(nm.s)
    q_tp = -np.einsum("ab,jbk->jak", q_tt, nm.h)
    q_pp = nm.ninv + np.einsum("jak,ab,jbl->jkl", nm.h, q_tt, nm.h)
    q_pp[net.fixed] = 0.0
    q_tp[net.fixed] = 0.0
    ray = (net.kind == RAY) & ~net.fixed
    q_pp[ray, 2, :] = q_pp[ray, :, 2] = 0.0  # the dummy is no quantity
    q_tp[ray, :, 2] = 0.0
    qa = (ath @ q_tt * ath).sum(1) + 2 * np.einsum("ia,iak,ik->i", ath, q_tp[point], ap) \
        + np.einsum("ik,ikl,il->i", ap, q_pp[point], ap)
    red = np.clip(1.0 - qa, 0.0, 1.0)
    dof = len(r) - n_unknown
    vtpv = float(r @ r)
    sigma0 = math.sqrt(vtpv / dof) if dof > 0 else math.nan
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.where(red > 1e-10, r / np.sqrt(red), np.nan)
    gr = np.array([red[group == k].sum() for k in range(3)])
    gv = np.array([float((r[group == k] ** 2).sum()) for k in range(3)])
    count = np.array([int((group == k).sum()) for k in range(3)])
    with np.errstate(divide="ignore", invalid="ignore"):
        factor = np.where(gr > 1e-9, gv / gr, np.nan)
    free = net.free
    return Fit(CONVERGED, "combined.converged", "", theta, p, it, cond, sigma0, dof, group,
               point, v, red, w, s_row, free @ q_tt @ free.T, q_pp,
               np.einsum("ab,jbk->jak", free, q_tp), np.ones(3), factor, gr, count)
