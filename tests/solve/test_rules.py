"""The rules the README states, each held at its boundary: a test here fails when a rule changes.

- outliers: |w| > 3.29 (α0 = 0.001, two-sided), so 3.28 is kept and 3.30 is flagged;
- forward intersection: rays under 0.5° apart give no coordinates (0.49° refused, 0.51° kept);
- angles: a bare number is decimal degrees in the deg and DMS modes, gon in the gon mode.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from core.base.angles import parse_angle
from core.photo import geometry as g
from core.photo.intersect import OK, PARALLEL, intersect, project
from core.solve.solver import solve_image
from tests.synthetic.synth import synthetic_image

SIGMA_UM = 5.0


def _w_of_blunder(lam, beta, x, z, delta):
    xb = x.copy()
    xb[4] += delta
    r = solve_image(lam, beta, xb, z, 190.0, sigma_xz_um=SIGMA_UM)
    return r, float(r.points.w_x[4])


def _blunder_giving(w_target):
    """The exact data of a seeded image with a blunder on point 5 whose w_x is ``w_target``
    (found by the secant method: w is nearly linear in the blunder)."""
    (lam, beta, x, z), _ = synthetic_image(6, 12, sigma_xz_um=0.0, sigma_dir_arcsec=0.0)
    d0, d1 = 0.01, 0.03
    w0, w1 = _w_of_blunder(lam, beta, x, z, d0)[1], _w_of_blunder(lam, beta, x, z, d1)[1]
    for _ in range(30):
        d0, d1, w0 = d1, d1 + (w_target - w1) * (d1 - d0) / (w1 - w0), w1
        r, w1 = _w_of_blunder(lam, beta, x, z, d1)
        if abs(w1 - w_target) < 1e-6:
            return r
    raise AssertionError("the secant did not reach the w asked for")


@pytest.mark.parametrize("w, flagged", [(3.28, False), (3.289, False), (3.291, True),
                                        (3.30, True), (-3.30, True), (-3.28, False)])
def test_outlier_rule_is_w_beyond_3_29(w, flagged):
    r = _blunder_giving(w)
    assert float(r.points.w_x[4]) == pytest.approx(w, abs=1e-5)
    assert bool(r.points.outlier[4]) is flagged
    assert ("5" in r.outliers) is flagged


def _pair_at_angle(gamma_deg):
    """A point on the normal through the middle of a 250 m base, seen under ``gamma_deg``."""
    base = 250.0
    depth = base / 2 / math.tan(math.radians(gamma_deg) / 2)
    sl, sr = np.zeros(3), np.array([base, 0.0, 0.0])
    m = g.rotation(0.0, 0.0, 0.0)  # both axes north, normal to the base
    p = np.array([[base / 2, depth, 0.0]])  # at the cameras' height: γ exactly as asked
    xl, zl, _ = project(m, 190.0, sl, p)
    xr, zr, _ = project(m, 190.0, sr, p)
    return intersect(sl, m, 190.0, sr, m, 190.0, np.column_stack([xl, zl, xr, zr]))


@pytest.mark.parametrize("gamma, status", [(0.49, PARALLEL), (0.499, PARALLEL), (0.501, OK),
                                           (0.51, OK)])
def test_rays_under_half_a_degree_give_no_coordinates(gamma, status):
    res = _pair_at_angle(gamma)
    assert res.gamma_deg[0] == pytest.approx(gamma, abs=1e-9)
    assert res.status[0] == status
    assert np.isnan(res.p[0]).all() == (status != OK)


@pytest.mark.parametrize("text, unit, deg", [("330.5", "dms", 330.5), ("330.5", "deg", 330.5),
                                             ("330,5", "dms", 330.5), ("330 30", "dms", 330.5),
                                             ("330°30'", "dms", 330.5), ("330.5", "gon", 297.45)])
def test_a_bare_number_is_decimal_degrees_except_in_gon(text, unit, deg):
    assert parse_angle(text, unit) == pytest.approx(deg, abs=1e-12)
