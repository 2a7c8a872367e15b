"""The results are typed columns: a field per column, arrays of one length with the dtypes the
docstrings state, statuses as enums, and a DataFrame only when asked for (``to_frame``)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from core.base.vocab import SolveStatus
from core.run.pipeline import solve_fieldbook
from core.solve.object_points import ObjectPoints, PointKind, PointStatus
from core.solve.points import ImagePoints, Parallax
from core.solve.solver import solve_image
from tests.synthetic.synth import synthetic_image, synthetic_pair
from tests.synthetic.synth_objects import objects_pair
from tests.synthetic.synth_plate import scanned_pair

ROOT = Path(__file__).resolve().parents[2]


def test_an_images_points_are_arrays_of_one_length_with_their_dtypes():
    sol = solve_fieldbook(synthetic_pair(3, 15)[0])
    r = sol.images["L"]
    assert r.status is SolveStatus.CONVERGED
    p = r.points
    assert isinstance(p, ImagePoints) and len(p) == 15
    for name in ("x", "z", "x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z", "sigma_x0",
                 "u", "v"):
        assert getattr(p, name).dtype == np.float64 and getattr(p, name).shape == (15,)
    for name in ("used", "outlier", "measured", "one_image"):
        assert getattr(p, name).dtype == bool and getattr(p, name).shape == (15,)
    assert p.u0 is None and p.v_lambda_arcsec is None  # no interior orientation, not combined
    np.testing.assert_array_equal(p.v_x, p.x0 - p.x)


def test_the_dataframe_has_a_column_per_field_present_in_the_fields_order():
    r = solve_fieldbook(synthetic_pair(3, 15)[0]).images["L"]
    frame = r.points.to_frame()
    assert list(frame.columns) == list(r.points.arrays())
    assert "u0" not in frame.columns and frame["point"].tolist() == r.points.point.tolist()
    assert list(frame.index) == list(range(15))
    scanned = solve_fieldbook(scanned_pair(4, 12)[0]).images["L"]
    assert {"u0", "v0", "ellipse_a_px"} <= set(scanned.points.to_frame().columns)


def test_take_and_records_give_those_rows_as_plain_values():
    p = solve_image(*synthetic_image(1, 8)[0], 190.0).points
    some = p.take(np.array([True, False] * 4))
    assert len(some) == 4 and some.point.tolist() == p.point[::2].tolist()
    row = some.records()[1]
    assert row["point"] == p.point[2] and type(row["x"]) is float and type(row["used"]) is bool
    assert p.take(np.array([], dtype=int)).records() == []


def test_parallaxes_and_object_points_are_typed_too():
    sol = solve_fieldbook(objects_pair(2, n_new=3)[0])
    par = sol.parallax
    assert isinstance(par, Parallax) and len(par) == len(par.to_frame())
    np.testing.assert_array_equal(par.v_p, par.p0 - par.p)
    obj = sol.objects.points
    assert isinstance(obj, ObjectPoints) and obj.E.dtype == np.float64
    assert all(isinstance(s, PointStatus) for s in obj.status)
    assert set(obj.kind) <= set(PointKind) and obj.ok.dtype == bool and obj.ok.all()
    assert obj.outlier is None and "outlier" not in obj.to_frame().columns  # separate
    assert isinstance(obj.to_frame(), pd.DataFrame)


def test_a_status_is_written_as_its_text():
    sol = solve_fieldbook(objects_pair(2, n_new=3)[0])
    from core.run.serialize import solution_to_dict

    doc = json.loads(json.dumps(solution_to_dict(sol)))
    assert {p["status"] for p in doc["object_points"]} == {"ok"}
    assert {p["kind"] for p in doc["object_points"]} <= {"control", "new"}


def test_solving_and_writing_the_json_never_load_pandas():
    code = (
        "import sys\n"
        "from core.run.pipeline import solve_fieldbook\n"
        "from core.run.serialize import solution_to_dict\n"
        "from core.run import io\n"
        "from app.textsummary import summary\n"
        f"fb = io.load({str(ROOT / 'resources/samples/survey_pair.csv')!r})\n"
        "sol = solve_fieldbook(fb)\n"
        "solution_to_dict(sol); summary(fb, sol); sol.parallax\n"
        "print('pandas' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True)
    assert out.stdout.strip() == "False"
