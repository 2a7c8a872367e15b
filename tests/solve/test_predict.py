"""Predicted positions (§9): (1) at the solution, their σ against Monte Carlo, px ellipses."""

import math

import numpy as np
import pytest

from core.photo import geometry as g
from core.photo.interior import Fiducial, fit_interior
from core.photo.predict import error_ellipse, predict, predict_image
from core.solve.solver import solve_image
from tests.synthetic.synth import image_directions

F = 190.0
TRUTH = np.radians([37.0, 1.2, -0.6])


def _scene(n=8, seed=4):
    rng = np.random.default_rng(seed)
    lam, beta, x, z = image_directions(rng, n + 2, *TRUTH, F)
    return lam, beta, x, z  # the last two are the points to predict


def _interior():
    marks = [(-86, 0), (0, 61), (86, 0), (0, -61), (-84, 59), (84, 59), (84, -59), (-84, -59)]
    p = 0.0212
    fids = [Fiducial(f"F{i}", x, z, 4300 + x / p * (1 - 2e-4) + 0.01 * z / p,
                     3100 - z / p * (1 + 1e-4)) for i, (x, z) in enumerate(marks)]
    return fit_interior("affine", fids, pixel_mm=p)


def test_predictions_are_formula_1_at_the_solution():
    lam, beta, x, z = _scene()
    use = np.r_[np.ones(8, bool), False, False]
    r = solve_image(lam, beta, x, z, F, use=use)
    p = predict_image(r, lam, beta)
    angles = np.radians([r.alpha_deg, r.omega_deg, r.kappa_deg])
    x0, z0, _ = g.project(angles, np.radians(lam), np.radians(beta), F)
    np.testing.assert_allclose(p.x0, x0, atol=1e-12)
    np.testing.assert_allclose(p.z0, z0, atol=1e-12)
    np.testing.assert_allclose(p.x0, r.points.x0, atol=1e-9)  # used and excluded alike
    np.testing.assert_allclose(p.sigma_x0, r.points.sigma_x0, rtol=1e-9)
    # the excluded points land where the truth puts them, within a few σ
    assert np.all(np.abs(p.x0[8:] - x[8:]) < 1e-6)


def test_prediction_covariance_is_j_sigma_jt():
    lam, beta, *_ = _scene()
    cov = np.diag([1e-10, 2e-10, 4e-10])
    p = predict(TRUTH, np.radians(lam), np.radians(beta), F, cov)
    x0, z0, ys = g.project(TRUTH, np.radians(lam), np.radians(beta), F)
    jx, jz = g.jacobian(TRUTH, np.radians(lam), np.radians(beta), F, x0, z0, ys)
    assert p.sigma_x0 == pytest.approx(np.sqrt(np.einsum("ni,ij,nj->n", jx, cov, jx)))
    assert p.cov[:, 0, 1] == pytest.approx(np.einsum("ni,ij,nj->n", jx, cov, jz))


def test_sigma_of_predictions_against_monte_carlo():
    """2000 re-solves with fresh image noise: the spread of the predicted x°, z°, u°, v° of the
    two points left out is what σ0²Q says, within 5 %."""
    lam, beta, x, z = _scene()
    x_true, z_true, _ = g.project(TRUTH, np.radians(lam), np.radians(beta), F)
    use = np.r_[np.ones(8, bool), False, False]
    ior = _interior()
    sigma = 0.008  # mm
    rng = np.random.default_rng(9)
    trials = 2000
    pred = np.empty((trials, 4, 2))
    var = np.zeros((4, 2))
    for t in range(trials):
        xn = x_true + rng.normal(0, sigma, len(x))
        zn = z_true + rng.normal(0, sigma, len(z))
        r = solve_image(lam, beta, xn, zn, F, use=use)
        p = predict_image(r, lam[8:], beta[8:], interior=ior)
        pred[t] = np.array([p.x0, p.z0, p.u0, p.v0])
        var += np.array([p.sigma_x0, p.sigma_z0, p.sigma_u0, p.sigma_v0]) ** 2
    predicted = np.sqrt(var / trials)  # σ0 varies from trial to trial; its square is unbiased
    empirical = pred.std(axis=0, ddof=1)
    np.testing.assert_allclose(empirical, predicted, rtol=0.05)
    assert predicted[2].min() > 0.05  # px: a spread that the test can see


def test_error_ellipse_against_eigenvalues():
    rng = np.random.default_rng(2)
    a = rng.normal(size=(50, 2, 2))
    cov = a @ a.transpose(0, 2, 1)
    major, minor, angle = error_ellipse(cov)
    for k in range(50):
        w, v = np.linalg.eigh(cov[k])
        assert major[k] == pytest.approx(math.sqrt(w[1])) and minor[k] == pytest.approx(
            math.sqrt(max(w[0], 0)), abs=1e-12)
        direction = np.array([math.cos(math.radians(angle[k])), math.sin(math.radians(angle[k]))])
        assert abs(direction @ v[:, 1]) == pytest.approx(1.0)
        assert -90.0 < angle[k] <= 90.0


def test_convergent_model_predicts_with_its_one_angle():
    lam, beta, x, z = _scene()
    x0, z0, _ = g.project(np.radians([37.0, 0, 0]), np.radians(lam), np.radians(beta), F)
    rng = np.random.default_rng(1)
    r = solve_image(lam, beta, x0 + rng.normal(0, 0.005, 10), z0 + rng.normal(0, 0.005, 10), F,
                    model="convergent")
    assert r.cov[1:, :].max() == 0 and r.cov[0, 0] > 0
    p = predict_image(r, lam, beta)
    # only α moves the point: σx° = |∂x/∂α| σα, with ∂x/∂α = −f sec²(λ − α) (5)
    dx = -F / np.cos(np.radians(lam - r.alpha_deg)) ** 2
    np.testing.assert_allclose(p.sigma_x0, np.abs(dx) * math.sqrt(r.cov[0, 0]), rtol=1e-9)


def test_points_behind_the_camera_get_no_prediction():
    p = predict(TRUTH, np.radians([37.0, 217.0]), np.radians([0.0, 0.0]), F, np.eye(3) * 1e-10)
    assert p.ahead.tolist() == [True, False] and np.isnan(p.x0[1]) and np.isnan(p.sigma_x0[1])
