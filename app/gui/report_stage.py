"""The Report stage: the report of the book as it is now, previewed, and its export.

The preview is the report's own content (``app.report.content.build``, the one the PDF, HTML
and workbook are made of), built off the GUI thread whenever the stage is shown after a new
solution; its figures are the report's SVG drawn into images of the preview's width.
"""

from __future__ import annotations

import re
from typing import Any

from PySide6.QtCore import QCoreApplication, QRectF, Qt, QUrl
from PySide6.QtGui import QImage, QPainter, QTextDocument
from PySide6.QtSvg import QSvgRenderer
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QTextBrowser, QVBoxLayout, QWidget

from .background import _Task, pool

translate = QCoreApplication.translate
_SVG = re.compile(r"<svg[\s>].*?</svg>", re.S)
FIGURE_WIDTH = 900  # px of a preview figure


def build_preview(fieldbook, solution, lang: str) -> tuple[str, list[QImage]]:
    """On a worker: the report's HTML with each figure as ``<img src="figure:i">``, and the
    figures drawn (QImage and QSvgRenderer are safe off the GUI thread)."""
    from app.report import blocks, content, html

    rep = content.build(fieldbook, solution, lang, figures=True)
    images: list[QImage] = []
    for block in rep.blocks:
        if isinstance(block, blocks.Figure):
            renderer = QSvgRenderer(block.svg)
            size = renderer.defaultSize()
            height = max(1, round(FIGURE_WIDTH * size.height() / max(1, size.width())))
            image = QImage(FIGURE_WIDTH, height, QImage.Format.Format_ARGB32)
            image.fill(Qt.GlobalColor.white)
            painter = QPainter(image)
            renderer.render(painter, QRectF(0, 0, FIGURE_WIDTH, height))
            painter.end()
            images.append(image)
    count = iter(range(len(images)))
    text = _SVG.sub(lambda _m: f'<img src="figure:{next(count)}" width="{FIGURE_WIDTH}">',
                    html.render(rep))
    return text, images


class ReportPage(QWidget):
    """The preview (read-only) and the export button; ``invalidate`` after every solution."""

    def __init__(self, window, parent=None):
        super().__init__(parent)
        self.window_ = window
        self.export_button = QPushButton()
        self.export_button.clicked.connect(lambda: window.reports.export_report())
        self.note = QLabel()
        self.browser = QTextBrowser()
        self.browser.setOpenLinks(False)
        self.stale = True
        self.generation = 0
        self._tasks: dict[Any, tuple[int, Any]] = {}  # a task's signals → (generation, task)
        row = QHBoxLayout()
        row.addWidget(self.export_button)
        row.addWidget(self.note, 1)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.addLayout(row)
        lay.addWidget(self.browser, 1)
        self.retranslate()

    def retranslate(self) -> None:
        self.export_button.setText(translate("Stages", "Export report…"))
        self.export_button.setToolTip(translate("Stages", "PDF, HTML or an Excel workbook"))
        self.invalidate()  # the report's words are in the window's language

    def invalidate(self) -> None:
        self.stale = True
        if self.isVisible():
            self.refresh()

    def showEvent(self, event):  # noqa: N802 - Qt's name
        super().showEvent(event)
        if self.stale:
            self.refresh()

    def refresh(self) -> None:
        window = self.window_
        if window.solution is None:
            return
        self.stale = False
        self.generation += 1
        self.note.setText(translate("Stages", "Making the preview…"))
        task = _Task(build_preview, (window.document.fieldbook.copy(), window.solution,
                                     window.language))
        # bound methods of this widget: Qt drops the connection when the page is gone (a
        # window closed while its preview is being made)
        task.signals.done.connect(self._done)
        task.signals.failed.connect(self._failed)
        self._tasks[task.signals] = (self.generation, task)
        pool().start(task)

    def wait_ready(self, seconds: float = 60.0) -> bool:
        """For a picture or a test: until the preview under way is shown."""
        import time

        from PySide6.QtWidgets import QApplication

        end = time.monotonic() + seconds
        while self._tasks and time.monotonic() < end:
            QApplication.processEvents()
            time.sleep(0.01)
        return not self._tasks

    def _finished(self) -> bool:
        """Forget the task whose signal this is; True when its preview is the newest."""
        generation, _task = self._tasks.pop(self.sender(), (None, None))
        return generation == self.generation

    def _done(self, result) -> None:
        if not self._finished():
            return  # a newer solution's preview is on its way
        text, images = result
        document = self.browser.document()
        for i, image in enumerate(images):
            document.addResource(QTextDocument.ResourceType.ImageResource,
                                 QUrl(f"figure:{i}"), image)
        self.browser.setHtml(text)
        self.note.setText(translate("Stages", "The report of the book as it is now"))

    def _failed(self, exc: BaseException) -> None:
        if self._finished():
            from core.messages import message_of, render

            self.note.setText(render(message_of(exc), self.window_.language))
