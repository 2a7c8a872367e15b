"""The window by the surveyor's stages: Book, Plates, Orientation, Object points."""

from __future__ import annotations

from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QImage
from PySide6.QtTest import QTest
from PySide6.QtWidgets import (
    QAbstractButton,
    QApplication,
    QCheckBox,
    QComboBox,
    QGroupBox,
    QLabel,
    QLineEdit,
    QTabBar,
    QTableView,
    QToolButton,
    QWidget,
)

from app.gui import STAGES

SAMPLES = Path(__file__).resolve().parents[2] / "resources" / "samples"


def _survey(make_window):
    from app.model import normalised
    from core.run import io

    return make_window(normalised(io.load(SAMPLES / "survey_pair.csv")))


def test_the_stages_in_their_order_with_their_names(window):
    tabs = window.stages
    assert [tabs.tabText(i) for i in range(tabs.count())] == [
        "Book", "Plates", "Orientation", "Object points", "Report", "Surface"]
    assert list(tabs.pages) == list(STAGES)
    window.set_language("ru")
    assert [tabs.tabText(i) for i in range(tabs.count())] == [
        "Журнал", "Снимки", "Ориентирование", "Точки объекта", "Отчёт", "Поверхность"]


@pytest.mark.parametrize("key, stage", [(Qt.Key.Key_1, "book"), (Qt.Key.Key_2, "plates"),
                                        (Qt.Key.Key_3, "orientation"), (Qt.Key.Key_4, "objects"),
                                        (Qt.Key.Key_5, "report"), (Qt.Key.Key_6, "surface")])
def test_ctrl_and_a_digit_switches_the_stage(make_window, qtbot, key, stage):
    window = _survey(make_window)
    window.show()
    qtbot.waitExposed(window)
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=2000)
    window.stages.show_stage("book" if stage != "book" else "plates")
    window.table_views["L"].setFocus()
    QTest.keyClick(QApplication.focusWidget() or window, key, Qt.KeyboardModifier.ControlModifier)
    assert window.stages.current_stage() == stage


def test_the_stage_at_closing_opens_the_next_start(make_window, settings):
    first = make_window()
    first.stages.show_stage("orientation")
    assert first.close()
    assert make_window().stages.current_stage() == "orientation"


def test_the_object_points_stage_shows_once_the_book_has_stations(make_window, window):
    assert not window.stages.is_stage_visible("objects")
    assert _survey(make_window).stages.is_stage_visible("objects")


def test_a_selected_point_stays_selected_in_every_stage(make_window, qtbot):
    window = _survey(make_window)
    window.resize(1440, 900)
    window.show()
    view, model = window.table_views["L"], window.table_models["L"]
    row = next(i for i in range(model.rowCount()) if model.table.get(i, "point") == "C4")
    view.setCurrentIndex(model.index(row, 0))
    assert window.selected == ("L", "C4")
    for stage in STAGES:
        assert window.stages.show_stage(stage)
        QApplication.processEvents()
        assert window.selected == ("L", "C4"), stage
    assert window.plates.panels["L"].selected == "C4"
    picked = {window.results.points_model.data(i) for i in
              window.results.points_view.selectionModel().selectedIndexes()}
    assert "C4" in picked


@pytest.mark.parametrize("width, shown", [(1024, False), (1440, True), (1920, True)])
def test_the_books_fields_show_beside_the_tables_where_both_fit(make_window, width, shown):
    window = _survey(make_window)
    window.resize(width, 700 if width == 1024 else 900)
    window.show()
    QApplication.processEvents()
    assert window.book.panel_shown() is shown
    window.book.toggle.click()
    assert window.book.panel_shown() is not shown
    for view in window.table_views.values():  # Point … Use in view, pane hidden
        if window.book.panel_shown():
            break
        use = 5
        assert view.columnViewportPosition(use) + view.columnWidth(use) <= \
            view.viewport().width()


def _clipped(widget) -> str | None:
    """The text of a widget that its own width does not hold, or None."""
    fm = widget.fontMetrics()
    if isinstance(widget, QLabel):
        text = widget.text()
        if not text or widget.wordWrap() or "<" in text:
            return None
        need = fm.horizontalAdvance(text.replace("&", "")) + 2 * widget.margin()
        return text if need > widget.contentsRect().width() + 1 else None
    if isinstance(widget, QCheckBox):
        text = widget.text().replace("&", "")
        return text if text and fm.horizontalAdvance(text) + 20 > widget.width() else None
    if isinstance(widget, QToolButton) and \
            widget.toolButtonStyle() == Qt.ToolButtonStyle.ToolButtonIconOnly:
        return None  # its text is not shown (the plot's navigation icons)
    if isinstance(widget, QAbstractButton):
        text = widget.text().replace("&", "")
        return text if text and fm.horizontalAdvance(text) + 8 > widget.width() else None
    if isinstance(widget, QComboBox):
        text = widget.currentText()
        return text if text and fm.horizontalAdvance(text) + 24 > widget.width() else None
    if isinstance(widget, QGroupBox):
        text = widget.title()
        return text if text and fm.horizontalAdvance(text) + 8 > widget.width() else None
    if isinstance(widget, QLineEdit) and widget.isReadOnly():
        text = widget.text()
        return text if text and fm.horizontalAdvance(text) + 8 > widget.width() else None
    if isinstance(widget, QTabBar):
        for i in range(widget.count()):
            text = widget.tabText(i).replace("&", "")
            if widget.isTabVisible(i) and fm.horizontalAdvance(text) + 8 > \
                    widget.tabRect(i).width():
                return text
    if isinstance(widget, QTableView):
        header = widget.horizontalHeader()
        model = widget.model()
        for c in range(model.columnCount() if model is not None else 0):
            if header.isSectionHidden(c):
                continue
            text = str(model.headerData(c, Qt.Orientation.Horizontal) or "")
            if text and header.fontMetrics().horizontalAdvance(text) + 8 > header.sectionSize(c):
                return text
    return None


def _small_window(make_window, qtbot, lang: str, stage: str, scans: bool):
    """The window at 1024 × 700 in ``lang`` on ``stage``; with ``scans``, a book with scans
    opened as a person does and both plates shown (the plates' tools)."""
    from app.model import normalised
    from core.run import io

    window = make_window(normalised(io.load(SAMPLES / "survey_pair.csv")))
    if scans:
        assert window.files.open_file(str(SAMPLES / "scanned_pair.csv"))
        for st in "LR":
            assert window.plates.show_plate(st)
    window.set_language(lang)
    window.resize(1024, 700)
    window.show()
    qtbot.waitExposed(window)
    assert window.stages.show_stage(stage)
    QApplication.processEvents()
    return window


@pytest.mark.parametrize("lang", ["en", "ru"])
@pytest.mark.parametrize("stage", STAGES)
def test_every_text_of_every_stage_fits_at_1024_by_700(make_window, qtbot, lang, stage):
    window = _small_window(make_window, qtbot, lang, stage, scans=stage == "plates")
    page = window.stages.currentWidget()
    kinds = (QLabel, QAbstractButton, QComboBox, QGroupBox, QLineEdit, QTabBar, QTableView)
    widgets = [w for w in page.findChildren(QWidget) if isinstance(w, kinds) and w.isVisible()]
    widgets += [window.stages.tabBar()]
    cut = [(type(w).__name__, t) for w in widgets if (t := _clipped(w)) is not None]
    assert cut == []
    if stage == "book":  # and with the project's fields opened beside the tables
        window.book.toggle.click()
        QApplication.processEvents()
        widgets = [w for w in window.project_scroll.findChildren(QWidget)
                   if isinstance(w, kinds) and w.isVisible()]
        assert len(widgets) > 20
        cut = [(type(w).__name__, t) for w in widgets if (t := _clipped(w)) is not None]
        assert cut == []


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_find_marks_is_on_the_plates_tool_bar_at_1024_by_700(make_window, qtbot, lang):
    """Not folded behind the tool bar's arrow, where a person would not look for it."""
    window = _small_window(make_window, qtbot, lang, "plates", scans=True)
    for panel in window.plates.panels.values():
        assert panel.find_button.isVisible() and _clipped(panel.find_button) is None


@pytest.mark.parametrize("view", STAGES)
def test_a_screenshot_of_each_stage_at_the_size_asked(tmp_path, view):
    from app.gui import run

    out = tmp_path / f"{view}.png"
    assert run(str(SAMPLES / "survey_pair.csv"), str(out), "ru", view, (1024, 700)) == 0
    image = QImage(str(out))
    assert (image.width(), image.height()) == (1024, 700)


def test_the_report_stage_previews_the_report_with_its_figures(make_window, qtbot):
    window = _survey(make_window)
    window.resize(1024, 700)
    window.show()
    page = window.report_page
    assert window.stages.show_stage("report")
    assert page.wait_ready()
    text = "\n".join(page.preview.texts)  # what the painted preview shows
    assert "Orientation report" in text or "report" in text.lower()
    assert "C4" in text
    tiles = page.tiles.tiles
    assert tiles and page.tiles.height() == sum(t.height() for t in tiles)
    assert len({tiles[0].pixel(x, y) for x in range(0, tiles[0].width(), 5)
                for y in range(0, tiles[0].height(), 5)}) > 2  # words drawn, not a blank page
    figure = page.preview.figures[0]
    assert isinstance(figure, QImage) and not figure.isNull()
    assert len({figure.pixel(x, figure.height() // 2) for x in range(0, figure.width(), 7)}) > 2
    model = window.table_models["L"]  # a new solution: the preview follows it
    model.setData(model.index(0, 0), "C1x")
    window.solve_now()
    assert page.wait_ready()
    assert "C1x" in "\n".join(page.preview.texts)


def test_the_layout_of_each_stage_is_kept_for_the_next_start(make_window, qtbot):
    first = make_window()
    first.resize(1440, 900)
    first.show()
    qtbot.waitExposed(first)
    first.orientation_split.setSizes([200, 500])
    first.book.show_panel(False)  # the person folds the fields away on a wide screen
    sizes = first.orientation_split.sizes()
    assert first.close()
    second = make_window()
    second.resize(1440, 900)
    second.show()
    qtbot.waitExposed(second)
    assert second.orientation_split.sizes() == sizes
    assert not second.book.panel_shown()


def test_the_report_preview_shows_the_first_rows_of_a_long_table_and_says_how_many_more(
        make_window, qtbot, monkeypatch):
    from app.gui.report import stage as report_stage

    monkeypatch.setattr(report_stage, "PREVIEW_ROWS", 3)  # a big book's tables, in small
    window = _survey(make_window)
    window.resize(1024, 700)
    window.show()
    assert window.stages.show_stage("report")
    assert window.report_page.wait_ready()
    text = "\n".join(window.report_page.preview.texts)
    n = len(window.solution.parallax)
    assert f"… and {n - 3} more rows, in the exported report" in text
    assert window.report_page.tiles.height() > 0
