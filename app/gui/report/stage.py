"""The Report stage: the report of the book as it is now, previewed, and its export.

The preview is the report's own content (``app.report.content.build``, the one the PDF, HTML
and workbook are made of), built off the GUI thread whenever the stage is shown after a new
solution; its figures are the report's SVG drawn into images of the preview's width. The text
is laid out and painted into images there too: QTextDocument lays out a table whole, and even
a 50-row table took a quarter of a second of the GUI thread to lay out and paint.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from PySide6.QtCore import QCoreApplication, QRect, QRectF, QSize, Qt, QUrl
from PySide6.QtGui import QImage, QPainter, QPaintEvent, QResizeEvent, QTextDocument
from PySide6.QtSvg import QSvgRenderer
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QScrollArea, QVBoxLayout, QWidget

from app.gui.background import _Task, pool

translate = QCoreApplication.translate
_SVG = re.compile(r"<svg[\s>].*?</svg>", re.S)
FIGURE_WIDTH = 900  # px of a preview figure
#: rows of a table the preview shows (the exported report has them all): a 100 000-point
#: book's 200 000 rows took minutes and gigabytes to lay out
PREVIEW_ROWS = 30
TILE = 1024  # px: the preview is painted in images of this height, each drawn when in view


@dataclass
class Preview:
    """What the worker makes: the tiles to draw, and per block its plain text and the figures
    (for the stage's tests and a person's copy of the words)."""

    tiles: list[QImage] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)
    figures: list[QImage] = field(default_factory=list)


def build_preview(fieldbook, solution, lang: str, width: int = FIGURE_WIDTH + 40) -> Preview:
    """On a worker: the report, block by block, laid out ``width`` px wide and painted into
    images (QImage, QSvgRenderer and QTextDocument are safe off the GUI thread). A block at a
    time: Qt keeps Python's lock while it lays out, and a whole report's tables held the GUI
    thread 0.1-0.4 s at a time."""
    from dataclasses import replace

    from app.report import blocks, content, html

    rep = content.build(fieldbook, solution, lang, figures=True)
    out = Preview()
    for block in bounded(rep.blocks, lang):
        document = QTextDocument()
        text = html.render(replace(rep, blocks=[block])).replace(_PAGE_MARGIN, "margin: 0 auto;")
        if isinstance(block, blocks.Figure):
            out.figures.append(_figure(block.svg))
            document.addResource(QTextDocument.ResourceType.ImageResource, QUrl("figure:0"),
                                 out.figures[-1])
            text = _SVG.sub(f'<img src="figure:0" width="{FIGURE_WIDTH}">', text)
        document.setHtml(text)
        document.setTextWidth(width)
        out.texts.append(document.toPlainText())
        out.tiles += paint_tiles(document, width)
    return out


_PAGE_MARGIN = "margin: 2em auto;"  # the HTML page's; between blocks it would be gaps


def _figure(svg: bytes) -> QImage:
    renderer = QSvgRenderer(svg)
    size = renderer.defaultSize()
    height = max(1, round(FIGURE_WIDTH * size.height() / max(1, size.width())))
    image = QImage(FIGURE_WIDTH, height, QImage.Format.Format_ARGB32)
    image.fill(Qt.GlobalColor.white)
    painter = QPainter(image)
    renderer.render(painter, QRectF(0, 0, FIGURE_WIDTH, height))
    painter.end()
    return image


def paint_tiles(document: QTextDocument, width: int) -> list[QImage]:
    """The laid-out document painted into white images ``TILE`` px high, top to bottom."""
    height = max(1, int(document.size().height() + 0.5))
    tiles = []
    for top in range(0, height, TILE):
        tile = QImage(width, min(TILE, height - top), QImage.Format.Format_RGB32)
        tile.fill(Qt.GlobalColor.white)
        painter = QPainter(tile)
        painter.translate(0, -top)
        document.drawContents(painter, QRectF(0, top, width, tile.height()))
        painter.end()
        tiles.append(tile)
    return tiles


def bounded(blocks: list, lang: str) -> list:
    """The report's blocks with each table cut to its first ``PREVIEW_ROWS`` rows and a line
    saying how many more the exported report has."""
    from dataclasses import replace

    from app.report.blocks import Para, Table
    from core.base.messages import text

    out = []
    for block in blocks:
        if isinstance(block, Table) and len(block.rows) > PREVIEW_ROWS:
            more = len(block.rows) - PREVIEW_ROWS
            out += [replace(block, rows=block.rows[:PREVIEW_ROWS],
                            marks=block.marks[:PREVIEW_ROWS]),
                    Para(text("report.preview_more", lang, n=more))]
        else:
            out.append(block)
    return out


class Tiles(QWidget):
    """The painted preview: only the tiles in view are drawn on a repaint."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.tiles: list[QImage] = []

    def set_tiles(self, tiles: list[QImage]) -> None:
        self.tiles = tiles
        width = max((t.width() for t in tiles), default=0)
        self.setFixedSize(QSize(width, sum(t.height() for t in tiles)))
        self.update()

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        painter = QPainter(self)
        exposed, top = event.rect(), 0
        for tile in self.tiles:
            if QRect(0, top, tile.width(), tile.height()).intersects(exposed):
                painter.drawImage(0, top, tile)
            top += tile.height()
        painter.end()


class ReportPage(QWidget):
    """The preview (read-only) and the export button; ``invalidate`` after every solution."""

    def __init__(self, window, parent=None):
        super().__init__(parent)
        self.window_ = window
        self.export_button = QPushButton()
        self.export_button.clicked.connect(lambda: window.reports.export_report())
        self.note = QLabel()
        self.tiles = Tiles()
        self.scroll_area = QScrollArea()
        self.scroll_area.setWidget(self.tiles)
        self.scroll_area.setBackgroundRole(self.tiles.backgroundRole())
        self.preview = Preview()  # what the tiles show, once made
        self.stale = True
        self.generation = 0
        self._tasks: dict[Any, tuple[int, Any]] = {}  # a task's signals → (generation, task)
        row = QHBoxLayout()
        row.addWidget(self.export_button)
        row.addWidget(self.note, 1)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.addLayout(row)
        lay.addWidget(self.scroll_area, 1)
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
        width = self._width()
        # the book the solution was solved from: the pair agrees, and it is not copied again
        book = window.runner.solved_book or window.document.fieldbook.copy()
        task = _Task(build_preview, (book, window.solution, window.language, width))
        # bound methods of this widget: Qt drops the connection when the page is gone (a
        # window closed while its preview is being made)
        task.signals.done.connect(self._done)
        task.signals.failed.connect(self._failed)
        previews = pool("preview")
        for signals, (_generation, waiting) in list(self._tasks.items()):
            if previews.tryTake(waiting):  # not begun: only the newest preview is made
                del self._tasks[signals]
        self._tasks[task.signals] = (self.generation, task)
        previews.start(task)

    def _width(self) -> int:
        """The preview's width: the scroll area's, less its vertical scroll bar."""
        area = self.scroll_area
        bar = area.verticalScrollBar().sizeHint().width()
        return max(FIGURE_WIDTH // 2, area.width() - 2 * area.frameWidth() - bar)

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt's name
        super().resizeEvent(event)
        if self.tiles.tiles and abs(self._width() - self.tiles.width()) > 40:
            self.invalidate()  # painted for another width: made again for this one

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
        self.preview = result
        self.tiles.set_tiles(result.tiles)
        self.note.setText(translate("Stages", "The report of the book as it is now"))

    def _failed(self, exc: BaseException) -> None:
        if self._finished():
            from core.base.messages import message_of, render

            self.note.setText(render(message_of(exc), self.window_.language))
