"""The plate view's overlay items: markers keep their size on screen, ellipses and vectors live
in pixel coordinates (their size is the data's)."""

from __future__ import annotations

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QBrush, QColor, QFont, QFontMetricsF, QPainterPath, QPen
from PySide6.QtWidgets import (
    QGraphicsEllipseItem,
    QGraphicsItem,
    QGraphicsLineItem,
    QGraphicsObject,
)

from app.scan.overlay import Prediction, Residual

COLOURS = {"point": QColor(255, 80, 40), "fiducial": QColor(40, 200, 255),
           "prediction": QColor(255, 220, 0), "residual": QColor(255, 60, 200),
           "selected": QColor(80, 255, 80), "matched": QColor(40, 255, 220)}
SIZE = 9  # half the marker's size on screen, px


def _pen(colour: QColor, width: float = 1.5) -> QPen:
    pen = QPen(colour, width)
    pen.setCosmetic(True)
    return pen


def _label_font() -> QFont:
    font = QFont()
    font.setPointSize(9)
    return font


def label_rect(item: QGraphicsItem, name: str) -> QRectF:
    """Where an item's name is drawn (its own coordinates, screen px): right of the marker, or
    left of it on the scan's right half, so that a mark near the right edge of a fitted scan
    keeps its name in view (the scene is the scan padded alike on every side)."""
    fm = QFontMetricsF(_label_font())
    width, scene = fm.horizontalAdvance(name), item.scene()
    left = scene is not None and item.scenePos().x() > scene.sceneRect().center().x()
    x = -SIZE - 4 - width if left else SIZE + 4
    return QRectF(x, -SIZE + 8 - fm.ascent(), width, fm.height())


def _reach(name: str) -> float:
    """How far a name may reach either side of its marker: the bounding rect holds both."""
    return SIZE + 6 + QFontMetricsF(_label_font()).horizontalAdvance(name)


class MarkerItem(QGraphicsObject):
    """A cross in a circle (a point; dashed for one found by matching and not yet accepted) or a
    square (a fiducial), its name beside it. Movable ones report where they were dropped through
    ``on_moved(name, kind, u, v)``."""

    def __init__(self, name: str, kind: str, movable: bool, on_moved=None):
        super().__init__()
        self.name, self.kind, self.on_moved = name, kind, on_moved
        self.selected = False
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemIgnoresTransformations)
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemIsMovable, movable)
        self.setCursor(Qt.CursorShape.SizeAllCursor if movable else Qt.CursorShape.CrossCursor)
        self.setZValue(3)
        self._pressed_at: QPointF | None = None

    def boundingRect(self) -> QRectF:
        r = _reach(self.name)
        return QRectF(-r, -SIZE - 2, 2 * r, 2 * SIZE + 4)

    def shape(self) -> QPainterPath:
        path = QPainterPath()
        path.addEllipse(QPointF(0, 0), SIZE + 2, SIZE + 2)
        return path

    def paint(self, painter, _option, _widget=None) -> None:
        colour = COLOURS["selected"] if self.selected else COLOURS[self.kind]
        for width, c in ((3.5, QColor(0, 0, 0, 160)), (1.5, colour)):
            pen = _pen(c, width)
            if self.kind == "matched":
                pen.setStyle(Qt.PenStyle.DashLine)
            painter.setPen(pen)
            painter.setBrush(Qt.BrushStyle.NoBrush)
            if self.kind == "fiducial":
                painter.drawRect(QRectF(-SIZE, -SIZE, 2 * SIZE, 2 * SIZE))
            else:
                painter.drawEllipse(QPointF(0, 0), SIZE, SIZE)
            gap = 3  # the centre stays clear: the pixel under it must be seen
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                painter.drawLine(QPointF(dx * gap, dy * gap),
                                 QPointF(dx * (SIZE + 2), dy * (SIZE + 2)))
        painter.setFont(_label_font())
        painter.setPen(colour)
        painter.drawText(QPointF(label_rect(self, self.name).left(), -SIZE + 8), self.name)

    def mousePressEvent(self, event):
        self._pressed_at = self.pos()
        super().mousePressEvent(event)

    def mouseReleaseEvent(self, event):
        super().mouseReleaseEvent(event)
        start, self._pressed_at = self._pressed_at, None
        if start is not None and self.pos() != start and self.on_moved is not None:
            self.on_moved(self.name, self.kind, self.pos().x(), self.pos().y())


class PredictionItem(QGraphicsEllipseItem):
    """The 1σ ellipse of a prediction, in pixels, with a diamond marker of fixed screen size."""

    def __init__(self, p: Prediction):
        a, b, angle = p.ellipse()
        super().__init__(-a, -b, 2 * a, 2 * b)
        self.name = p.name
        self.setPos(p.u, p.v)
        self.setRotation(angle)
        self.setPen(_pen(COLOURS["prediction"], 1.2))
        self.setBrush(QBrush(QColor(255, 220, 0, 40)))
        self.setZValue(2)
        self.diamond = _Diamond(p.name, self)


class _Diamond(QGraphicsItem):
    def __init__(self, name: str, parent):
        super().__init__(parent)
        self.name = name
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemIgnoresTransformations)
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemIgnoresParentOpacity)

    def boundingRect(self) -> QRectF:
        r = _reach(self.name)
        return QRectF(-r, -SIZE - 2, 2 * r, 2 * SIZE + 4)

    def paint(self, painter, _option, _widget=None) -> None:
        colour = COLOURS["prediction"]
        path = QPainterPath()
        path.moveTo(0, -SIZE)
        path.lineTo(SIZE, 0)
        path.lineTo(0, SIZE)
        path.lineTo(-SIZE, 0)
        path.closeSubpath()
        for width, c in ((3.0, QColor(0, 0, 0, 160)), (1.2, colour)):
            painter.setPen(QPen(c, width, Qt.PenStyle.DashLine))
            painter.drawPath(path)
        painter.setPen(colour)
        painter.setFont(_label_font())
        painter.drawText(QPointF(label_rect(self, self.name).left(), -SIZE + 8), self.name)


class ResidualItem(QGraphicsLineItem):
    """The residual vector drawn ``exaggeration`` times its length (the view states the factor)."""

    def __init__(self, r: Residual, exaggeration: float):
        super().__init__(r.u, r.v, r.u + exaggeration * r.du, r.v + exaggeration * r.dv)
        self.name = r.name
        self.setPen(_pen(COLOURS["residual"], 2.0))
        self.setZValue(2.5)
