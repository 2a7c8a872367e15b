"""How much work finding the marks takes (§12): a 15-Mpx plate in ≤ 2 × its decode + 0.4 s a
mark. The corner model's fit is counted in evaluations (not timed: the machine is shared)."""

import math

import numpy as np

import core.marks.shapes as shapes
from core.marks.locate import corner_fit
from tests.test_marks_locate import _mark


def test_a_corner_fit_evaluates_the_error_function_a_few_dozen_times_a_pixel(monkeypatch):
    """Its Jacobian is exact: one evaluation of the model per step, not eleven by differences
    (which cost 700 evaluations of Φ a pixel and 70–110 ms a mark)."""
    img = _mark("corner", 60.3, 59.6, quadrant=2, noise=2.0, seed=5)
    calls = []
    real = shapes.ndtr

    def counted(z):
        calls.append(np.size(z))
        return real(z)

    monkeypatch.setattr(shapes, "ndtr", counted)
    got = corner_fit(img, 61.5, 58.0, 20.0, 4.0, 2)
    assert got is not None and math.hypot(got.u - 60.3, got.v - 59.6) < 0.05
    window = (2 * (math.ceil(1.3 * 20.0) + 3) + 1) ** 2
    assert sum(calls) / window < 100, sum(calls) / window
