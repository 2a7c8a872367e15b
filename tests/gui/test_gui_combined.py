"""The window's adjustment setting (§14): a combo that solves both images together, undoably."""

from __future__ import annotations

from app import i18n
from app.model import normalised
from tests.synthetic.synth_objects import objects_pair


def test_the_adjustment_combo_solves_combined_and_undoes(make_window):
    fb, _ = objects_pair(1)
    window = make_window(normalised(fb))
    box = window.project_panel.widgets["settings.adjustment"]
    assert box.currentData() == "separate" and window.solve_now().combined is None
    box.setCurrentIndex(box.findData("combined"))
    assert window.document.fieldbook.settings.adjustment == "combined"
    solution = window.solve_now()
    assert solution.combined is not None and solution.combined.fit.success
    assert "adjustment" in window.undo_stack.undoText()
    window.undo_stack.undo()
    assert window.document.fieldbook.settings.adjustment == "separate"
    assert box.currentData() == "separate" and window.solve_now().combined is None


def test_combined_without_stations_keeps_the_separate_solution_and_says_why(window):
    box = window.project_panel.widgets["settings.adjustment"]
    box.setCurrentIndex(box.findData("combined"))
    solution = window.solve_now()
    assert solution.combined is None and solution.success
    assert any("needs both stations" in str(p) for p in solution.skipped)


def test_the_combo_speaks_russian(window):
    i18n.set_language("ru")
    window.project_panel.retranslate()
    box = window.project_panel.widgets["settings.adjustment"]
    assert box.itemText(box.findData("combined")).startswith("совместное")


def test_sigma_of_control_coordinates_and_variance_components_are_settings(make_window):
    fb, _ = objects_pair(1)
    window = make_window(normalised(fb))
    panel = window.project_panel
    panel.widgets["settings.adjustment"].setCurrentIndex(
        panel.widgets["settings.adjustment"].findData("combined"))
    panel.widgets["settings.variance_components"].setChecked(True)
    box = panel.widgets["settings.sigma_enh_m"]
    box.setValue(0.0)
    box.committed.emit(0.0)
    settings = window.document.fieldbook.settings
    assert settings.variance_components is True and settings.sigma_enh_m == 0.0
    solution = window.solve_now()
    assert solution.combined.variance_components
    kinds = set(solution.objects.points.adjustment.tolist())
    assert "fixed" in kinds  # the coordinates of K1..K3 held
