"""The report as PDF through Qt alone: QPdfWriter + QPainter.

Text and tables are laid out by QTextDocument, page by page, so long tables break across pages
with their header row repeated (``<thead>`` gives ``headerRowCount = 1``). Plots are drawn from
their SVG by QSvgRenderer straight onto the PDF painter, so they stay vector graphics. Fonts are
matplotlib's DejaVu Sans, registered with Qt, so Cyrillic and ° ′ ″ are always there and embedded.
"""

from __future__ import annotations

import os
import re
from functools import partial
from html import escape

import matplotlib
from PySide6.QtCore import QBuffer, QByteArray, QIODevice, QMarginsF, QRectF, QSizeF, Qt
from PySide6.QtGui import (
    QColor,
    QFont,
    QFontDatabase,
    QPageLayout,
    QPageSize,
    QPainter,
    QPdfWriter,
    QTextDocument,
)
from PySide6.QtSvg import QSvgRenderer

import core
from core.base import atomic
from core.base.errors import PhotoTheoError
from core.base.messages import message_of, msg, text

from .blocks import Figure, Heading, KeyValues, Para, Report, Table
from .html import cell_text

DPI = 300
FONT = "DejaVu Sans"
MONO = "DejaVu Sans Mono"
_FONT_FILES = ("DejaVuSans.ttf", "DejaVuSans-Bold.ttf", "DejaVuSans-Oblique.ttf",
               "DejaVuSansMono.ttf", "DejaVuSansMono-Bold.ttf")
_registered = False
_FAMILIES = re.compile(rb"font-family: [^;\"]+")


def register_fonts() -> None:
    """Register matplotlib's DejaVu fonts with Qt once (they cover Cyrillic, °, ′, ″, σ, χ)."""
    global _registered
    if _registered:
        return
    folder = os.path.join(matplotlib.get_data_path(), "fonts", "ttf")
    for name in _FONT_FILES:
        path = os.path.join(folder, name)
        if os.path.exists(path):
            QFontDatabase.addApplicationFont(path)
    _registered = True


def _table(t: Table) -> str:
    wide = len(t.columns) > 6  # the point table: 13 columns must fit the page width unbroken
    size = "font-size:7pt;" if wide else ""
    head = "".join(f'<th align="center" style="{size}white-space:nowrap">{escape(c.header)}</th>'
                   for c in t.columns)
    body = []
    for i, row in enumerate(t.rows):
        mark = t.marks[i] if i < len(t.marks) else ""
        color = {"outlier": "#c00000", "excluded": "#888888"}.get(mark)
        cells = []
        for c, v in zip(t.columns, row, strict=True):
            text = escape(cell_text(c, v))
            if color:
                text = f'<span style="color:{color}">{text}</span>'
            if mark == "outlier":
                text = f"<b>{text}</b>"
            if c.kind in ("num", "angle"):  # a DMS value broken over two lines reads wrong
                cells.append(f'<td align="right" style="{size}white-space:nowrap">{text}</td>')
            else:
                cells.append(f'<td style="{size}">{text}</td>')
        body.append(f"<tr>{''.join(cells)}</tr>")
    width = "100%" if wide else "65%"  # small tables need not span the page
    return (f"<p><b>{escape(t.title)}</b></p>"
            f'<table border="1" cellspacing="0" cellpadding="2" width="{width}" '
            'style="border-collapse: collapse; border-color: #999999;">'
            f'<thead><tr bgcolor="#e6e9f4">{head}</tr></thead>'
            f"<tbody>{''.join(body)}</tbody></table>")


def _key_values(kv: KeyValues) -> str:
    rows = "".join(f"<tr><td><b>{escape(k)}</b></td><td>{escape(v)}</td></tr>"
                   for k, v, _ in kv.rows)
    return f'<table cellspacing="0" cellpadding="2">{rows}</table>'


def qt_html(blocks) -> str:
    """The blocks in the subset of HTML that QTextDocument understands."""
    parts = []
    for b in blocks:
        if isinstance(b, Heading):
            size = 15 if b.level == 1 else 12
            parts.append(f'<p style="font-size:{size}pt; margin-top:10px;"><b>'
                         f"{escape(b.text)}</b></p>")
        elif isinstance(b, KeyValues):
            parts.append(_key_values(b))
        elif isinstance(b, Table):
            parts.append(_table(b))
        elif isinstance(b, Para):
            if b.kind == "formula":
                parts.append(f'<pre style="font-family:\'{MONO}\'; font-size:7.5pt;">'
                             f"{escape(b.text)}</pre>")
            elif b.kind == "warning":
                parts.append(f'<p style="color:#c00000"><b>{escape(b.text)}</b></p>')
            else:
                parts.append(f"<p>{escape(b.text)}</p>")
    return "\n".join(parts)


def _segments(rep: Report):
    """Runs of text blocks and runs of figures, in report order."""
    out: list[tuple[str, list]] = []
    blocks = rep.blocks
    for i, b in enumerate(blocks):
        if isinstance(b, Heading) and i + 1 < len(blocks) and isinstance(blocks[i + 1], Figure):
            continue  # the figure pages have their captions; a lone heading would be orphaned
        kind = "figures" if isinstance(b, Figure) else "text"
        if out and out[-1][0] == kind:
            out[-1][1].append(b)
        else:
            out.append((kind, [b]))
    return out


def _document(blocks, writer, width, height) -> QTextDocument:
    doc = QTextDocument()
    doc.documentLayout().setPaintDevice(writer)  # lay out with the PDF's own font metrics
    doc.setDefaultFont(QFont(FONT, 8))
    doc.setDocumentMargin(0)
    doc.setHtml(qt_html(blocks))
    doc.setPageSize(QSizeF(width, height))
    return doc


def _draw_text_page(painter, doc, i, width, height) -> None:
    painter.save()
    painter.translate(0, -i * height)
    doc.drawContents(painter, QRectF(0, i * height, width, height))
    painter.restore()


def _renderer(fig: Figure) -> QSvgRenderer:
    """One parsed SVG per figure (parsing is most of the cost of a plot page)."""
    r = getattr(fig, "_renderer", None)
    if r is None:
        # QtSvg does not walk matplotlib's list of fallback families (it drew bold): name one.
        svg = _FAMILIES.sub(f"font-family: '{FONT}'; font-weight: normal".encode(), fig.svg)
        r = QSvgRenderer(QByteArray(svg))
        fig._renderer = r  # type: ignore[attr-defined]  # a cache kept on the report's Figure
    return r


def _figure_height(fig: Figure, width) -> float:
    box = _renderer(fig).viewBoxF()
    return width * box.height() / box.width() if box.width() > 0 else width * 0.55


def _draw_figures(painter, figs, width, caption_h) -> None:
    y = 0.0
    for fig in figs:
        painter.setFont(QFont(FONT, 10, QFont.Weight.Bold))
        painter.setPen(QColor("#222222"))
        painter.drawText(QRectF(0, y, width, caption_h), Qt.AlignmentFlag.AlignLeft
                         | Qt.AlignmentFlag.AlignVCenter, fig.title)
        y += caption_h
        h = _figure_height(fig, width)
        _renderer(fig).render(painter, QRectF(0, y, width, h))
        y += h + caption_h * 0.6


def _figure_pages(figs, width, height, caption_h):
    """Figures packed onto pages, as many as fit one under another (two, at A4 and 7.2×3.9″)."""
    pages: list[list] = []
    current: list = []
    used = 0.0
    for fig in figs:
        need = caption_h * 1.6 + _figure_height(fig, width)
        if current and used + need > height:
            pages.append(current)
            current, used = [], 0.0
        current.append(fig)
        used += need
    if current:
        pages.append(current)
    return pages


def render(rep: Report) -> bytes:
    """The whole PDF in memory: QPdfWriter reports no write errors, so it never sees a file."""
    register_fonts()
    buffer = QBuffer()
    buffer.open(QIODevice.OpenModeFlag.WriteOnly)
    writer = QPdfWriter(buffer)
    writer.setResolution(DPI)
    writer.setPageSize(QPageSize(QPageSize.PageSizeId.A4))
    writer.setPageMargins(QMarginsF(15, 12, 15, 10), QPageLayout.Unit.Millimeter)
    writer.setTitle(rep.title)
    writer.setCreator(f"PhotoTheo {core.__version__}")
    area = writer.pageLayout().paintRectPixels(DPI)
    width, full = float(area.width()), float(area.height())
    footer = DPI * 0.3  # ~7.6 mm for the page number
    height = full - footer
    caption_h = DPI * 0.22
    pages = []
    for kind, blocks in _segments(rep):
        if kind == "text":
            doc = _document(blocks, writer, width, height)
            pages += [partial(_draw_text_page, doc=doc, i=i, width=width, height=height)
                      for i in range(doc.pageCount())]
        else:
            pages += [partial(_draw_figures, figs=figs, width=width, caption_h=caption_h)
                      for figs in _figure_pages(blocks, width, height, caption_h)]
    painter = QPainter()
    if not painter.begin(writer):
        raise PhotoTheoError("the PDF could not be started (QPainter.begin failed)")
    try:
        for n, draw in enumerate(pages, start=1):
            if n > 1:
                writer.newPage()
            draw(painter)
            painter.setFont(QFont(FONT, 7))
            painter.setPen(QColor("#555555"))
            foot = QRectF(0, full - footer * 0.8, width, footer * 0.8)
            painter.drawText(foot, Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignBottom,
                             rep.title)
            painter.drawText(foot, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignBottom,
                             text("report.page", rep.lang, i=n, n=len(pages)))
    finally:
        ended = painter.end()
    data = bytes(buffer.data().data())
    buffer.close()
    if not ended or not data.startswith(b"%PDF") or b"%%EOF" not in data[-64:]:
        raise PhotoTheoError(msg("report.error.pdf_failed"))
    return data


def write(path, rep: Report) -> None:
    try:
        data = render(rep)  # a failure here leaves the file system untouched
    except PhotoTheoError as exc:
        raise PhotoTheoError(msg("report.error.pdf", path=os.fspath(path),
                                 reason=message_of(exc))) from None
    atomic.write_bytes(path, data)
