"""Forward intersection (§10): the normal case, an independent implementation, Monte Carlo."""

import math

import numpy as np
import pytest
from scipy.optimize import least_squares

from core.book.stations import EARTH_RADIUS
from core.photo import adjust
from core.photo import intersect as ix
from core.photo.geometry import rotation
from core.run.pipeline import solve_fieldbook
from core.solve.objects import object_points
from core.solve.solver import solve_image
from tests.synthetic.synth_objects import objects_pair, scene

F = 190.0


def test_normal_case_is_the_parallax_formula():
    # Base along E (azimuth 90°), both axes north (α = 0), ω = κ = 0: Y = B f/p, X = B x_L/p …
    rng = np.random.default_rng(3)
    b = 64.0
    n = 200
    pts = np.column_stack([rng.uniform(-300, 300, n), rng.uniform(150, 2500, n),
                           rng.uniform(-40, 90, n)])
    m = rotation(0.0, 0.0, 0.0)
    sl, sr = np.zeros(3), np.array([b, 0.0, 0.0])
    xl, zl = F * pts[:, 0] / pts[:, 1], F * pts[:, 2] / pts[:, 1]
    xr, zr = F * (pts[:, 0] - b) / pts[:, 1], F * pts[:, 2] / pts[:, 1]
    p = xl - xr
    res = ix.intersect(sl, m, F, sr, m, F, np.column_stack([xl, zl, xr, zr]))
    assert (res.status == ix.OK).all()
    expect = np.column_stack([b * xl / p, b * F / p, b * zl / p])
    scale = np.linalg.norm(expect, axis=1)[:, None]
    assert np.abs((res.p - expect) / scale).max() < 1e-9
    assert np.abs(res.resid).max() < 1e-9  # exact data: nothing left over


def _rot(alpha, omega, kappa):
    """§2 written out: M = R_y(κ)·R_x(ω)·R_z(α), elementary matrices of the test's own."""
    ca, sa, co, so, ck, sk = (math.cos(alpha), math.sin(alpha), math.cos(omega),
                              math.sin(omega), math.cos(kappa), math.sin(kappa))
    rz = np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, co, so], [0, -so, co]])
    ry = np.array([[ck, 0, sk], [0, 1, 0], [-sk, 0, ck]])
    return ry @ rx @ rz


def _img(theta, s, p, f):
    v = _rot(*theta) @ (p - s)
    return np.array([f * v[0] / v[1], f * v[2] / v[1]])


def _orientation_cov(obs, theta0, f):
    """σ0²Q of one image by scipy's least_squares on its control points (independent of core)."""
    def res(th):
        lam, beta = np.radians(obs.lam), np.radians(obs.beta)
        d = np.column_stack([np.sin(lam), np.cos(lam), np.tan(beta)])
        v = d @ _rot(*th).T
        return np.concatenate([f * v[:, 0] / v[:, 1] - obs.x, f * v[:, 2] / v[:, 1] - obs.z])

    fit = least_squares(res, theta0, xtol=1e-15, ftol=1e-15, gtol=1e-15)
    dof = len(fit.fun) - 3
    return fit.x, (fit.fun @ fit.fun / dof) * np.linalg.inv(fit.jac.T @ fit.jac)


def test_general_pair_at_1_to_3_km_against_an_independent_implementation():
    fb, truth = objects_pair(7, n_dir=9, n_coord=3, n_new=6)
    obs, _ = fb.observations()
    sol = solve_fieldbook(fb)
    assert sol.success
    res = sol.objects.points.to_frame().set_index("point")
    st = sol.objects.stations
    k = 0.13
    sigma = fb.settings.sigma_xz_um / 1000.0
    th, cov = {}, {}
    for s in ("L", "R"):
        r = sol.images[s]
        th[s], cov[s] = _orientation_cov(obs[s], np.radians([r.alpha_deg, r.omega_deg,
                                                              r.kappa_deg]), F)
    cov6 = np.zeros((6, 6))
    cov6[:3, :3], cov6[3:, 3:] = cov["L"], cov["R"]
    tables = {s: fb.observations()[0][s] for s in ("L", "R")}
    xz = {s: {} for s in ("L", "R")}
    for s in ("L", "R"):
        t = fb.stations[s]
        for name, x, z in zip(t.cells("point"), t.cells("x"), t.cells("z"), strict=True):
            xz[s][name] = np.array([float(x), float(z)])
    checked = 0
    for name in truth["points"]:
        meas = np.concatenate([xz["L"][name], xz["R"][name]])

        def f4(p, th_=th, meas_=meas):
            return np.concatenate([_img(th_["L"], st.L, p, F), _img(th_["R"], st.R, p, F)]) - meas_

        start = np.array(truth["points"][name]) + 50.0  # anywhere near: least_squares finds it
        fit = least_squares(f4, start, xtol=1e-15, ftol=1e-15, gtol=1e-15, x_scale=100.0)
        d = [np.hypot(*(fit.x - st[s])[:2]) for s in ("L", "R")]
        h = fit.x[2] + sum((1 - k) * di ** 2 / (2 * EARTH_RADIUS) for di in d) / 2
        row = res.loc[name]
        assert row["status"] == "ok"
        # Both sides stop their iterations near 1e-10 rad (least_squares on the orientation
        # here, Gauss–Newton there): 1e-9 of the distance, a millionth of any σ of a point.
        tol = 1e-9 * max(d)
        assert abs(row["E"] - fit.x[0]) < tol and abs(row["N"] - fit.x[1]) < tol
        assert abs(row["H"] - h) < tol
        a = fit.jac
        q = np.linalg.inv(a.T @ a)
        eps = 1e-7
        bm = np.zeros((4, 6))
        for j in range(6):
            dt = {s: th[s].copy() for s in th}
            dt["L" if j < 3 else "R"][j % 3] += eps
            bm[:, j] = (f4(fit.x, dt) - f4(fit.x)) / eps
        g = q @ a.T
        tot = g @ (sigma ** 2 * np.eye(4) + bm @ cov6 @ bm.T) @ g.T
        for j, c in enumerate("ENH"):
            assert row[f"sigma_image_{c}"] == pytest.approx(sigma * math.sqrt(q[j, j]), rel=1e-5)
            assert row[f"sigma_{c}"] == pytest.approx(math.sqrt(tot[j, j]), rel=1e-4)
        assert np.array([row[c] for c in ("v_xL_um", "v_zL_um", "v_xR_um", "v_zR_um")]) == \
            pytest.approx(fit.fun * 1000, abs=1e-4)
        assert row["ellipse_a"] >= row["ellipse_b"] > 0
        checked += 1
    assert checked == 18
    # and the points are where the scene put them, within a few σ
    for name, p in truth["points"].items():
        row = res.loc[name]
        assert abs(row["N"] - p[1]) < 5 * row["sigma_N"] + 0.01
        assert abs(row["H"] - p[2]) < 5 * row["sigma_H"] + 0.01
    assert len(tables) == 2


def test_ellipse_axes_and_azimuth():
    cov = np.zeros((2, 3, 3))
    cov[0, :2, :2] = [[4.0, 0.0], [0.0, 1.0]]  # long along E
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    r = np.array([[c, -s], [s, c]])  # E–N turned 30° counter-clockwise: azimuth 60°
    cov[1, :2, :2] = r @ np.diag([9.0, 0.25]) @ r.T
    a, b, az = ix.ellipse(cov)
    assert a == pytest.approx([2.0, 3.0]) and b == pytest.approx([1.0, 0.5])
    assert az == pytest.approx([90.0, 60.0])


def _new_points_scene(seed=5, n_ctrl=10, n_new=4):
    pts, st, ang, m = scene(seed, n_ctrl + n_new, curvature=False)
    theta = {s: np.radians(ang[s]) for s in ("L", "R")}
    exact = {}
    for s in ("L", "R"):
        v = (pts - st[s]) @ m[s].T
        exact[s] = (F * v[:, 0] / v[:, 1], F * v[:, 2] / v[:, 1])
    return pts, st, theta, m, exact


def test_image_sigma_matches_monte_carlo():
    pts, st, theta, m, exact = _new_points_scene()
    sigma = 0.005
    p = pts[-1]
    obs0 = np.array([exact["L"][0][-1], exact["L"][1][-1], exact["R"][0][-1],
                     exact["R"][1][-1]])
    trials = 4000
    rng = np.random.default_rng(11)
    noisy = obs0 + rng.normal(0, sigma, (trials, 4))
    res = ix.intersect(st.L, m["L"], F, st.R, m["R"], F, noisy)
    assert (res.status == ix.OK).all()
    one = ix.intersect(st.L, m["L"], F, st.R, m["R"], F, obs0[None])
    assert np.abs(one.p[0] - p).max() < 1e-6
    s_img, _ = ix.covariances(one.a, sigma)
    mc = res.p.std(axis=0, ddof=1)
    assert mc == pytest.approx(np.sqrt(np.diag(s_img[0])), rel=0.05)


def test_total_sigma_matches_monte_carlo_with_reoriented_images():
    # Each trial re-orients both images from noisy control points, then intersects noisy new
    # points: the spread must be Σ_total = G(σ²I + BΣ_θBᵀ)Gᵀ with Σ_θ = σ²Q.
    n_ctrl, n_new = 8, 3
    pts, st, theta, m, exact = _new_points_scene(9, n_ctrl, n_new)
    sigma = 0.005
    dirs = {}
    for s in ("L", "R"):
        rel = pts[:n_ctrl] - st[s]
        dirs[s] = (np.degrees(np.arctan2(rel[:, 0], rel[:, 1])),
                   np.degrees(np.arctan2(rel[:, 2], np.hypot(rel[:, 0], rel[:, 1]))))
    q = {}
    for s in ("L", "R"):  # Q from exact data (σ0 ≈ 0 then, so take it from one noisy solve)
        r = solve_image(*dirs[s], exact[s][0][:n_ctrl] + 1e-4, exact[s][1][:n_ctrl] - 1e-4, F)
        sig = np.array([r.sigma_arcsec[k] for k in ("alpha", "omega", "kappa")]) / 206264.806
        q[s] = np.outer(sig, sig) * r.corr / r.sigma0_mm ** 2
    cov6 = np.zeros((6, 6))
    cov6[:3, :3], cov6[3:, 3:] = sigma ** 2 * q["L"], sigma ** 2 * q["R"]
    new = slice(n_ctrl, n_ctrl + n_new)
    obs0 = np.column_stack([exact["L"][0][new], exact["L"][1][new], exact["R"][0][new],
                            exact["R"][1][new]])
    one = ix.intersect(st.L, m["L"], F, st.R, m["R"], F, obs0)
    b = np.zeros((n_new, 4, 6))
    b[:, 0:2, 0:3] = ix.image_design(theta["L"], F, st.L, one.p)
    b[:, 2:4, 3:6] = ix.image_design(theta["R"], F, st.R, one.p)
    s_img, s_tot = ix.covariances(one.a, sigma, b, cov6)
    rng = np.random.default_rng(2)
    trials = 2000
    names, use = np.arange(n_ctrl).astype(str).astype(object), np.ones(n_ctrl, bool)
    rad = {s: np.radians(dirs[s]) for s in ("L", "R")}
    out = np.empty((trials, n_new, 3))
    for t in range(trials):
        mm = {}
        for s in ("L", "R"):  # the solver's kernel: solve_image's tables would cost 10× more
            blk = adjust.Block(s, names, *rad[s], exact[s][0][:n_ctrl] +
                               rng.normal(0, sigma, n_ctrl), exact[s][1][:n_ctrl] +
                               rng.normal(0, sigma, n_ctrl), use, F)
            fit = adjust.adjust([blk], "general", sigma)
            assert fit.status == adjust.CONVERGED
            mm[s] = rotation(*fit.theta)
        noisy = obs0 + rng.normal(0, sigma, obs0.shape)
        out[t] = ix.intersect(st.L, mm["L"], F, st.R, mm["R"], F, noisy).p
    mc = out.std(axis=0, ddof=1)
    pred = np.sqrt(np.diagonal(s_tot, axis1=1, axis2=2))
    assert mc == pytest.approx(pred, rel=0.05)
    # the orientation matters here: the total is clearly more than the image part alone
    assert (pred > 1.05 * np.sqrt(np.diagonal(s_img, axis1=1, axis2=2))).any()


def test_nearly_parallel_rays_and_points_behind_are_named_without_coordinates():
    m = rotation(0.0, 0.0, 0.0)
    sl, sr = np.zeros(3), np.array([10.0, 0.0, 0.0])
    far = np.array([0.0, 5000.0, 0.0])  # 10 m base at 5 km: 0.11°
    xl, xr = F * far[0] / far[1], F * (far[0] - 10) / far[1]
    behind = [5.0, 0.0, 30.0, 0.0]  # x_L < x_R: the rays meet behind the cameras
    ok = [F * 5 / 100, 0.0, F * -5 / 100, 0.0]
    res = ix.intersect(sl, m, F, sr, m, F, np.array([[xl, 0.0, xr, 0.0], behind, ok,
                                                     [np.nan, 0, 0, 0]]))
    assert list(res.status) == [ix.PARALLEL, ix.BEHIND, ix.OK, ix.NOT_FINITE]
    assert np.isnan(res.p[[0, 1, 3]]).all()
    assert res.p[2] == pytest.approx([5.0, 100.0, 0.0])


def test_object_points_of_a_pair_with_the_base_by_length_and_azimuth():
    fb, truth = objects_pair(4, by_base=True)
    sol = solve_fieldbook(fb)
    assert sol.objects is not None
    st = sol.objects.stations
    assert st.L == pytest.approx([0, 0, 0])
    shift = np.array(truth["stations"]["L"])
    for r in sol.objects.points.to_frame().to_dict("records"):
        p = np.array(truth["points"][r["point"]]) - shift
        assert abs(r["N"] - p[1]) < 5 * r["sigma_N"] + 0.05


def test_object_points_of_a_book_without_stations_is_none():
    from tests.synthetic.synth import synthetic_pair

    fb, _ = synthetic_pair(3, 8)
    sol = solve_fieldbook(fb)
    assert sol.objects is None
    assert object_points(fb, sol) is None


def test_base_frame_gives_the_same_object_points_as_the_azimuth_frame():
    fb, _ = objects_pair(6)
    az = solve_fieldbook(fb).objects.points.to_frame().set_index("point")
    fb.settings.frame = "base"
    base = solve_fieldbook(fb)
    assert base.success and base.frame == "base"
    pts = base.objects.points.to_frame().set_index("point")
    for c in ("E", "N", "H", "sigma_E", "sigma_N", "sigma_H"):
        assert np.allclose(pts[c], az[c], rtol=1e-9, atol=1e-7), c


def test_convergent_and_uniform_models_carry_their_one_angle_into_sigma():
    # ω = κ = 0 in the scene, so the simplified models fit; their σ has only α in it.
    flat = {"L": (6.0, 0.0, 0.0), "R": (6.0, 0.0, 0.0)}
    for model in ("convergent", "uniform"):
        fb, truth = objects_pair(8, angles=flat, sigma_dir_arcsec=1.0)
        fb.settings.model = model
        sol = solve_fieldbook(fb)
        assert sol.success, model
        pts = sol.objects.points.to_frame().set_index("point")
        assert (pts["sigma_N"] >= pts["sigma_image_N"]).all()
        assert (pts["sigma_N"] > pts["sigma_image_N"] * 1.0001).any()
        for name, p in truth["points"].items():
            assert abs(pts.loc[name, "N"] - p[1]) < 5 * pts.loc[name, "sigma_N"] + 0.05
