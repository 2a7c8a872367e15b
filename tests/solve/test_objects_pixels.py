"""A new point measured only on the scans (u, v; no λ, β, no x, z) is intersected like one
measured in x, z: its u, v go through the plate's interior orientation first."""

from __future__ import annotations

import numpy as np

from core.book.plate import PlateSetup
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth_objects import objects_pair

PITCH = 0.02  # mm per pixel
CENTRE = (4500.0, 3250.0)


def _scanned(fb):
    """The book with a pitch interior orientation on both plates and its new points in u, v."""
    out = fb.copy()
    for st, table in out.stations.items():
        out.plates[st] = PlateSetup(interior="pitch", pixel_mm=PITCH, principal_px=CENTRE)
        interior = out.plates[st].fit()
        new = [i for i, p in enumerate(table.cells("point")) if str(p).startswith("P")]
        for i in new:
            u, v = interior.to_px(float(table.get(i, "x")), float(table.get(i, "z")))
            table.set(i, "u", repr(float(u)))
            table.set(i, "v", repr(float(v)))
            table.set(i, "x", "")
            table.set(i, "z", "")
    return out


def test_new_points_in_pixels_are_intersected_as_in_millimetres():
    fb, truth = objects_pair(seed=4, n_new=4)
    plain = solve_fieldbook(fb).objects.points.to_frame().set_index("point")
    solution = solve_fieldbook(_scanned(fb))
    assert not [str(p) for p in solution.skipped if str(p.point).startswith("P")]
    pix = solution.objects.points.to_frame().set_index("point")
    for name in ("P1", "P2", "P3", "P4"):
        assert pix.loc[name, "kind"] == "new" and pix.loc[name, "status"] == plain.loc[name,
                                                                                        "status"]
        got = pix.loc[name, ["E", "N", "H"]].to_numpy(float)
        assert np.allclose(got, plain.loc[name, ["E", "N", "H"]].to_numpy(float), atol=1e-6)
        sigma = pix.loc[name, ["sigma_E", "sigma_N", "sigma_H"]].to_numpy(float)
        assert np.all(np.abs(got - truth["points"][name]) < 5 * sigma)  # within its precision
