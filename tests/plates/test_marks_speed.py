"""How much work finding the marks takes (§12): a 15-Mpx plate in ≤ 2 × its decode + 0.4 s a
mark. The corner model's fit is counted in evaluations (not timed: the machine is shared); the
whole search is timed in CPU seconds, best of two, against half its budget."""

import math
import time

import numpy as np
import pytest

import core.photo.marks.shapes as shapes
from core.photo.interior import Fiducial
from core.photo.marks.find import find_marks
from core.photo.marks.locate import corner_fit
from tests.plates.test_marks_locate import _mark
from tests.synthetic.marks_synth import SCAN_MM, render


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


@pytest.fixture(scope="module")
def corner_plate():
    pitch = math.sqrt(SCAN_MM[0] * SCAN_MM[1] / 15e6)
    plate = render(3, kind="corner", pitch=pitch, blur=0.8, structure=False, turn_deg=2.5,
                   shift=(100.0, -60.0))
    return plate, [Fiducial(n, x, z) for n, (x, z) in plate.layout.items()]


def test_a_15_mpx_plate_of_corner_marks_takes_under_half_its_budget(corner_plate):
    """The slowest plates of the bench (corners: four turns of every template). The budget for
    an array already decoded is 0.4 s a mark; half of it leaves room for a loaded machine."""
    plate, layout = corner_plate
    cpu = []
    for _ in range(2):
        c = time.process_time()
        res = find_marks(plate.image, layout, plate.pitch)
        cpu.append(time.process_time() - c)
    assert res.all_found
    budget = 0.4 * len(layout)
    assert min(cpu) < 0.5 * budget, (cpu, budget)
