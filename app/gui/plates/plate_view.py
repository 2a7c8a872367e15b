"""The plate view: a scan of any size, drawn tile by tile from its pyramid, with overlays.

Scene coordinates are the scan's pixel coordinates of §9: u right, v down, (0, 0) the
centre of the top-left pixel, so pixel (i, j) covers [i − ½, i + ½] × [j − ½, j + ½] and a click
maps to (u, v) by the view's transform alone. The tiles are drawn in ``drawBackground`` from the
level whose pixels are just finer than the screen's; converted tiles are kept in an LRU cache.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
from PySide6.QtCore import QPointF, QRect, QRectF, Qt, QTimer, Signal
from PySide6.QtGui import QColor, QImage, QPainter, QPen
from PySide6.QtWidgets import QGraphicsScene, QGraphicsView

from app.gui.plates.plate_items import MarkerItem, ResidualItem
from app.gui.plates.plate_overlays import PlateOverlays
from app.scan.centring import refine_mark
from app.scan.overlay import Prediction
from app.scan.pyramid import TILE, Pyramid
from app.scan.reader import ScanError, ScanInfo

MAX_SCALE = 64.0  # screen px per scan px
SETTLE_MS = 150
LOUPE_RADIUS, LOUPE_ZOOM = 12, 8


def to_qimage(a: np.ndarray, lut: np.ndarray | None) -> QImage:
    """A tile as an RGB32 QImage (the format QPainter draws fastest), grey values through lut."""
    g = np.ascontiguousarray(lut[a] if lut is not None else a)
    h, w = g.shape[:2]
    if g.ndim == 2:
        img = QImage(g.data, w, h, w, QImage.Format.Format_Grayscale8)
    else:
        img = QImage(g.data, w, h, 3 * w, QImage.Format.Format_RGB888)
    return img.convertToFormat(QImage.Format.Format_RGB32)  # a copy: g may go


def _pixel_centre(pos) -> QPointF:
    pos = QPointF(pos)
    if pos.x() == int(pos.x()) and pos.y() == int(pos.y()):
        pos += QPointF(0.5, 0.5)
    return pos


class PlateView(PlateOverlays, QGraphicsView):
    clicked = Signal(float, float)  # u, v px (refined when ``refine`` is on)
    moved = Signal(str, float, float)  # a measured point dragged to u, v
    fiducial_moved = Signal(str, float, float)
    cursor_moved = Signal(float, float)
    #: the scan was changed on disk under its memory map (a ScanError): the view lets it go
    source_lost = Signal(object)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setScene(QGraphicsScene(self))
        self.info: ScanInfo | None = None
        self.pyramid: Pyramid | None = None
        self._preview: QImage | None = None
        self._lut: np.ndarray | None = None
        self.clip_percent = 0.0
        self._tiles: OrderedDict = OrderedDict()
        self.tile_budget = 300  # RGB32 256² tiles: 79 MB; a 1920×1080 view shows ≤ 190
        self.exaggeration = 1.0
        self.loupe = False
        self.refine = False
        self._mouse: QPointF | None = None
        self._press: QPointF | None = None
        self._fitted = False
        self._zoom_anchor: tuple | None = None  # (viewport point, scene point, view state)
        # While the view moves, tiles are drawn without smoothing (half the cost of a frame at
        # 1920×1080); SETTLE_MS after the last step the picture is drawn smooth again.
        self._moving = False
        self._settle = QTimer(self)
        self._settle.setSingleShot(True)
        self._settle.setInterval(SETTLE_MS)
        self._settle.timeout.connect(self._settled)
        self.markers: dict[tuple[str, str], MarkerItem] = {}
        self.predictions: list[Prediction] = []
        self._overlay_items: list = []
        self.setDragMode(QGraphicsView.DragMode.ScrollHandDrag)
        self.setTransformationAnchor(QGraphicsView.ViewportAnchor.NoAnchor)
        self.setResizeAnchor(QGraphicsView.ViewportAnchor.AnchorViewCenter)
        # corner texts and the loupe are drawn in viewport coordinates: no scrolled copies
        self.setViewportUpdateMode(QGraphicsView.ViewportUpdateMode.FullViewportUpdate)
        self.setBackgroundBrush(QColor(48, 48, 48))
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)  # pan by drag
        self.setVerticalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.setMouseTracking(True)
        self.viewport().setCursor(Qt.CursorShape.CrossCursor)

    # -- the image ----------------------------------------------------------------------------

    def image_rect(self) -> QRectF:
        return QRectF(-0.5, -0.5, self.info.width, self.info.height) if self.info else QRectF()

    def set_info(self, info: ScanInfo | None) -> None:
        """A new scan (its size known, no pixels yet): clears the picture, fits the view."""
        self.info, self.pyramid, self._preview = info, None, None
        self._tiles.clear()
        if info is None:
            self.scene().setSceneRect(QRectF(0, 0, 1, 1))
        else:
            r, m = self.image_rect(), max(info.width, info.height)
            self.scene().setSceneRect(r.adjusted(-m, -m, m, m))  # any point can be centred
            self.fit()
        self.viewport().update()

    def set_preview(self, small: np.ndarray) -> None:
        lut = None
        if small.dtype == np.uint16:
            lo, hi = np.percentile(small, [0.5, 99.5])
            x = np.arange(65536, dtype=np.float32)
            lut = np.clip((x - lo) * (255.0 / max(hi - lo, 1.0)) + 0.5, 0, 255).astype(np.uint8)
        self._preview = to_qimage(small, lut)
        self.viewport().update()

    def set_pyramid(self, pyramid: Pyramid) -> None:
        if self.info is None or (self.info.width, self.info.height) != (pyramid.width,
                                                                        pyramid.height):
            self.set_info(pyramid.info)
        self.pyramid = pyramid
        self.set_contrast(self.clip_percent if self.clip_percent or pyramid.info.dtype
                          == np.uint8 else 0.5)

    def set_contrast(self, clip_percent: float) -> None:
        """Stretch between the ``clip_percent`` and 100 − ``clip_percent`` percentiles."""
        self.clip_percent = clip_percent
        p = self.pyramid
        if p is not None:
            identity = p.info.dtype == np.uint8 and clip_percent <= 0
            self._lut = None if identity else p.lut(clip_percent)
            self._tiles.clear()
        self.viewport().update()

    # -- view ---------------------------------------------------------------------------------

    def scale_factor(self) -> float:
        return self.transform().m11()

    def fit(self) -> None:
        """The whole scan in view; kept fitted through resizes until the user zooms or pans."""
        if self.info is not None:
            self.resetTransform()
            self.fitInView(self.image_rect(), Qt.AspectRatioMode.KeepAspectRatio)
            self._fitted = True

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        if self._fitted:
            self.fit()

    def _fit_scale(self) -> float:
        if self.info is None:
            return 1.0
        vp = self.viewport().rect()
        return min(vp.width() / self.info.width, vp.height() / self.info.height)

    def zoom_by(self, factor: float, at: QPointF | None = None) -> None:
        """Zoom by ``factor`` keeping the scan point under ``at`` (viewport px) where it is."""
        s = self.scale_factor()
        new = min(max(s * factor, self._fit_scale() / 4), MAX_SCALE)
        if new == s:
            return
        self._fitted = False
        at = _pixel_centre(at if at is not None else QPointF(self.viewport().rect().center()))
        before = self.viewportTransform().inverted()[0].map(at)
        last = self._zoom_anchor
        if last is not None and last[0] == at and last[2] == self._view_state():
            before = last[1]  # the same wheel gesture: keep its exact point, not one rounded
        self._moved()
        self.scale(new / s, new / s)
        self._scroll_by(at - self.viewportTransform().map(before))
        self._zoom_anchor = (at, before, self._view_state())
        self.viewport().update()

    def _moved(self) -> None:
        self._moving = True
        self._settle.start()

    def _settled(self) -> None:
        self._moving = False
        self.viewport().update()

    def scrollContentsBy(self, dx: int, dy: int) -> None:
        self._moved()
        super().scrollContentsBy(dx, dy)

    def _view_state(self) -> tuple:
        return (self.horizontalScrollBar().value(), self.verticalScrollBar().value(),
                self.scale_factor())

    def _scroll_by(self, d: QPointF) -> None:
        """Move the picture by d viewport px (to the nearest pixel: scrolling is in pixels)."""
        h, v = self.horizontalScrollBar(), self.verticalScrollBar()
        h.setValue(h.value() - round(d.x()))
        v.setValue(v.value() - round(d.y()))

    def centre_on(self, u: float, v: float, scale: float | None = None) -> None:
        self._fitted = False
        if scale is not None:
            self.scale(scale / self.scale_factor(), scale / self.scale_factor())
        self.centerOn(QPointF(u, v))

    def level_for_scale(self, scale: float) -> int:
        if self.pyramid is None or scale >= 1:
            return 0
        return min(int(math.floor(math.log2(1 / scale))), len(self.pyramid.levels) - 1)

    def _tile_image(self, k: int, tx: int, ty: int) -> QImage:
        key = (k, tx, ty)
        img = self._tiles.get(key)
        if img is None:
            assert self.pyramid is not None  # tiles are drawn only while a pyramid is shown
            img = to_qimage(self.pyramid.tile(k, tx, ty), self._lut)
            self._tiles[key] = img
            if len(self._tiles) > self.tile_budget:
                self._tiles.popitem(last=False)
        else:
            self._tiles.move_to_end(key)
        return img

    def drawBackground(self, painter: QPainter, rect: QRectF | QRect) -> None:
        painter.fillRect(rect, self.backgroundBrush())
        if self.info is None:
            return
        scale = self.scale_factor()
        image = self.image_rect()
        painter.setRenderHint(QPainter.RenderHint.SmoothPixmapTransform,
                              scale < 1 and not self._moving)
        if self.pyramid is None:
            if self._preview is not None:
                painter.drawImage(image, self._preview)
            return
        painter.save()
        painter.setClipRect(image)
        k = self.level_for_scale(scale)
        f = 2 ** k
        nx, ny = self.pyramid.tiles(k)
        area = QRectF(rect).intersected(image)
        tx0 = max(int((area.left() + 0.5) / f) // TILE, 0)
        tx1 = min(int((area.right() + 0.5) / f) // TILE, nx - 1)
        ty0 = max(int((area.top() + 0.5) / f) // TILE, 0)
        ty1 = min(int((area.bottom() + 0.5) / f) // TILE, ny - 1)
        try:
            for ty in range(ty0, ty1 + 1):
                for tx in range(tx0, tx1 + 1):
                    img = self._tile_image(k, tx, ty)
                    painter.drawImage(QRectF(tx * TILE * f - 0.5, ty * TILE * f - 0.5,
                                             img.width() * f, img.height() * f), img)
        except ScanError as exc:
            self._lose_source(exc)
        painter.restore()

    def _lose_source(self, exc: ScanError) -> None:
        """Stop reading a scan that changed on disk (reading on could kill the program); the
        panel says so after this paint."""
        self.pyramid = None
        self._tiles.clear()
        QTimer.singleShot(0, lambda: self.source_lost.emit(exc))

    def drawForeground(self, painter: QPainter, rect: QRectF | QRect) -> None:
        painter.save()
        painter.resetTransform()  # viewport coordinates
        if any(isinstance(i, ResidualItem) for i in self._overlay_items):
            text = self.tr("residual vectors × %1").replace("%1", f"{self.exaggeration:g}")
            painter.setPen(QColor(255, 255, 255))
            painter.fillRect(QRectF(6, self.viewport().height() - 24, 12 + 7 * len(text), 20),
                             QColor(0, 0, 0, 150))
            painter.drawText(QPointF(12, self.viewport().height() - 10), text)
        if self.loupe and self._mouse is not None and self.pyramid is not None:
            try:
                self._draw_loupe(painter, self._mouse, self.pyramid)
            except ScanError as exc:
                self._lose_source(exc)
        painter.restore()

    def _draw_loupe(self, painter: QPainter, mouse: QPointF, pyramid: Pyramid) -> None:
        p = self.scene_point(mouse)
        iu, iv, r = int(round(p.x())), int(round(p.y())), LOUPE_RADIUS
        level0 = pyramid.levels[0]
        h, w = level0.shape[:2]
        patch = np.zeros((2 * r + 1, 2 * r + 1) + level0.shape[2:], level0.dtype)
        x0, x1, y0, y1 = max(iu - r, 0), min(iu + r + 1, w), max(iv - r, 0), min(iv + r + 1, h)
        if x0 < x1 and y0 < y1:
            patch[y0 - (iv - r):y1 - (iv - r), x0 - (iu - r):x1 - (iu - r)] = \
                level0[y0:y1, x0:x1]
        img = to_qimage(patch, self._lut)
        side = (2 * r + 1) * LOUPE_ZOOM
        box = QRectF(self.viewport().width() - side - 10, 10, side, side)
        painter.setRenderHint(QPainter.RenderHint.SmoothPixmapTransform, False)
        painter.drawImage(box, img)
        painter.setPen(QPen(QColor(255, 255, 255), 1))
        painter.drawRect(box)
        cx = box.center().x() + (p.x() - iu) * LOUPE_ZOOM
        cy = box.center().y() + (p.y() - iv) * LOUPE_ZOOM
        painter.setPen(QPen(QColor(255, 60, 60), 1))
        painter.drawLine(QPointF(cx, box.top()), QPointF(cx, box.bottom()))
        painter.drawLine(QPointF(box.left(), cy), QPointF(box.right(), cy))

    # -- mouse --------------------------------------------------------------------------------

    def keyPressEvent(self, event) -> None:
        key = event.key()
        if key in (Qt.Key.Key_Plus, Qt.Key.Key_Equal):
            self.zoom_by(2 ** 0.5)
        elif key == Qt.Key.Key_Minus:
            self.zoom_by(2 ** -0.5)
        elif key in (Qt.Key.Key_0, Qt.Key.Key_Home):
            self.fit()
        else:
            super().keyPressEvent(event)

    def wheelEvent(self, event) -> None:
        steps = event.angleDelta().y() / 120.0 or event.pixelDelta().y() / 60.0
        if steps:
            self.zoom_by(2.0 ** (steps / 3), event.position())  # three notches double
        event.accept()

    def mousePressEvent(self, event) -> None:
        if event.button() == Qt.MouseButton.LeftButton:
            self._press = event.position()
        super().mousePressEvent(event)

    def mouseMoveEvent(self, event) -> None:
        self._mouse = event.position()
        p = self.scene_point(event.position())  # the point a click here would measure
        self.cursor_moved.emit(p.x(), p.y())
        super().mouseMoveEvent(event)
        if self.loupe:
            self.viewport().update()

    def mouseReleaseEvent(self, event) -> None:
        super().mouseReleaseEvent(event)
        self.viewport().setCursor(Qt.CursorShape.CrossCursor)
        press, self._press = self._press, None
        if press is not None and (event.position() - press).manhattanLength() > 3:
            self._fitted = False  # the user panned
        # a press and release in place is a measurement, on a marker too (re-measuring a mark
        # starts on it); a move of more than 3 px was a pan or a marker's drag
        if (event.button() != Qt.MouseButton.LeftButton or press is None
                or (event.position() - press).manhattanLength() > 3 or self.info is None):
            return
        p = self.scene_point(event.position())
        u, v = p.x(), p.y()
        if self.refine and self.pyramid is not None:
            try:
                better = refine_mark(self.pyramid.levels[0], u, v)
            except ScanError as exc:
                self._lose_source(exc)
                return
            if better is not None:
                u, v = better
        self.clicked.emit(u, v)

    def scene_point(self, pos: QPointF) -> QPointF:
        """Viewport position → (u, v), sub-pixel (mapToScene takes whole viewport pixels). A
        whole mouse position names a screen pixel; its centre is half a pixel further."""
        inv, _ok = self.viewportTransform().inverted()
        return inv.map(_pixel_centre(pos))

    def leaveEvent(self, event) -> None:
        self._mouse = None
        self.viewport().update()
        super().leaveEvent(event)
