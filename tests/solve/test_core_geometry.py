"""The model of §2–§6: rotation, (1), the exact Jacobian (3), the simplified cases (4)–(7),
and the paper's misprints, each shown wrong against finite differences."""

import numpy as np
import pytest

from core.photo import geometry as g

F = 190.0


def _scene(seed, n=15, spread=0.45):
    rng = np.random.default_rng(seed)
    theta = np.array([rng.uniform(0, 2 * np.pi), rng.uniform(-0.3, 0.3), rng.uniform(-2, 2)])
    lam = theta[0] + rng.uniform(-spread, spread, n)
    beta = rng.uniform(-0.3, 0.3, n)
    return theta, lam, beta


def _fd(fun, theta, k, h=1e-6):
    e = np.zeros(3)
    e[k] = h
    xp, zp, _ = fun(theta + e)
    xm, zm, _ = fun(theta - e)
    return (xp - xm) / (2 * h), (zp - zm) / (2 * h)


def test_rotation_is_orthonormal_and_matches_spec_composition():
    for seed in range(20):
        theta, _, _ = _scene(seed)
        m = g.rotation(*theta)
        assert np.allclose(m @ m.T, np.eye(3), atol=1e-14)
        assert np.linalg.det(m) == pytest.approx(1.0)
        a, w, k = theta
        rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
        rx = np.array([[1, 0, 0], [0, np.cos(w), np.sin(w)], [0, -np.sin(w), np.cos(w)]])
        ry = np.array([[np.cos(k), 0, np.sin(k)], [0, 1, 0], [-np.sin(k), 0, np.cos(k)]])
        assert np.allclose(m, ry @ rx @ rz, atol=1e-14)
        back = g.angles_from_matrix(m)
        assert np.allclose(np.angle(np.exp(1j * (np.array(back) - theta))), 0, atol=1e-12)


def test_axis_directions_of_the_convention():
    # α = ω = κ = 0: the optical axis looks north, x east, z up.
    x0, z0, y = g.project((0.0, 0.0, 0.0), np.array([0.1]), np.array([0.05]), F)
    assert x0[0] == pytest.approx(F * np.tan(0.1))
    assert z0[0] == pytest.approx(F * np.tan(0.05) / np.cos(0.1))
    # κ > 0 turns the image x axis upward: a point on the horizon right of centre goes down.
    x0, z0, _ = g.project((0.0, 0.0, 0.01), np.array([0.1]), np.array([0.0]), F)
    assert z0[0] < 0
    # ω > 0 tilts the axis up: a point on the horizon appears below the centre.
    _, z0, _ = g.project((0.0, 0.01, 0.0), np.array([0.0]), np.array([0.0]), F)
    assert z0[0] < 0


@pytest.mark.parametrize("seed", range(30))
def test_analytic_jacobian_matches_finite_differences(seed):
    theta, lam, beta = _scene(seed)
    x0, z0, y = g.project(theta, lam, beta, F)
    jx, jz = g.jacobian(theta, lam, beta, F, x0, z0, y)
    for k in range(3):
        fx, fz = _fd(lambda t: g.project(t, lam, beta, F), theta, k)
        assert np.abs(fx - jx[:, k]).max() < 1e-5
        assert np.abs(fz - jz[:, k]).max() < 1e-5


@pytest.mark.parametrize("seed", range(10))
def test_kernel_design_equals_the_papers_formulas(seed):
    theta, lam, beta = _scene(seed)
    x0, z0, y = g.project(theta, lam, beta, F)
    jx, jz = g.jacobian(theta, lam, beta, F, x0, z0, y)
    kx, kz, ky, a = g.project_design(theta, g.directions(lam, beta), F)
    assert np.allclose(kx, x0, atol=1e-12) and np.allclose(kz, z0, atol=1e-12)
    assert np.allclose(ky, y, atol=1e-15)
    assert np.allclose(a, np.vstack([jx, jz]), atol=1e-10)


@pytest.mark.parametrize("seed", range(10))
def test_observation_jacobian_matches_finite_differences(seed):
    theta, lam, beta = _scene(seed)
    h = 1e-6
    x0, z0, y = g.project(theta, lam, beta, F)
    dx_dl, dx_db, dz_dl, dz_db = g.jacobian_observations(theta, lam, beta, F, x0, z0, y)
    xp, zp, _ = g.project(theta, lam + h, beta, F)
    xm, zm, _ = g.project(theta, lam - h, beta, F)
    assert np.allclose((xp - xm) / 2 / h, dx_dl, atol=1e-5)
    assert np.allclose((zp - zm) / 2 / h, dz_dl, atol=1e-5)
    xp, zp, _ = g.project(theta, lam, beta + h, F)
    xm, zm, _ = g.project(theta, lam, beta - h, F)
    assert np.allclose((xp - xm) / 2 / h, dx_db, atol=1e-5)
    assert np.allclose((zp - zm) / 2 / h, dz_db, atol=1e-5)


# --- The misprints of §6, written as printed -----------------------------------------------

def test_misprint_domega_with_sin_alpha_is_wrong():
    theta, lam, beta = _scene(3)
    x0, z0, y = g.project(theta, lam, beta, F)
    a, w, k = theta
    (_, _, _), (_, _, c2), _ = g.rotation(*theta)
    gg = (c2 * np.cos(lam - a) - np.cos(w) * np.tan(beta)) / y
    printed_x = x0 * gg - F * np.sin(a)  # paper: − f sin α
    printed_z = z0 * gg - F * np.cos(a)  # paper: − f cos α
    fx, fz = _fd(lambda t: g.project(t, lam, beta, F), theta, 1)
    assert np.abs(printed_x - fx).max() > 10  # mm/rad: far off
    assert np.abs(printed_z - fz).max() > 10
    jx, jz = g.jacobian(theta, lam, beta, F, x0, z0, y)
    assert np.abs(jx[:, 1] - fx).max() < 1e-5


def test_misprint_denominator_of_4_is_wrong():
    rng = np.random.default_rng(5)
    alpha = 0.4
    lam = alpha + rng.uniform(-0.4, 0.4, 10)
    beta = rng.uniform(-0.2, 0.2, 10)
    printed_den = np.sin(alpha) * np.sin(lam) - np.cos(alpha) * np.cos(lam)
    printed_x = F * (np.cos(alpha) * np.sin(lam) - np.sin(alpha) * np.cos(lam)) / printed_den
    x0, z0, _ = g.project((alpha, 0.0, 0.0), lam, beta, F)
    assert np.abs(printed_x - x0).max() > 1.0
    cx, cz, _ = g.convergent_project(alpha, lam, beta, F)
    assert np.allclose(cx, x0, atol=1e-12) and np.allclose(cz, z0, atol=1e-12)


def test_misprint_sign_of_dz_dalpha_in_5_is_wrong():
    alpha, lam, beta = 0.3, np.array([0.5, 0.1, 0.7]), np.array([0.1, -0.15, 0.2])
    x0, z0, _ = g.convergent_project(alpha, lam, beta, F)
    h = 1e-7
    _, zp, _ = g.convergent_project(alpha + h, lam, beta, F)
    _, zm, _ = g.convergent_project(alpha - h, lam, beta, F)
    fd = (zp - zm) / 2 / h
    _, dz = g.convergent_jacobian(alpha, lam, F, x0, z0)
    assert np.allclose(dz, fd, atol=1e-5)
    assert np.abs(x0 * z0 / F - fd).max() > 1.0  # printed "+ x z / f"


def test_misprint_sign_of_second_form_of_6_moves_alpha_away():
    true_alpha, lam, beta = 0.3, np.array([0.5]), np.array([0.12])
    x, z, _ = g.convergent_project(true_alpha, lam, beta, F)
    alpha = true_alpha + 2e-4
    x0, z0, _ = g.convergent_project(alpha, lam, beta, F)
    dx, dz = g.quick_dalpha(alpha, lam, F, x, z, x0, z0)
    printed = F * (z - z0) / (x * z)
    assert abs(alpha + dz[0] - true_alpha) < 1e-6
    assert abs(alpha + dx[0] - true_alpha) < 1e-6
    assert abs(alpha + printed[0] - true_alpha) > 3e-4


def test_exact_derivatives_beat_the_papers_measured_values():
    theta, lam, beta = _scene(7)
    x0, z0, y = g.project(theta, lam, beta, F)
    rng = np.random.default_rng(1)
    xm, zm = x0 + rng.normal(0, 0.05, len(x0)), z0 + rng.normal(0, 0.05, len(z0))
    exact, _ = g.jacobian(theta, lam, beta, F, x0, z0, y)
    approx, _ = g.jacobian(theta, lam, beta, F, xm, zm, y)
    fx, _ = _fd(lambda t: g.project(t, lam, beta, F), theta, 2)
    assert np.abs(exact[:, 2] - fx).max() < 1e-5 < np.abs(approx[:, 2] - fx).max()


# --- Simplified cases (4)–(7) agree with the general model at ω = κ = 0 -------------------------

@pytest.mark.parametrize("seed", range(10))
def test_convergent_formulas_equal_general_model(seed):
    rng = np.random.default_rng(seed)
    alpha = rng.uniform(0, 2 * np.pi)
    lam = alpha + rng.uniform(-0.5, 0.5, 12)
    beta = rng.uniform(-0.3, 0.3, 12)
    x0, z0, y = g.project((alpha, 0.0, 0.0), lam, beta, F)
    cx, cz, _ = g.convergent_project(alpha, lam, beta, F)
    assert np.allclose(cx, x0, atol=1e-11) and np.allclose(cz, z0, atol=1e-11)
    jx, jz = g.jacobian((alpha, 0.0, 0.0), lam, beta, F, x0, z0, y)
    dx, dz = g.convergent_jacobian(alpha, lam, F, cx, cz)
    assert np.allclose(dx, jx[:, 0], atol=1e-9) and np.allclose(dz, jz[:, 0], atol=1e-9)


def test_parallax_formulas():
    rng = np.random.default_rng(2)
    al, ar = 0.2, -0.15
    ll, lr = al + rng.uniform(-0.4, 0.4, 8), ar + rng.uniform(-0.4, 0.4, 8)
    beta = np.zeros(8)
    xl, _, _ = g.project((al, 0, 0), ll, beta, F)
    xr, _, _ = g.project((ar, 0, 0), lr, beta, F)
    assert np.allclose(g.convergent_parallax(ll, al, lr, ar, F), xl - xr, atol=1e-10)
    # (7): base frame normal case α = 0
    xl, _, _ = g.project((0, 0, 0), ll, beta, F)
    xr, _, _ = g.project((0, 0, 0), lr, beta, F)
    assert np.allclose(g.base_normal_parallax(ll, lr, F), xl - xr, atol=1e-10)


def test_base_frame_is_a_shift_of_directions():
    assert g.to_base_frame(100.0, 90.0) == 100.0
    assert g.to_base_frame(100.0, 130.0) == pytest.approx(60.0)
