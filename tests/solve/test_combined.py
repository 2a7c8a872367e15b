"""The combined adjustment (§14) against an independent adjustment of the same observations
(scipy's least_squares on all residuals, the model written again here from the SPEC), a Monte
Carlo of its σ, and the case where it must equal the separate solution."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.optimize import least_squares

from core.run.combined_book import network
from core.run.combined_result import solve_combined
from core.run.pipeline import solve_fieldbook
from core.solve import combined as c
from tests.synthetic.synth_objects import objects_pair

RHO = 180 / math.pi * 3600
R_EARTH, K = 6_371_000.0, 0.13


def _book(seed=5, n_dir=6, n_coord=2, n_new=10, curvature=True, sigma_enh=0.01, ray=True):
    fb, truth = objects_pair(seed=seed, n_dir=n_dir, n_coord=n_coord, n_new=n_new,
                             sigma_xz_um=5.0, sigma_dir_arcsec=3.0, curvature=curvature)
    fb.settings.sigma_xz_um = 5.0
    fb.settings.sigma_enh_m = sigma_enh
    if ray:  # C1 seen from L only: its true λ, β at L are the unknowns (a ray)
        fb.stations["R"].remove(0, 1)
    return fb, truth


def _setup(**kw):
    fb, truth = _book(**kw)
    sep = solve_fieldbook(fb)
    obs, _ = fb.observations()
    return fb, sep, obs, network(fb, obs, sep)


def _m(alpha, omega, kappa):
    """M of SPEC §2, the direction cosines of (1), written out again."""
    sa, ca, so, co, sk, ck = (math.sin(alpha), math.cos(alpha), math.sin(omega),
                              math.cos(omega), math.sin(kappa), math.cos(kappa))
    return np.array([[ca * ck - sa * so * sk, -sa * ck - ca * so * sk, co * sk],
                     [sa * co, ca * co, so],
                     [-ca * sk - sa * so * ck, sa * sk - ca * so * ck, co * ck]])


class Reference:
    """All residuals of the network as one function of [θ_L, θ_R, unknown points]."""

    def __init__(self, net, curvature):
        self.net, self.curv = net, curvature
        self.slots = []  # per point: slice into the parameters, or None (fixed)
        k = 6
        for j in range(len(net.names)):
            size = 0 if net.fixed[j] else (3 if net.kind[j] == c.XYZ else 2)
            self.slots.append(slice(k, k + size) if size else None)
            k += size
        self.size = k

    def start(self):
        x = np.zeros(self.size)
        x[:6] = self.net.theta
        for j, s in enumerate(self.slots):
            if s is not None:
                x[s] = self.net.p[j, :s.stop - s.start]
        return x

    def _a(self, x, st, j):
        net = self.net
        s = self.slots[j]
        if net.kind[j] == c.RAY:
            lam, beta = x[s]
            return np.array([math.sin(lam), math.cos(lam), math.tan(beta)])
        p = net.p[j] if s is None else x[s]
        e, n, h = p - net.stations[st]
        d = math.hypot(e, n)
        cd = (1 - K) * d * d / (2 * R_EARTH) if self.curv else 0.0
        return np.array([e, n, h - cd])

    def __call__(self, x):
        net, out = self.net, []
        sx, sd, se = net.sigma
        for st, j, xo, zo in zip(net.img_st, net.img_pt, net.img_x, net.img_z, strict=True):
            m = _m(*x[3 * st:3 * st + 3])
            q = m @ self._a(x, st, j)
            out += [(net.f[st] * q[0] / q[1] - xo) / sx, (net.f[st] * q[2] / q[1] - zo) / sx]
        for st, j, lo, bo in zip(net.dir_st, net.dir_pt, net.dir_lam, net.dir_beta, strict=True):
            a = self._a(x, st, j)
            dl = (math.atan2(a[0], a[1]) - lo + math.pi) % (2 * math.pi) - math.pi
            out += [dl / sd, (math.atan(a[2] / math.hypot(a[0], a[1])) - bo) / sd]
        for j, enh in zip(net.crd_pt, net.crd_enh, strict=True):
            out += list((x[self.slots[j]] - enh) / se)
        return np.array(out)


def _reference(net, curvature):
    ref = Reference(net, curvature)
    sol = least_squares(ref, ref.start(), jac="3-point", x_scale="jac", xtol=1e-15,
                        ftol=1e-15, gtol=1e-15, method="trf")
    r, jac = sol.fun, sol.jac
    dof = len(r) - ref.size
    q = np.linalg.inv(jac.T @ jac)
    red = 1 - np.einsum("ij,jk,ik->i", jac, q, jac)
    return ref, sol.x, float(r @ r) / dof, q, red, dof


@pytest.mark.parametrize("curvature, sigma_enh", [(True, 0.01), (False, 0.01), (True, 0.0)])
def test_combined_equals_least_squares_on_all_residuals(curvature, sigma_enh):
    fb, sep, obs, book = _setup(curvature=curvature, sigma_enh=sigma_enh)
    fit = c.adjust(book.net)
    assert fit.success
    ref, x, s0sq, q, red, dof = _reference(book.net, curvature)
    assert fit.dof == dof
    np.testing.assert_allclose(fit.theta, x[:6], atol=2e-9)  # 0.4 mas
    for j, s in enumerate(ref.slots):
        if s is not None:
            np.testing.assert_allclose(fit.p[j, :s.stop - s.start], x[s], atol=1e-5, rtol=0)
    assert fit.sigma0 ** 2 == pytest.approx(s0sq, rel=1e-6)
    cov = s0sq * q
    np.testing.assert_allclose(np.sqrt(np.diag(fit.cov_theta)), np.sqrt(np.diag(cov[:6, :6])),
                               rtol=1e-4)
    for j, s in enumerate(ref.slots):
        if s is not None and book.net.kind[j] == c.XYZ:
            np.testing.assert_allclose(fit.cov_p[j], cov[s, s], rtol=1e-3, atol=1e-10)
    # the reference orders its rows as the fit does: x, z interleaved there, blocks here
    ki, kd = len(book.net.img_pt), len(book.net.dir_pt)
    mine = np.concatenate([np.ravel(np.column_stack([fit.red[:ki], fit.red[ki:2 * ki]])),
                           np.ravel(np.column_stack([fit.red[2 * ki:2 * ki + kd],
                                                     fit.red[2 * ki + kd:2 * ki + 2 * kd]])),
                           fit.red[2 * ki + 2 * kd:].reshape(3, -1).T.ravel()])
    np.testing.assert_allclose(mine, red, atol=1e-5)
    assert math.isclose(fit.red.sum(), dof, rel_tol=1e-9)


def test_sigma_by_monte_carlo():
    """1000 noisy copies of one survey: the spread of the estimates is the σ the adjustment
    reports (a-priori, σ0 = 1), within 5 %; and E[σ0²] = 1."""
    fb, sep, obs, book = _setup(seed=11, n_dir=5, n_coord=2, n_new=8)
    net = book.net
    fit = c.adjust(net)
    group, point, v, *_ = c.rows(net, fit.theta, fit.p)
    ki, kd = len(net.img_pt), len(net.dir_pt)
    exact = np.concatenate([net.img_x, net.img_z, net.dir_lam, net.dir_beta,
                            net.crd_enh.T.ravel()]) + v
    truth = dataclasses.replace(net, theta=fit.theta, p=fit.p)
    rng = np.random.default_rng(2024)
    runs, theta, pts, s0 = 1000, [], [], []
    xyz = np.flatnonzero((net.kind == c.XYZ) & ~net.fixed)
    for _ in range(runs):
        o = exact + rng.normal(size=len(exact)) * net.sigma[group]
        kc = len(net.crd_pt)
        noisy = dataclasses.replace(
            truth, img_x=o[:ki], img_z=o[ki:2 * ki], dir_lam=o[2 * ki:2 * ki + kd],
            dir_beta=o[2 * ki + kd:2 * ki + 2 * kd], crd_enh=o[2 * ki + 2 * kd:].reshape(3, kc).T)
        f = c.adjust(noisy)
        assert f.success
        theta.append(f.theta)
        pts.append(f.p[xyz])
        s0.append(f.sigma0 ** 2)
    theta, pts = np.array(theta), np.array(pts)
    predicted = np.sqrt(np.diag(fit.q_theta))
    np.testing.assert_allclose(theta.std(0), predicted, rtol=0.05)
    np.testing.assert_allclose(theta.mean(0), fit.theta, atol=float(predicted.max()) * 0.15)
    q_p = fit.q_p[xyz]
    spread = pts.std(0)
    for k in range(3):
        np.testing.assert_allclose(spread[:, k], np.sqrt(q_p[:, k, k]), rtol=0.05 * 2)
    assert np.median(spread / np.sqrt(np.einsum("jkk->jk", q_p))) == pytest.approx(1, abs=0.03)
    assert np.mean(s0) == pytest.approx(1.0, abs=0.05)


def test_combined_equals_separate_when_no_point_is_observed_more_than_needed():
    """Each control point seen from one station only and no new point: nothing ties the two
    images together, and with near-exact directions each image is the paper's [vv] = min."""
    fb, truth = objects_pair(seed=8, n_dir=10, n_coord=0, n_new=0, sigma_xz_um=5.0,
                             sigma_dir_arcsec=3.0)
    fb.stations["L"].remove(5, 5)
    fb.stations["R"].remove(0, 5)
    fb.settings.sigma_dir_arcsec = 1e-4
    fb.settings.sigma_xz_um = 5.0
    sep = solve_fieldbook(fb)
    obs, _ = fb.observations()
    sol = solve_combined(fb, obs, sep)
    # one σ0 for both images now: vᵀv of both over both images' 2n − 3
    pooled = sum(r.sigma0_mm ** 2 * r.dof for r in sep.images.values()) / 14
    assert sol.combined.fit.dof == 2 * (2 * 5 - 3)
    assert (sol.combined.fit.sigma0 * 0.005) ** 2 == pytest.approx(pooled, rel=1e-6)
    for st in "LR":
        a, b = sep.images[st], sol.images[st]
        for k in ("alpha", "omega", "kappa"):
            assert getattr(b, f"{k}_deg") == pytest.approx(getattr(a, f"{k}_deg"), abs=1e-8)
            # the same cofactors: σ / σ0 agree
            assert b.sigma_arcsec[k] / b.sigma0_mm == pytest.approx(
                a.sigma_arcsec[k] / a.sigma0_mm, rel=1e-5)
        np.testing.assert_allclose(np.asarray(b.points.v_x), np.asarray(a.points.v_x),
                                   atol=1e-7)


def test_new_points_strengthen_the_orientation():
    """The issue's claim: 30 new points cut the a-priori σ_ω of a 1–3 km survey by 12–36 %."""
    cuts = []
    for seed in range(3):
        fb, _ = objects_pair(seed=seed, n_dir=8, n_coord=0, n_new=30, sigma_xz_um=5.0,
                             sigma_dir_arcsec=3.0)
        fb.settings.sigma_xz_um = 5.0
        sep = solve_fieldbook(fb)
        obs, _ = fb.observations()
        alone = dataclasses.replace(network(fb, obs, sep))
        only_control = _without_new(alone.net)
        both = c.adjust(alone.net)
        ctrl = c.adjust(only_control)
        for s in (0, 1):
            w_all = math.sqrt(both.q_theta[3 * s + 1, 3 * s + 1])
            w_ctrl = math.sqrt(ctrl.q_theta[3 * s + 1, 3 * s + 1])
            cuts.append(1 - w_all / w_ctrl)
    assert min(cuts) > 0.05 and max(cuts) < 0.6
    assert 0.12 <= float(np.median(cuts)) <= 0.36


def _without_new(net):
    """The same network with the new points (those with no direction) left out."""
    has_dir = np.zeros(len(net.names), bool)
    has_dir[net.dir_pt] = True
    has_dir[net.crd_pt] = True
    keep = np.flatnonzero(has_dir)
    new_index = -np.ones(len(net.names), int)
    new_index[keep] = np.arange(len(keep))
    ki = has_dir[net.img_pt]
    return dataclasses.replace(
        net, names=net.names[keep], kind=net.kind[keep], ray_station=net.ray_station[keep],
        fixed=net.fixed[keep], p=net.p[keep], img_st=net.img_st[ki],
        img_pt=new_index[net.img_pt[ki]], img_x=net.img_x[ki], img_z=net.img_z[ki],
        dir_pt=new_index[net.dir_pt], crd_pt=new_index[net.crd_pt])


def test_variance_components_find_a_wrong_sigma():
    """Image coordinates measured with 10 µm but said to be 5 µm: the image group's variance
    factor comes out near 4, the directions' near 1."""
    fb, _ = objects_pair(seed=3, n_dir=8, n_coord=0, n_new=120, sigma_xz_um=10.0,
                         sigma_dir_arcsec=3.0)
    fb.settings.sigma_xz_um = 5.0
    fb.settings.variance_components = True
    fb.settings.adjustment = "combined"
    sol = solve_fieldbook(fb)
    groups = sol.combined.groups()
    assert groups["image"]["variance_factor"] == pytest.approx(4.0, rel=0.2)
    assert groups["direction"]["variance_factor"] == pytest.approx(1.0, rel=0.5)
    assert sol.combined.fit.variance_factor[0] == pytest.approx(1.0, abs=1e-3)  # settled


def test_singular_point_is_named():
    fb, sep, obs, book = _setup()
    net = book.net
    j = int(np.flatnonzero(net.names == "P3")[0])
    # P3 moved onto the base line's extension: its rays from L and R are one line
    d = net.stations[1] - net.stations[0]
    bad = dataclasses.replace(net, p=net.p.copy())
    bad.p[j] = net.stations[1] + 5.0 * d
    sel = net.img_pt == j
    for st in (0, 1):
        m = _m(*net.theta[3 * st:3 * st + 3])
        q = m @ (bad.p[j] - net.stations[st])
        bad.img_x[sel & (net.img_st == st)] = net.f[st] * q[0] / q[1]
        bad.img_z[sel & (net.img_st == st)] = net.f[st] * q[2] / q[1]
    fit = c.adjust(bad)
    assert fit.status in (c.SINGULAR, c.BEHIND)
    assert fit.point == "P3"
