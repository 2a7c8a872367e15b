"""The plate in the field book (§9): keys, u/v columns, unmeasured points, files."""

import json

import numpy as np
import pytest

from core.base.errors import FieldBookError
from core.book.plate import PlateSetup
from core.photo.interior import Fiducial
from core.run import io
from core.run.pipeline import solve_fieldbook

HEAD = """# focal_L: 190
# interior_L: affine
# pixel_mm_L: 0.02
# scan_L: scans/left.tif
# fiducial_L: F1 -80 -60 500 6500
# fiducial_L: F2 80 -60 8500 6500.4
# fiducial_L: F3 80 60 8500.2 500
# fiducial_L: F4 -80 60 499.8 500.1
"""


def _book(tmp_path, rows, head=HEAD):
    p = tmp_path / "plate.csv"
    p.write_text(head + "point,lambda_L,beta_L,x_L,z_L,u_L,v_L\n" + "\n".join(rows) + "\n")
    return io.load(p)


ROWS = ["1,10,1,,,4500,3500", "2,12,2,-5.0,3.0,,", "3,14,0.5,,,", "4,16,1.5,,,6000,1000"]


def test_pixel_rows_get_x_z_from_the_interior_orientation(tmp_path):
    fb = _book(tmp_path, ROWS)
    setup = fb.plates["L"]
    assert setup.interior == "affine" and setup.scan == "scans/left.tif"
    assert setup.pixel_mm == 0.02 and len(setup.fiducials) == 4
    obs, problems = fb.observations()
    assert problems == []
    o = obs["L"]
    r = setup.fit()
    x, z = r.to_mm(np.array([4500.0, 6000.0]), np.array([3500.0, 1000.0]))
    np.testing.assert_allclose(o.x[[0, 3]], x, rtol=0, atol=1e-9)  # mm, to the picometre
    np.testing.assert_allclose(o.z[[0, 3]], z, rtol=0, atol=1e-9)
    assert o.x[1] == -5.0 and np.isnan(o.u[1])
    assert list(o.measured) == [True, True, False, True]
    assert o.interior is not None and o.u[0] == 4500.0


def test_moving_a_fiducial_moves_every_x_z_of_that_plate(tmp_path):
    fb = _book(tmp_path, ROWS)
    before = fb.observations()[0]["L"].x.copy()
    f = fb.plates["L"].fiducials
    f[0] = Fiducial(f[0].name, f[0].x_mm, f[0].z_mm, f[0].u_px + 40.0, f[0].v_px)
    after = fb.observations()[0]["L"].x
    assert after[1] == before[1]  # typed in mm: unchanged
    assert abs(after[0] - before[0]) > 0.03 and abs(after[3] - before[3]) > 0.03
    fb.plates["L"].interior = "similarity"
    assert fb.observations()[0]["L"].x[0] != after[0]


def test_both_pairs_or_pixels_without_interior_are_named_problems(tmp_path):
    fb = _book(tmp_path, ["1,10,1,1.0,2.0,4500,3500", "2,12,2,-5.0,3.0,,"])
    _, problems = fb.observations()
    assert [(p.point, p.column) for p in problems] == [("1", "u")]
    assert "not both" in problems[0].message and "u_L" in str(problems[0])
    fb = _book(tmp_path, ROWS, head="# focal_L: 190\n")
    _, problems = fb.observations()
    assert {(p.point, p.column) for p in problems} == {("1", "u"), ("4", "u")}
    assert "interior orientation of plate L" in problems[0].message


def test_too_few_marks_in_the_book_is_a_problem_of_the_plate(tmp_path):
    head = "\n".join(HEAD.splitlines()[:6]).replace("affine", "projective") + "\n"
    fb = _book(tmp_path, ROWS, head=head)
    _, problems = fb.observations()
    assert problems[0].column == "interior" and "at least 4 measured" in problems[0].message
    with pytest.raises(FieldBookError, match="at least 4"):
        fb.checked_observations("plate.csv")


def test_duplicate_mark_is_a_problem(tmp_path):
    fb = _book(tmp_path, ROWS, head=HEAD + "# fiducial_L: F2 80 -60 8501 6500\n")
    _, problems = fb.observations()
    assert "'F2' is measured twice" in problems[0].message


def test_a_bad_fiducial_line_names_its_line(tmp_path):
    with pytest.raises(FieldBookError, match=r"line 5, header 'fiducial_L'.*NAME X_MM Z_MM"):
        _book(tmp_path, ROWS, head=HEAD.replace("F1 -80 -60 500 6500", "F1 -80 -60 500"))
    with pytest.raises(FieldBookError, match="interior orientation is one of"):
        _book(tmp_path, ROWS, head=HEAD.replace("affine", "helmert"))


def test_unmeasured_points_are_predicted_not_used(tmp_path):
    fb = _book(tmp_path, ROWS + ["5,18,1,7,4,,", "6,13,-1,,,3000,4200"])
    sol = solve_fieldbook(fb)
    p = sol.images["L"].points.to_frame().set_index("point")
    assert not p.loc["3", "used"] and not p.loc["3", "measured"]
    assert np.isfinite(p.loc["3", "x0"]) and np.isnan(p.loc["3", "v_x"])
    assert p.loc["1", "used"] and p.loc["1", "measured"]
    assert sol.images["L"].dof == 2 * 5 - 3


def test_plates_survive_csv_and_project_files(tmp_path):
    fb = _book(tmp_path, ROWS)
    fb.plates["L"].principal_px = (4500.5, 3500.25)
    fb.plates["L"].fiducials.append(Fiducial("F5", 0.0, 65.0))  # calibrated, not yet measured
    io.write_csv(fb, tmp_path / "out.csv")
    back = io.load(tmp_path / "out.csv")
    assert back.plates == fb.plates
    for c in ("x", "z", "u", "v"):
        assert back.stations["L"].column(c) == fb.stations["L"].column(c)
    io.save_project(fb, tmp_path / "p.phototheo")
    proj = io.load(tmp_path / "p.phototheo")
    assert proj.plates == fb.plates
    assert proj.stations["L"].column("u") == fb.stations["L"].column("u")
    assert json.loads((tmp_path / "p.phototheo").read_text())["version"] == io.PROJECT_VERSION


def test_the_finder_s_hints_survive_a_save_and_do_not_stop_a_solution(tmp_path):
    """A book saved by the window (or `solve`) keeps fiducial_mark_S / fiducial_size_S as typed,
    in CSV and project files; a hint the finder would refuse is no error of the book."""
    fb = _book(tmp_path, ROWS)
    fb.plates["L"].hints = {"fiducial_mark": "Cross", "fiducial_size": "1,2"}
    io.write_csv(fb, tmp_path / "out.csv")
    text = (tmp_path / "out.csv").read_text()
    assert "# fiducial_mark_L: Cross" in text and "# fiducial_size_L: 1,2" in text
    assert io.load(tmp_path / "out.csv").plates["L"].hints == fb.plates["L"].hints
    io.save_project(fb, tmp_path / "p.phototheo")
    assert io.load(tmp_path / "p.phototheo").plates == fb.plates
    (tmp_path / "odd.csv").write_text(text.replace("Cross", "star"))
    assert io.load(tmp_path / "odd.csv").plates["L"].hints["fiducial_mark"] == "star"


def test_version_1_project_files_still_open(tmp_path):
    doc = {"format": "phototheo-project", "version": 1, "meta": {}, "settings": {},
           "focal": {"L": 190.0},
           "stations": {"L": [{"point": "1", "lam": "10", "beta": "1", "x": "1", "z": "2",
                               "use": True}]}}
    fb = io.project_from_json(json.dumps(doc))
    assert fb.plates == {} and fb.stations["L"].get(0, "u") == ""
    with pytest.raises(FieldBookError, match="version 3"):
        io.project_from_json(json.dumps(dict(doc, version=3)))


def test_plate_setup_copy_is_independent():
    p = PlateSetup("a.tif", "affine", 0.02, (1.0, 2.0), [Fiducial("F1", 1, 2, 3, 4)])
    q = p.copy()
    q.fiducials.append(Fiducial("F2", 1, 2))
    assert len(p.fiducials) == 1 and q == PlateSetup("a.tif", "affine", 0.02, (1.0, 2.0),
                                                     q.fiducials)


def _plate_messages(tmp_path):
    from core.base.messages import message_of
    from core.photo.interior import InteriorError, fit_interior

    out = []
    fb = _book(tmp_path, ["1,10,1,1.0,2.0,4500,3500", "2,12,2,,,4500,"], head="# focal_L: 190\n")
    out += [p.message for p in fb.observations()[1]]
    for model, fids, kw in [("affine", [Fiducial("A", 0, 0, 1, 1)], {}),
                            ("affine", [Fiducial("A", 0, 0, 1, 1)] * 2, {}),
                            ("affine", [Fiducial("A", 0, float("nan"), 1, 1)], {}),
                            ("pitch", [], {}), ("pitch", [], {"pixel_mm": -1.0}),
                            ("pitch", [], {"pixel_mm": 1.0, "principal_px": (1, float("inf"))}),
                            ("helmert", [], {})]:
        try:
            fit_interior(model, fids, **kw)
        except InteriorError as exc:
            out.append(message_of(exc))
    line = [Fiducial(f"F{i}", 10.0 * i, 0.0, 100.0 * i, 5.0) for i in range(4)]
    for model in ("affine", "projective", "similarity"):
        setup = PlateSetup(None, model, None, None, line if model != "similarity" else line[:1])
        fb = _book(tmp_path, ["1,10,1,,,4500,3500"], head="# focal_L: 190\n")
        fb.plates["L"] = setup
        out += [p.message for p in fb.observations()[1]]
    return out


def test_every_plate_message_reads_in_russian(tmp_path):
    import re

    from core.base.messages import Msg, render

    messages = set(_plate_messages(tmp_path))
    assert len(messages) >= 12
    for text in messages:
        assert isinstance(text, Msg), text
        ru = render(text, "ru")
        assert re.search("[а-яА-Я]", ru), text
        words = re.findall(r"\b[a-zA-Z]{4,}\b", ru.replace("“", " ").replace("”", " "))
        allowed = {"interior", "pixel", "principal", "helmert", "pitch", "similarity", "affine",
                   "projective"}
        assert not [w for w in words if w not in allowed], (text, ru)


def test_rows_of_pixels_only_are_named(tmp_path):
    fb = _book(tmp_path, ["1,10,1,,,4500,3500", ",,,,,4000,3000", "4,12,1,,,4100,"])
    obs, problems = fb.observations()
    where = {(p.row, p.column) for p in problems}
    assert (1, "point") in where and (1, "lam") in where  # u, v alone are no point
    assert (2, "v") in where and "v is empty" in str(problems[-1])
    assert list(obs["L"].rows) == [0]


def test_unmeasured_rows_without_pixel_columns():
    from core.book.fieldbook import FieldBook, Settings, empty_table

    t = empty_table(3).to_frame().drop(columns=["u", "v"])
    for i, r in enumerate([("1", "10", "1", "1.0", "2.0"), ("2", "11", "1", "", ""),
                           ("", "", "", "", "")]):
        for c, val in zip(("point", "lam", "beta", "x", "z"), r, strict=True):
            t.loc[i, c] = val
    t.index = [10, 11, 12]  # a DataFrame whose index is not 0 … n−1 (a library user's)
    obs, problems = FieldBook({"L": t}, {"L": 190.0}, Settings(), {}).observations()
    assert problems == [] and list(obs["L"].measured) == [True, False]  # row 3: empty, no mistake
    assert obs["L"].x[0] == 1.0 and np.isnan(obs["L"].x[1])


def test_xlsx_project_sheet_holds_the_plate(tmp_path):
    import pandas as pd

    table = pd.DataFrame({"point": ["1", "2", "3"], "lambda_L": ["10", "12", "14"],
                          "beta_L": ["1", "2", "0.5"], "u_L": ["4500", "6000", ""],
                          "v_L": ["3500", "1000", ""]})
    lines = [ln[2:].split(": ", 1) for ln in HEAD.splitlines()]
    project = pd.DataFrame(lines, columns=["key", "value"])
    path = tmp_path / "plate.xlsx"
    with pd.ExcelWriter(path) as xl:
        table.to_excel(xl, sheet_name="book", index=False)
        project.to_excel(xl, sheet_name="project", index=False, header=False)
    fb = io.load(path)
    assert len(fb.plates["L"].fiducials) == 4 and fb.plates["L"].interior == "affine"
    obs, problems = fb.observations()
    assert problems == [] and list(obs["L"].measured) == [True, True, False]
    x, _ = fb.plates["L"].fit().to_mm([4500.0], [3500.0])
    assert obs["L"].x[0] == pytest.approx(x[0], abs=1e-9)


def test_pixels_off_the_plate_name_the_pixel_cell(tmp_path):
    fb = _book(tmp_path, ["1,10,1,,,45000,3500", "2,12,2,-5.0,3.0,,"])
    _, problems = fb.observations()
    assert [(p.point, p.column, p.text) for p in problems] == [("1", "u", "45000")]
    assert "off the 13x18 plate" in problems[0].message and "u_L" in str(problems[0])
