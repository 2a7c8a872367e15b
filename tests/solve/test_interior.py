"""Interior orientation (§9): pixel ↔ mm round trips, fits held to an independent least
squares, the projective fit's residuals minimal, and the named errors."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import least_squares

from core.photo.interior import (
    MODELS,
    DuplicateMarkError,
    Fiducial,
    InteriorError,
    TooFewMarksError,
    fit_interior,
)

PITCH = 0.0211667  # 1200 dpi
# Eight marks of a 13×18 plate: the corners and the middles of the sides (mm).
MARKS = np.array([[-85.0, -60.0], [0.0, -62.0], [85.0, -60.0], [87.0, 0.0], [85.0, 60.0],
                  [0.0, 62.0], [-85.0, 60.0], [-87.0, 0.0]])


def _true_map(x, z, projective=False):
    """mm → px of a scan slightly rotated, with a film shrinkage that differs in x and z."""
    sx, sz, rot, shear = PITCH * (1 - 300e-6), PITCH * (1 + 150e-6), 0.004, 0.0008
    a = np.array([[sx * math.cos(rot), -sz * math.sin(rot + shear)],
                  [sx * math.sin(rot), sz * math.cos(rot + shear)]])
    h = np.eye(3)
    h[:2, :2] = a
    h[:2, 2] = [0.3, -0.2]
    h = h @ np.diag([1.0, -1.0, 1.0])  # v runs down
    h[:2, 2] -= h[:2, :2] @ [4300.0, 3100.0]
    if projective:
        h[2, :2] = [3e-7, -2e-7]
    hinv = np.linalg.inv(h)  # px → mm; the returned map is mm → px
    w = hinv[2, 0] * x + hinv[2, 1] * z + hinv[2, 2]
    return ((hinv[0, 0] * x + hinv[0, 1] * z + hinv[0, 2]) / w,
            (hinv[1, 0] * x + hinv[1, 1] * z + hinv[1, 2]) / w)


def _fiducials(noise_px=0.3, seed=1, projective=False, marks=MARKS):
    rng = np.random.default_rng(seed)
    u, v = _true_map(marks[:, 0], marks[:, 1], projective)
    u = u + rng.normal(0, noise_px, len(u))
    v = v + rng.normal(0, noise_px, len(v))
    return [Fiducial(f"F{i + 1}", *marks[i], u[i], v[i]) for i in range(len(marks))]


def _arrays(fids):
    return (np.array([f.x_mm for f in fids]), np.array([f.z_mm for f in fids]),
            np.array([f.u_px for f in fids]), np.array([f.v_px for f in fids]))


def _fit(model, fids):
    if model == "pitch":
        return fit_interior("pitch", fids, pixel_mm=PITCH, principal_px=(4300.0, 3100.0))
    return fit_interior(model, fids, pixel_mm=PITCH)


@settings(max_examples=60, deadline=None)
@given(model=st.sampled_from(MODELS),
       u=st.floats(-2000, 12000), v=st.floats(-2000, 9000))
def test_pixel_mm_round_trip_for_every_model(model, u, v):
    r = _fit(model, _fiducials(projective=True))
    x, z = r.to_mm(np.array([u]), np.array([v]))
    uu, vv = r.to_px(x, z)
    assert uu[0] == pytest.approx(u, abs=1e-6) and vv[0] == pytest.approx(v, abs=1e-6)
    xx, zz = r.to_mm(uu, vv)
    assert xx[0] == pytest.approx(x[0], abs=1e-9) and zz[0] == pytest.approx(z[0], abs=1e-9)


@pytest.mark.parametrize("model", MODELS)
def test_jacobian_against_finite_differences(model):
    r = _fit(model, _fiducials(projective=True))
    u, v = np.array([100.0, 4000.0, 7900.0]), np.array([200.0, 3000.0, 5800.0])
    j = r.jacobian(u, v)
    h = 1e-3
    for k, (du, dv) in enumerate(((h, 0.0), (0.0, h))):
        xp, zp = r.to_mm(u + du, v + dv)
        xm, zm = r.to_mm(u - du, v - dv)
        np.testing.assert_allclose(j[:, 0, k], (xp - xm) / (2 * h), rtol=1e-7, atol=1e-12)
        np.testing.assert_allclose(j[:, 1, k], (zp - zm) / (2 * h), rtol=1e-7, atol=1e-12)
    x, z = r.to_mm(u, v)
    np.testing.assert_allclose(r.jacobian_px(x, z) @ j, np.broadcast_to(np.eye(2), j.shape),
                               atol=1e-9)


def _independent(model, fids):
    """The same fit by scipy's least_squares on the residuals in mm, from a crude start; u, v in
    thousands of px, or the projective map's tiny last row leaves the problem ill-conditioned."""
    x, z, u, v = _arrays(fids)
    u, v = u / 1000.0, v / 1000.0

    def mapped(p):
        if model == "similarity":
            a, b, tx, tz = p
            return a * u + b * v + tx, b * u - a * v + tz
        if model == "affine":
            return p[0] * u + p[1] * v + p[2], p[3] * u + p[4] * v + p[5]
        w = p[6] * u + p[7] * v + 1.0
        return (p[0] * u + p[1] * v + p[2]) / w, (p[3] * u + p[4] * v + p[5]) / w

    def resid(p):
        xc, zc = mapped(p)
        return np.concatenate([xc - x, zc - z])

    p = PITCH * 1000.0
    start = {"similarity": [p, 0, -90, 65], "affine": [p, 0, -90, 0, -p, 65],
             "projective": [p, 0, -90, 0, -p, 65, 0, 0]}[model]
    sol = least_squares(resid, start, x_scale="jac", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                        method="lm")
    return sol, resid


@pytest.mark.parametrize("model", ["similarity", "affine", "projective"])
def test_fit_equals_an_independent_least_squares(model):
    fids = _fiducials(noise_px=0.5, projective=model == "projective")
    r = fit_interior(model, fids)
    sol, resid = _independent(model, fids)
    v = resid(sol.x) * 1000.0
    ours = r.residuals_um.T.ravel()  # x residuals, then z, as the independent fit orders them
    np.testing.assert_allclose(ours, v, atol=1e-6)
    assert (ours ** 2).sum() <= (v ** 2).sum() * (1 + 1e-10)  # floating-point level
    assert r.sigma0_um == pytest.approx(math.sqrt((v ** 2).sum() / r.dof), rel=1e-9)
    assert r.dof == 16 - {"similarity": 4, "affine": 6, "projective": 8}[model]


def test_projective_residuals_are_minimal():
    """Any small change of the fitted map makes [vv] larger: the fit is the rigorous one, not
    the linear DLT (whose [vv] is larger too)."""
    fids = _fiducials(noise_px=2.0, projective=True)
    x, z, u, v = _arrays(fids)
    r = fit_interior("projective", fids)
    best = float((r.residuals_um ** 2).sum())
    rng = np.random.default_rng(5)
    h = r.H
    for _ in range(200):
        d = np.zeros((3, 3))
        d.ravel()[:8] = rng.normal(0, 1, 8) * np.abs(h.ravel()[:8]) * 1e-6
        hp = h + d
        w = hp[2, 0] * u + hp[2, 1] * v + hp[2, 2]
        xc = (hp[0, 0] * u + hp[0, 1] * v + hp[0, 2]) / w
        zc = (hp[1, 0] * u + hp[1, 1] * v + hp[1, 2]) / w
        assert ((np.concatenate([xc - x, zc - z]) * 1000) ** 2).sum() >= best * (1 - 1e-12)
    # the linear DLT alone (algebraic error) is not the minimum of the true residuals
    a = np.concatenate([np.column_stack([u, v, np.ones(8), np.zeros((8, 3)), -x * u, -x * v]),
                        np.column_stack([np.zeros((8, 3)), u, v, np.ones(8), -z * u, -z * v])])
    p, *_ = np.linalg.lstsq(a, np.concatenate([x, z]), rcond=None)
    w = p[6] * u + p[7] * v + 1
    dlt = np.concatenate([(p[0] * u + p[1] * v + p[2]) / w - x,
                          (p[3] * u + p[4] * v + p[5]) / w - z])
    assert ((dlt * 1000) ** 2).sum() > best


def test_affine_recovers_the_known_shrinkage_and_shear():
    r = fit_interior("affine", _fiducials(noise_px=0.0), pixel_mm=PITCH)
    assert r.scale_x_ppm == pytest.approx(-300.0, abs=0.5)
    assert r.scale_z_ppm == pytest.approx(150.0, abs=0.5)
    assert r.non_orthogonality_deg == pytest.approx(math.degrees(0.0008), abs=1e-6)
    assert r.scale_reference == "pixel_mm"
    assert np.abs(r.residuals_um).max() < 1e-6


@pytest.mark.parametrize("model,need", [("similarity", 2), ("affine", 3), ("projective", 4)])
def test_too_few_marks_is_a_named_error(model, need):
    fids = _fiducials()[: need - 1]
    fids.append(Fiducial("F9", 10.0, 10.0))  # calibrated but not measured: does not count
    with pytest.raises(TooFewMarksError, match=f"at least {need} measured fiducial marks, "
                                               f"there are {need - 1}"):
        fit_interior(model, fids)
    assert fit_interior(model, _fiducials()[:need]).success


def test_a_mark_measured_twice_is_a_named_error():
    fids = _fiducials()
    fids.append(Fiducial("F3", fids[2].x_mm, fids[2].z_mm, fids[2].u_px + 1, fids[2].v_px))
    with pytest.raises(DuplicateMarkError, match="'F3' is measured twice"):
        fit_interior("affine", fids)


def test_pitch_needs_its_pitch_and_principal_point():
    with pytest.raises(InteriorError, match="pixel pitch"):
        fit_interior("pitch", [], pixel_mm=None, principal_px=(1, 2))
    r = fit_interior("pitch", [], pixel_mm=0.02, principal_px=(100.0, 50.0))
    x, z = r.to_mm([110.0], [40.0])
    assert x[0] == pytest.approx(0.2) and z[0] == pytest.approx(0.2)
    with pytest.raises(InteriorError, match="one of"):
        fit_interior("helmert", [])


def test_collinear_marks_are_a_singular_result():
    line = np.array([[-80.0, 0.0], [0.0, 0.0], [80.0, 0.0], [40.0, 0.0]])
    r = fit_interior("affine", _fiducials(marks=line))
    assert not r.success and "line" in r.message
    with pytest.raises(InteriorError):
        r.to_mm([1.0], [1.0])
