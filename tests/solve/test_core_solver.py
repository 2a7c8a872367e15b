"""The solver: seeded round trips against a known truth, agreement with scipy's least_squares,
degenerate geometry as explicit failures, statistics that mean what they say."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs
from scipy.optimize import least_squares

from core.book.fieldbook import Observations, Settings
from core.photo import geometry as g
from core.run.pipeline import solve_fieldbook
from core.solve.solver import (
    BEHIND,
    CONVERGED,
    NOT_CONVERGED,
    NOT_FINITE,
    SINGULAR,
    TOO_FEW,
    solve,
    solve_image,
)
from tests.synthetic.synth import synthetic_image, synthetic_pair


def _dang(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


@pytest.mark.parametrize("alpha", np.arange(0.0, 360.0, 22.5))
@pytest.mark.parametrize("kappa", [-120.0, -45.0, 0.0, 60.0, 120.0])
def test_noiseless_round_trip_any_alpha_and_kappa(alpha, kappa):
    (lam, beta, x, z), _ = synthetic_image(int(alpha * 10 + kappa + 1000), 10, alpha, 3.0, kappa,
                                           sigma_xz_um=0.0, sigma_dir_arcsec=0.0)
    r = solve_image(lam, beta, x, z, 190.0)
    assert r.success, r.message
    assert _dang(r.alpha_deg, alpha) < 1e-9
    assert abs(r.omega_deg - 3.0) < 1e-9
    assert _dang(r.kappa_deg, kappa) < 1e-9
    assert 0.0 <= r.alpha_deg < 360.0


def test_noisy_round_trips_stay_within_three_sigma():
    inside = total = 0
    for seed in range(200):
        (lam, beta, x, z), truth = synthetic_image(seed, 12, sigma_xz_um=5.0, sigma_dir_arcsec=0.0)
        r = solve_image(lam, beta, x, z, 190.0, sigma_xz_um=5.0)
        assert r.success
        for k in ("alpha", "omega", "kappa"):
            err = _dang(getattr(r, f"{k}_deg"), truth[k]) * 3600
            inside += err < 3 * r.sigma_arcsec[k]
            total += 1
    # 3σ with σ estimated from 21 dof: the true rate is ≈ 99%; 97% leaves room, 90% would fail.
    assert inside / total > 0.97


def test_sigma0_estimates_the_noise():
    s0 = []
    for seed in range(100):
        (lam, beta, x, z), _ = synthetic_image(seed, 15, sigma_xz_um=8.0, sigma_dir_arcsec=0.0)
        s0.append(solve_image(lam, beta, x, z, 190.0).sigma0_mm)
    assert np.sqrt(np.mean(np.square(s0))) == pytest.approx(0.008, rel=0.05)


def _scipy_reference(lam, beta, x, z, f, x0):
    def fun(t):
        xx, zz, _ = g.project(t, np.radians(lam), np.radians(beta), f)
        return np.concatenate([xx - x, zz - z])

    return least_squares(fun, x0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15).x


@pytest.mark.parametrize("seed", range(15))
def test_agrees_with_scipy_least_squares_to_1e_8_degrees(seed):
    (lam, beta, x, z), truth = synthetic_image(seed, 12, sigma_xz_um=20.0, sigma_dir_arcsec=10.0)
    r = solve_image(lam, beta, x, z, 190.0)
    ref = np.degrees(_scipy_reference(lam, beta, x, z, 190.0,
                                      np.radians([truth["alpha"], truth["omega"], truth["kappa"]])))
    assert _dang(r.alpha_deg, ref[0]) < 1e-8
    assert _dang(r.omega_deg, ref[1]) < 1e-8
    assert _dang(r.kappa_deg, ref[2]) < 1e-8


def test_weighted_agrees_with_scipy_on_whitened_residuals():
    (lam, beta, x, z), truth = synthetic_image(4, 12, sigma_xz_um=5.0, sigma_dir_arcsec=5.0)
    r = solve_image(lam, beta, x, z, 190.0, sigma_xz_um=5.0, sigma_dir_arcsec=5.0)
    s_xz, s_dir = 0.005, 5.0 / 206264.806

    def fun(t):
        lr, br = np.radians(lam), np.radians(beta)
        xx, zz, y = g.project(t, lr, br, 190.0)
        dxl, dxb, dzl, dzb = g.jacobian_observations(t, lr, br, 190.0, xx, zz, y)
        sx = np.sqrt(s_xz ** 2 + s_dir ** 2 * (dxl ** 2 + dxb ** 2))
        sz = np.sqrt(s_xz ** 2 + s_dir ** 2 * (dzl ** 2 + dzb ** 2))
        return np.concatenate([(xx - x) / sx, (zz - z) / sz])

    # The weights depend on the angles; the fixed point of the reweighting is the stationary point
    # of this objective only up to the weights' own derivative, which is tiny: 1e-6° is the bound.
    ref = np.degrees(least_squares(fun, np.radians([r.alpha_deg, r.omega_deg, r.kappa_deg]),
                                   method="lm", xtol=1e-15, ftol=1e-15).x)
    assert _dang(r.alpha_deg, ref[0]) < 1e-6 and abs(r.kappa_deg - ref[2]) < 1e-6
    plain = solve_image(lam, beta, x, z, 190.0)
    assert r.sigma0_mm != plain.sigma0_mm


def test_convergent_model_round_trip_and_scipy():
    rng = np.random.default_rng(3)
    alpha = 77.0
    lam = alpha + rng.uniform(-20, 20, 8)
    beta = rng.uniform(-5, 5, 8)
    x, z, _ = g.convergent_project(np.radians(alpha), np.radians(lam), np.radians(beta), 190.0)
    x = x + rng.normal(0, 0.005, 8)
    z = z + rng.normal(0, 0.005, 8)
    r = solve_image(lam, beta, x, z, 190.0, model="convergent")
    assert r.success and r.dof == 2 * 8 - 1
    assert r.sigma_arcsec["omega"] is None and r.omega_deg == 0.0 and r.kappa_deg == 0.0

    def fun(t):
        xx, zz, _ = g.project((t[0], 0, 0), np.radians(lam), np.radians(beta), 190.0)
        return np.concatenate([xx - x, zz - z])

    ref = least_squares(fun, [np.radians(alpha)], method="lm", xtol=1e-15, ftol=1e-15).x
    assert _dang(r.alpha_deg, math.degrees(ref[0])) < 1e-8
    assert r.points.dalpha_x_arcsec is not None and r.points.dalpha_z_arcsec is not None
    assert {"dalpha_x_arcsec", "dalpha_z_arcsec"} <= set(r.points.to_frame().columns)


def test_uniform_model_is_one_alpha_from_both_images():
    fb, truth = synthetic_pair(5, 10, "uniform")
    sol = solve_fieldbook(fb)
    left, right = sol.images["L"], sol.images["R"]
    assert left.success and right.success
    assert left.alpha_deg == right.alpha_deg and left.dof == right.dof == 4 * 10 - 1
    assert _dang(left.alpha_deg, truth["images"]["L"]["alpha_deg"]) * 3600 < 4 * \
        left.sigma_arcsec["alpha"]
    conv = solve_fieldbook(_with(fb, model="convergent"))
    a_l, a_r = conv.images["L"].alpha_deg, conv.images["R"].alpha_deg
    lo, hi = sorted([a_l, a_r])
    assert lo - 1e-6 <= left.alpha_deg <= hi + 1e-6  # the joint α lies between the two


def _with(fb, **kw):
    fb = fb.copy()
    for k, v in kw.items():
        setattr(fb.settings, k, v)
    return fb


def test_general_pair_round_trip_and_parallax():
    fb, truth = synthetic_pair(8, 12, "general")
    sol = solve_fieldbook(fb)
    for st, r in sol.images.items():
        t = truth["images"][st]
        assert r.success
        for k in ("alpha", "omega", "kappa"):
            assert _dang(getattr(r, f"{k}_deg"), t[f"{k}_deg"]) * 3600 < 4 * r.sigma_arcsec[k]
    par = sol.parallax
    assert len(par) == 12
    left = sol.images["L"].points.to_frame().set_index("point")
    right = sol.images["R"].points.to_frame().set_index("point")
    p1 = par.to_frame().iloc[0]
    assert p1.p == pytest.approx(left.loc[p1.point, "x"] - right.loc[p1.point, "x"])
    assert p1.v_p == pytest.approx(left.loc[p1.point, "v_x"] - right.loc[p1.point, "v_x"])


def test_base_frame_shifts_alpha_only():
    fb, _ = synthetic_pair(9, 12, "general", base_azimuth=130.0)
    az = solve_fieldbook(fb)
    base = solve_fieldbook(_with(fb, frame="base", base_azimuth=130.0))
    for st in "LR":
        a, b = az.images[st], base.images[st]
        assert -180.0 < b.alpha_deg <= 180.0
        assert _dang(b.alpha_deg, a.alpha_deg - 40.0) < 1e-9
        assert b.omega_deg == pytest.approx(a.omega_deg, abs=1e-9)
        assert b.kappa_deg == pytest.approx(a.kappa_deg, abs=1e-9)
        assert np.allclose(b.points.v_x, a.points.v_x, atol=1e-9)


def test_residuals_are_computed_minus_measured():
    (lam, beta, x, z), _ = synthetic_image(1, 8)
    r = solve_image(lam, beta, x, z, 190.0)
    p = r.points
    assert np.allclose(p.v_x, p.x0 - p.x) and np.allclose(p.v_z, p.z0 - p.z)


def test_redundancy_numbers_sum_to_dof_and_chi2_test():
    (lam, beta, x, z), _ = synthetic_image(2, 12, sigma_xz_um=10.0, sigma_dir_arcsec=0.0)
    r = solve_image(lam, beta, x, z, 190.0, sigma_xz_um=10.0)
    assert r.points.r_x.sum() + r.points.r_z.sum() == pytest.approx(r.dof)
    assert r.chi2.statistic == pytest.approx(r.sigma0_mm ** 2 * r.dof / 0.01 ** 2)
    assert r.chi2.passed
    too_small = solve_image(lam, beta, x, z, 190.0, sigma_xz_um=100.0)
    assert not too_small.chi2.passed and too_small.chi2.verdict == "sigma0 too small"
    c = r.corr
    assert np.allclose(np.diag(c), 1.0) and np.allclose(c, c.T)


def test_a_blunder_is_flagged_and_excluding_it_helps():
    (lam, beta, x, z), truth = synthetic_image(6, 12, sigma_xz_um=5.0, sigma_dir_arcsec=0.0)
    x = x.copy()
    x[4] += 0.08  # an 80 µm blunder on point 5
    r = solve_image(lam, beta, x, z, 190.0, sigma_xz_um=5.0)
    w = np.fmax(abs(r.points.w_x), abs(r.points.w_z))
    assert "5" in r.outliers and r.points.point[int(np.argmax(w))] == "5"
    use = np.ones(12, bool)
    use[4] = False
    clean = solve_image(lam, beta, x, z, 190.0, use=use, sigma_xz_um=5.0)
    assert clean.outliers == [] and clean.dof == r.dof - 2
    assert clean.sigma0_mm < r.sigma0_mm / 3
    p = clean.points
    assert not p.used[4] and p.v_x[4] == pytest.approx(-0.08, abs=0.01) and math.isnan(p.w_x[4])


def test_too_few_points():
    (lam, beta, x, z), _ = synthetic_image(1, 1)
    r = solve_image(lam, beta, x, z, 190.0)
    assert r.status == TOO_FEW and not r.success and "at least 2" in r.message
    assert solve_image(lam, beta, x, z, 190.0, model="convergent").success


def test_identical_directions_are_singular():
    lam, beta = np.array([10.0, 10.0, 10.0]), np.array([1.0, 1.0, 1.0])
    x, z, _ = g.project(np.radians([10.0, 0, 0]), np.radians(lam), np.radians(beta), 190.0)
    r = solve_image(lam, beta, x, z, 190.0)
    assert r.status == SINGULAR and "nearly all the same" in r.message


def test_point_behind_camera_is_named():
    (lam, beta, x, z), _ = synthetic_image(3, 8)
    lam = lam.copy()
    lam[2] += 180.0  # a direction read on the wrong circle
    r = solve_image(lam, beta, x, z, 190.0, points=list("ABCDEFGH"))
    assert r.status == BEHIND and r.bad_point == "C" and "'C'" in r.message


def test_not_converging_is_a_result():
    (lam, beta, x, z), _ = synthetic_image(3, 8, sigma_xz_um=30.0)
    r = solve_image(lam, beta, x, z, 190.0, max_iter=1)
    assert r.status == NOT_CONVERGED and not r.success and r.iterations == 1
    assert math.isfinite(r.alpha_deg)


def test_non_finite_is_named():
    (lam, beta, x, z), _ = synthetic_image(3, 8)
    z = z.copy()
    z[1] = np.nan
    r = solve_image(lam, beta, x, z, 190.0)
    assert r.status == NOT_FINITE and "'2'" in r.message


def test_arguments_are_validated_with_their_names():
    with pytest.raises(ValueError, match="^z has 2 values"):
        solve_image([1, 2, 3], [0, 0, 0], [0, 0, 0], [0, 0], 190.0)
    with pytest.raises(ValueError, match="^f must be"):
        solve_image([1, 2], [0, 0], [0, 0], [0, 0], -1.0)
    with pytest.raises(ValueError, match="^model"):
        solve_image([1, 2], [0, 0], [0, 0], [0, 0], 190.0, model="affine")
    with pytest.raises(ValueError, match="^settings"):
        solve({}, Settings(model="nope"))
    with pytest.raises(ValueError, match="^observations"):
        solve({"X": Observations("X", ["1"], [1], [1], [1], [1], [True], 190.0)})


def test_large_single_image_is_linear_enough_to_run():
    (lam, beta, x, z), truth = synthetic_image(0, 100_000)
    r = solve_image(lam, beta, x, z, 190.0, sigma_xz_um=5.0)
    assert r.success and _dang(r.alpha_deg, truth["alpha"]) < 1e-4
    assert r.status == CONVERGED


def test_uniform_agrees_with_scipy_on_both_images_jointly():
    fb, _ = synthetic_pair(6, 9, "uniform", sigma_xz_um=20.0)
    sol = solve_fieldbook(fb)
    obs, _ = fb.observations()

    def fun(t):
        res = []
        for s in "LR":
            o = obs[s]
            xx, zz, _ = g.project((t[0], 0.0, 0.0), np.radians(o.lam), np.radians(o.beta), o.f)
            res += [xx - o.x, zz - o.z]
        return np.concatenate(res)

    ref = least_squares(fun, [np.radians(sol.images["L"].alpha_deg) + 0.01], method="lm",
                        xtol=1e-15, ftol=1e-15).x
    assert _dang(sol.images["L"].alpha_deg, math.degrees(ref[0])) < 1e-8


@settings(max_examples=60, deadline=None)
@given(hs.floats(0, 360), hs.floats(-45, 45), hs.floats(-170, 170), hs.integers(3, 30),
       hs.integers(0, 2 ** 32 - 1))
def test_any_orientation_converges_from_the_closed_form_start(alpha, omega, kappa, n, seed):
    (lam, beta, x, z), _ = synthetic_image(seed, n, alpha, omega, kappa, sigma_xz_um=0.0,
                                           sigma_dir_arcsec=0.0)
    r = solve_image(lam, beta, x, z, 190.0)
    assert r.success, r.message
    assert _dang(r.alpha_deg, alpha) < 1e-8 and abs(r.omega_deg - omega) < 1e-8
    assert _dang(r.kappa_deg, kappa) < 1e-8


@pytest.mark.parametrize("dof", [1, 2, 3, 7, 21, 35, 200, 1999, 20001, 200001])
@pytest.mark.parametrize("level", [0.001, 0.05, 0.2])
def test_chi2_bounds_are_scipy_quantiles(dof, level):
    from scipy.stats import chi2

    from core.photo.stats import chi2_bounds

    lo, hi = chi2_bounds(dof, level)
    assert lo == pytest.approx(chi2.ppf(level / 2, dof), rel=1e-10)
    assert hi == pytest.approx(chi2.ppf(1 - level / 2, dof), rel=1e-10)
