"""What the window shows of a solution keeps to what the book means."""

from __future__ import annotations

from dataclasses import replace

import pytest
from matplotlib.patches import Rectangle
from PySide6.QtCore import Qt

from app.gui.book.fieldbook_table import INVALID, OUTLIER
from core.solve.solver import NOT_CONVERGED, ImageResult, Solution
from tests.synthetic.synth import synthetic_pair

TIP = Qt.ItemDataRole.ToolTipRole
BG = Qt.ItemDataRole.BackgroundRole


def _decimal_book():
    fb, _truth = synthetic_pair(3, 12, dms=False)  # λ, β as bare numbers in degrees
    fb.settings.angle_unit = "deg"
    return fb


def _shown(model):
    """Every row of a results table as it reads, by column key."""
    keys = [c[0] for c in model.columns]
    return [{k: model.data(model.index(r, c)) for c, k in enumerate(keys)}
            for r in range(model.rowCount())]


def _pick(window, key, data):
    box = window.project_panel.widgets[key]
    box.setCurrentIndex(box.findData(data))


def test_switching_to_gon_keeps_what_bare_numbers_mean(make_window):
    window = make_window(_decimal_book())
    before = window.solution.images["L"]
    lam0 = window.document.fieldbook.stations["L"].get(0, "lam")
    _pick(window, "settings.angle_unit", "gon")
    after = window.solve_now().images["L"]
    assert after.success and after.outliers == before.outliers == []
    assert after.alpha_deg == pytest.approx(before.alpha_deg, abs=1e-7)
    lam = window.document.fieldbook.stations["L"].get(0, "lam")
    assert float(lam) == pytest.approx(float(lam0) / 0.9, abs=1e-8)  # shown in gon
    summary = window.results.summary["L"].text()
    assert "gon" in summary and "cc" in summary and "″" not in summary
    window.undo_stack.undo()  # the switch and the conversion are one step
    assert window.document.fieldbook.stations["L"].get(0, "lam") == lam0
    assert window.document.fieldbook.settings.angle_unit == "deg"


def test_angles_plot_in_gon_counts_sigma_in_cc(make_window):
    window = make_window(_decimal_book())
    _pick(window, "settings.angle_unit", "gon")
    window.solve_now()
    window.show()
    window.plots.setCurrentIndex(2)
    window.plots.redraw("angles", force=True)
    fig = window.plots.pages["angles"].figure
    ax = fig.axes[0]
    assert "cc" in fig._supxlabel.get_text()
    assert all("gon" in t.get_text() for t in ax.get_yticklabels())


def test_an_off_plate_coordinate_is_tinted_and_says_why(window):
    model = window.table_models["L"]
    model.setData(model.index(4, 3), "5690")
    window.solve_now()
    index = model.index(4, 3)
    assert model.data(index, BG) == INVALID
    assert "off the 13x18 plate" in model.data(index, TIP)
    window.set_language("ru")
    assert "112.5" in model.data(index, TIP) and "off the" not in model.data(index, TIP)


def test_the_residual_plot_draws_the_selected_plate(window):
    box = window.project_panel.widgets["settings.plate"]
    box.setCurrentIndex(box.findData("18x24"))
    window.solve_now()
    window.show()
    window.plots.setCurrentIndex(0)
    window.plots.redraw("vectors", force=True)
    ax = window.plots.pages["vectors"].figure.axes[0]
    plate = next(p for p in ax.patches if isinstance(p, Rectangle))
    assert (plate.get_width(), plate.get_height()) == (240.0, 180.0)


def test_an_unknown_plate_is_refused(window):
    box = window.project_panel.widgets["settings.plate"]
    steps = window.undo_stack.count()
    box.lineEdit().setText("huge")
    box.lineEdit().editingFinished.emit()
    assert window.document.fieldbook.settings.plate == "13x18"
    assert window.undo_stack.count() == steps
    assert "huge" in box.toolTip()


def test_an_image_that_did_not_converge_shows_nothing_of_its_failed_state(window):
    good = window.solution
    r = good.images["L"]
    flagged = replace(r.points, outlier=r.points.outlier | True, w_x=r.points.w_x * 0 + 9.0)
    failed = ImageResult("L", r.model, r.frame, NOT_CONVERGED, "did not converge", r.f,
                         flagged, alpha_deg=r.alpha_deg)
    window.show_solution(Solution(good.model, good.frame, good.base_azimuth,
                                  {"L": failed, "R": good.images["R"]}), 0.01)
    model = window.table_models["L"]
    assert all(model.data(model.index(i, c), BG) != OUTLIER
               for i in range(model.rowCount()) for c in range(5))
    shown = _shown(window.results.points_model)
    left = [row for row in shown if row["station"] == "L"]
    assert left and all(row["v_x_um"] == "—" and row["outlier"] == "" for row in left)
    assert all(row["v_p_um"] == "—" for row in _shown(window.results.parallax_model))


def test_only_the_flagged_component_is_tinted(window):
    model = window.table_models["L"]
    x = float(window.document.fieldbook.stations["L"].get(6, "x"))
    model.setData(model.index(6, 3), f"{x + 0.2:.4f}")
    sol = window.solve_now()
    flagged = sol.images["L"].points.to_frame().set_index("point").loc["7"]
    assert flagged["outlier"] and abs(flagged["w_x"]) > 3.29 and abs(flagged["w_z"]) < 3.29
    assert model.data(model.index(6, 3), BG) == OUTLIER
    assert model.data(model.index(6, 4), BG) != OUTLIER
    assert "3.29" in model.data(model.index(6, 3), TIP)


def test_base_azimuth_400_is_40_degrees(window):
    _pick(window, "settings.frame", "base")
    edit = window.project_panel.widgets["settings.base_azimuth"]
    edit.setText("400")
    edit.editingFinished.emit()
    assert window.document.fieldbook.settings.base_azimuth == pytest.approx(40.0)
    assert edit.text().startswith("40°")
    window.solve_now()
    assert "base normal" in window.results.summary["L"].text()


def test_a_station_skipped_for_its_focal_length_says_so_on_the_field(window):
    window.document.fieldbook.focal["R"] = float("nan")
    window.solve_now()
    box = window.project_panel.widgets["focal.R"]
    assert "focal length" in box.toolTip() and box.styleSheet()
    assert not window.project_panel.widgets["focal.L"].toolTip()


def test_the_results_tint_only_the_flagged_component(window):
    model = window.table_models["L"]
    x = float(window.document.fieldbook.stations["L"].get(6, "x"))
    model.setData(model.index(6, 3), f"{x + 0.2:.4f}")
    window.solve_now()
    res = window.results.points_model
    row = next(i for i, r in enumerate(_shown(res)) if r["station"] == "L" and r["point"] == "7")
    cols = [c[0] for c in res.columns]
    tint = {k: res.data(res.index(row, cols.index(k)), BG) for k in ("point", "v_x_um", "w_x",
                                                                      "v_z_um", "w_z")}
    assert tint["point"] == tint["v_x_um"] == tint["w_x"] == OUTLIER
    assert tint["v_z_um"] != OUTLIER and tint["w_z"] != OUTLIER
