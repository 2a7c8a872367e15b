"""What the plate view draws over the scan: the markers of measured points and fiducial marks
(moved, not made anew, when the book changes), the predictions of unmeasured points and the
residual vectors. A mixin of ``PlateView``, which gives the scene and the signals."""

from __future__ import annotations

from typing import TYPE_CHECKING

from app.gui.plates.plate_items import MarkerItem, PredictionItem, ResidualItem
from app.scan.overlay import Mark, Prediction, Residual

if TYPE_CHECKING:
    from PySide6.QtCore import SignalInstance
    from PySide6.QtWidgets import QGraphicsView

    _View = QGraphicsView  # what the mixin is mixed into: its scene, viewport and signals
else:
    _View = object


class PlateOverlays(_View):
    """The overlays of a ``PlateView``; it makes ``markers``, ``predictions`` and
    ``_overlay_items`` in its ``__init__``."""

    if TYPE_CHECKING:  # given by PlateView
        markers: dict[tuple[str, str], MarkerItem]
        predictions: list[Prediction]
        _overlay_items: list
        exaggeration: float
        moved: SignalInstance
        fiducial_moved: SignalInstance

        def centre_on(self, u: float, v: float, scale: float | None = None) -> None: ...

        def scale_factor(self) -> float: ...

    def set_marks(self, marks: list[Mark], movable: bool = True) -> None:
        """Markers for ``marks``; those already shown are moved, not made anew (a marker may be
        the one under the mouse)."""
        wanted = {(m.kind, m.name): m for m in marks}
        for key in [k for k in self.markers if k not in wanted]:
            self.scene().removeItem(self.markers.pop(key))
        for key, m in wanted.items():
            item = self.markers.get(key)
            if item is None:
                item = MarkerItem(m.name, m.kind, movable, self._item_moved)
                self.scene().addItem(item)
                self.markers[key] = item
            item.setFlag(item.GraphicsItemFlag.ItemIsMovable, movable)
            item.setPos(m.u, m.v)

    def set_predictions(self, predictions: list[Prediction]) -> None:
        self.predictions = list(predictions)
        self._replace_overlay(PredictionItem, [PredictionItem(p) for p in predictions])

    def set_residuals(self, residuals: list[Residual], exaggeration: float) -> None:
        self.exaggeration = exaggeration
        self._replace_overlay(ResidualItem, [ResidualItem(r, exaggeration) for r in residuals])

    def _replace_overlay(self, kind, items) -> None:
        for item in [i for i in self._overlay_items if isinstance(i, kind)]:
            self.scene().removeItem(item)
            self._overlay_items.remove(item)
        for item in items:
            self.scene().addItem(item)
            self._overlay_items.append(item)
        self.viewport().update()

    def select(self, name: str | None) -> None:
        for (_kind, n), item in self.markers.items():
            item.selected = n == name
            item.update()

    def next_unmeasured(self, after: str | None = None) -> str | None:
        """Centre on the prediction after ``after`` (in the order given), wrapping; its name."""
        if not self.predictions:
            return None
        names = [p.name for p in self.predictions]
        i = (names.index(after) + 1) % len(names) if after in names else 0
        p = self.predictions[i]
        self.centre_on(p.u, p.v, max(self.scale_factor(), 1.0))
        return p.name

    def _item_moved(self, name: str, kind: str, u: float, v: float) -> None:
        (self.fiducial_moved if kind == "fiducial" else self.moved).emit(name, u, v)
