"""The project panel's number fields take typing as typed."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest


def _type(window, qtbot, key, text, enter=True):
    window.show()
    box = window.project_panel.widgets[key]
    box.setFocus()
    qtbot.waitUntil(box.hasFocus, timeout=2000)
    box.selectAll()
    QTest.keyClicks(box, text)
    if enter:
        QTest.keyClick(box, Qt.Key.Key_Return)
    return box


def test_focal_length_typed_key_by_key_is_taken_as_typed(window, qtbot, monkeypatch):
    fb = window.document.fieldbook
    fb.focal["L"] = 190.120
    window.project_panel.load(fb)
    schedules = []
    monkeypatch.setattr(window.runner, "schedule", lambda: schedules.append(1))
    steps = window.undo_stack.count()
    box = _type(window, qtbot, "focal.L", "190.12", enter=False)
    assert "190.12" in box.lineEdit().text()  # never rewritten while typing
    assert window.undo_stack.count() == steps and not schedules  # nothing per keystroke
    QTest.keyClick(box, Qt.Key.Key_Return)
    assert fb.focal["L"] == pytest.approx(190.12)
    assert box.value() == pytest.approx(190.12)
    assert window.undo_stack.count() == steps  # 190.120 typed again is no change
    box.selectAll()
    QTest.keyClicks(box, "191.5")
    QTest.keyClick(box, Qt.Key.Key_Return)
    assert fb.focal["L"] == pytest.approx(191.5)
    assert window.undo_stack.count() == steps + 1 and len(schedules) == 1
    window.undo_stack.undo()
    assert fb.focal["L"] == pytest.approx(190.12) and box.value() == pytest.approx(190.12)


@pytest.mark.parametrize("lang", ["en", "ru"])
@pytest.mark.parametrize("typed", ["5,7", "5.7"])
def test_decimal_comma_in_a_sigma_field_is_a_decimal_separator(window, qtbot, lang, typed):
    window.set_language(lang)
    _type(window, qtbot, "settings.sigma_xz_um", typed)
    assert window.document.fieldbook.settings.sigma_xz_um == pytest.approx(5.7)


@pytest.mark.parametrize("typed", ["5,7", "5.7"])
def test_both_separators_in_a_russian_locale(window, qtbot, typed):
    from PySide6.QtCore import QLocale

    window.project_panel.widgets["settings.sigma_xz_um"].setLocale(QLocale("ru_RU"))
    _type(window, qtbot, "settings.sigma_xz_um", typed)
    assert window.document.fieldbook.settings.sigma_xz_um == pytest.approx(5.7)


def test_fields_show_every_value_the_core_accepts_unclamped(make_window):
    """The σ fields stopped at 1000 µm and 600″ and the focal field at 2000 mm while the core
    accepts up to 10000 µm, 3600″ and 10 m: a book with larger values showed wrong numbers."""
    from app.model import example_fieldbook
    from core.base.vocab import FOCAL_MM, SIGMA_DIR_ARCSEC, SIGMA_XZ_UM

    fb = example_fieldbook()
    fb.settings.sigma_xz_um, fb.settings.sigma_dir_arcsec = 5000.0, 1200.0
    fb.focal["L"] = 3000.0
    window = make_window(fb)
    w = window.project_panel.widgets
    assert w["settings.sigma_xz_um"].value() == 5000.0
    assert w["settings.sigma_dir_arcsec"].value() == 1200.0
    assert w["focal.L"].value() == 3000.0
    assert (w["settings.sigma_xz_um"].minimum(), w["settings.sigma_xz_um"].maximum()) == SIGMA_XZ_UM
    assert (w["settings.sigma_dir_arcsec"].minimum(),
            w["settings.sigma_dir_arcsec"].maximum()) == SIGMA_DIR_ARCSEC
    assert (w["focal.R"].minimum(), w["focal.R"].maximum()) == FOCAL_MM


def test_every_setting_has_a_field_in_the_project_panel(window):
    """A setting added to core.book.fieldbook.Settings without its widget fails here."""
    from dataclasses import fields

    from core.book.fieldbook import Settings

    wanted = {f"settings.{f.name}" for f in fields(Settings)}
    assert wanted <= set(window.project_panel.widgets)
