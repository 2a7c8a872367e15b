"""The Report stage: the report of the book as it is now, previewed, and its export.

The preview is the report's own content (``app.report.content.build``, the one the PDF, HTML
and workbook are made of), built off the GUI thread whenever the stage is shown after a new
solution; its figures are the report's SVG drawn into images of the preview's width, there
too. The text is laid out and painted on the GUI thread in short steps, one per turn of its
event loop (``paint_steps``: at most 43 ms a step for a 100 000-row book): a QTextDocument laid
out on a worker deadlocked against the GUI thread destroying a widget (``build_preview``).
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from PySide6.QtCore import QCoreApplication, QRect, QRectF, QSize, Qt, QTimer, QUrl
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
    """What the GUI thread paints from the worker's blocks: the tiles to draw, and per block
    its plain text and the figures (for the stage's tests and a person's copy of the words)."""

    tiles: list[QImage] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)
    figures: list[QImage] = field(default_factory=list)


def build_preview(fieldbook, solution, lang: str, width: int = FIGURE_WIDTH + 40
                  ) -> list[tuple[str, QImage | None]]:
    """On a worker: the report, block by block, as the HTML the preview lays out, a figure's
    with its SVG drawn into an image. No QTextDocument here: one made on a worker lays itself out
    holding Python's lock, and its ``documentLayout()`` connects its handlers, taking one of Qt's
    signal-slot locks, while the GUI thread destroying a widget holds such a lock and asks for
    Python's lock in it: both wait for ever (docs/dev/threads.md). Drawing a static SVG into
    a QImage connects nothing, and a big book's figure takes 0.2 s."""
    from dataclasses import replace

    from app.report import blocks, content, html

    rep = content.build(fieldbook, solution, lang, figures=True)
    parts = []
    for block in bounded(rep.blocks, lang):
        text = html.render(replace(rep, blocks=[block])).replace(_PAGE_MARGIN, "margin: 0 auto;")
        parts.append((text, _figure(block.svg) if isinstance(block, blocks.Figure) else None))
    return parts


def paint_steps(out: Preview, parts: list[tuple[str, QImage | None]], width: int
                ) -> Iterator[None]:
    """On the GUI thread, a step per turn of its event loop: each block's HTML read, then laid
    out ``width`` px wide, then painted into ``out``'s tiles one tile at a time (a table is cut
    to ``PREVIEW_ROWS``; for a 100 000-row book a whole block took up to 110 ms, a step 43)."""
    for text, figure in parts:
        document = QTextDocument()
        if figure is not None:
            out.figures.append(figure)
            document.addResource(QTextDocument.ResourceType.ImageResource, QUrl("figure:0"),
                                 figure)
            text = _SVG.sub(f'<img src="figure:0" width="{FIGURE_WIDTH}">', text)
        document.setHtml(text)
        yield
        document.setTextWidth(width)
        out.texts.append(document.toPlainText())
        height = max(1, int(document.size().height() + 0.5))  # laid out here
        yield
        for top in range(0, height, TILE):
            out.tiles.append(paint_tile(document, width, top, min(TILE, height - top)))
            yield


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


def paint_tile(document: QTextDocument, width: int, top: int, height: int) -> QImage:
    """The laid-out document from ``top`` down, ``height`` px of it, painted into a white image."""
    tile = QImage(width, height, QImage.Format.Format_RGB32)
    tile.fill(Qt.GlobalColor.white)
    painter = QPainter(tile)
    painter.translate(0, -top)
    document.drawContents(painter, QRectF(0, top, width, height))
    painter.end()
    return tile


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
        # the newest preview's blocks, painted one per turn of the event loop on this thread
        self._painting: tuple[int, Iterator[None], Preview] | None = None
        self._paint_timer = QTimer(self)
        self._paint_timer.setInterval(0)
        self._paint_timer.timeout.connect(self._paint_next)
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
        while self.busy() and time.monotonic() < end:
            QApplication.processEvents()
            time.sleep(0.01)
        return not self.busy()

    def busy(self) -> bool:
        """A preview is being made on the worker or painted here."""
        return bool(self._tasks or self._painting)

    def _finished(self) -> Any:
        """Forget the task whose signal this is; the task when its preview is the newest."""
        generation, task = self._tasks.pop(self.sender(), (None, None))
        return task if generation == self.generation else None

    def _done(self, parts) -> None:
        task = self._finished()
        if task is None:
            return  # a newer solution's preview is on its way
        out = Preview()
        self._painting = (self.generation, paint_steps(out, list(parts), task.args[3]), out)
        self._paint_timer.start()

    def _paint_next(self) -> None:
        generation, steps, out = self._painting or (None, None, Preview())
        if generation != self.generation or steps is None:  # a newer preview was asked for
            self._paint_timer.stop()
            self._painting = None
            return
        if next(steps, False) is None:
            return  # more to paint at the next turn
        self._paint_timer.stop()
        self._painting = None
        self.preview = out
        self.tiles.set_tiles(out.tiles)
        self.note.setText(translate("Stages", "The report of the book as it is now"))

    def _failed(self, exc: BaseException) -> None:
        if self._finished() is not None:
            from core.base.messages import message_of, render

            self.note.setText(render(message_of(exc), self.window_.language))
