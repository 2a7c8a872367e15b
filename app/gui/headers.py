"""Column headers that are never cut: a section is at least as wide as its header's text.

The text of a header changes with the language (Исп. is wider than Use), so the check runs
when the model says its headers changed, and after a reset (new columns)."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QTableView

PADDING = 14  # px: the header's margins and the sort indicator's room


def fit_header_texts(view: QTableView) -> None:
    """Widen every visible section narrower than its header text; never narrow one."""
    model, header = view.model(), view.horizontalHeader()
    if model is None:
        return
    fm = header.fontMetrics()
    for c in range(model.columnCount()):
        text = str(model.headerData(c, Qt.Orientation.Horizontal) or "")
        need = max((fm.horizontalAdvance(line) for line in text.splitlines()), default=0)
        if text and header.sectionSize(c) < need + PADDING and not header.isSectionHidden(c):
            header.resizeSection(c, need + PADDING)


def keep_headers_fitted(view: QTableView) -> None:
    """Fit the headers now and whenever the model's headers or columns change."""
    model = view.model()
    if model is None:
        return
    model.headerDataChanged.connect(lambda *_a: fit_header_texts(view))
    model.modelReset.connect(lambda: fit_header_texts(view))
    model.layoutChanged.connect(lambda *_a: fit_header_texts(view))
    fit_header_texts(view)
