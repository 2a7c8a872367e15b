"""The window is usable at 1024×700."""

from __future__ import annotations

import warnings

import pytest
from PySide6.QtWidgets import QApplication


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_usable_at_1024_by_700(window, lang):
    window.set_language(lang)
    window.resize(1024, 700)
    window.stages.show_stage("orientation")  # the plots
    window.show()
    with warnings.catch_warnings():
        warnings.filterwarnings("error", message=".*constrained_layout")  # fails the test
        QApplication.processEvents()
        for i, (key, page) in enumerate(window.plots.pages.items()):
            window.plots.setCurrentIndex(i)
            QApplication.processEvents()
            page.canvas.draw()
            fig = page.figure
            renderer = page.canvas.get_renderer()
            boxes = [ax.title.get_window_extent(renderer) for ax in fig.axes
                     if ax.get_title()]
            if fig.get_suptitle():
                boxes.append(fig._suptitle.get_window_extent(renderer))
            for a in range(len(boxes)):
                assert boxes[a].x0 >= -1 and boxes[a].x1 <= fig.bbox.x1 + 1, key
                for b in range(a + 1, len(boxes)):
                    assert not boxes[a].overlaps(boxes[b]), key
    window.stages.show_stage("book")
    QApplication.processEvents()
    for view in window.table_views.values():
        use = 5
        right = view.columnViewportPosition(use) + view.columnWidth(use)
        assert view.columnViewportPosition(use) >= 0 and right <= view.viewport().width()


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_project_fields_are_never_squeezed_by_long_labels(window, lang):
    """In Russian the long labels took the panel's width and left fields a few letters wide
    ("anov" for I. I. Ivanov); a row that cannot fit both now puts its label above."""
    from PySide6.QtWidgets import QComboBox, QLineEdit

    from app.gui.book.project_panel import FIELD_MIN_WIDTH

    window.set_language(lang)
    window.resize(1440, 900)
    window.show()
    QApplication.processEvents()
    fields = [w for w in (*window.project_panel.widgets.values(),
                          *window.stations_panel.edits.values())
              if isinstance(w, (QLineEdit, QComboBox))]
    assert len(fields) >= 12
    narrow = [(w.objectName() or type(w).__name__, w.width()) for w in fields
              if w.width() < FIELD_MIN_WIDTH]
    assert narrow == []
