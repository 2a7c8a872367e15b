"""What the plate stage and its Find marks share: the undo command of a fiducial mark and the
plate setup of a station."""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication

translate = QCoreApplication.translate


@dataclass
class SetFiducial:
    """A fiducial mark of a plate measured or moved. The station is ``plate``, not ``station``:
    the window runs commands with a station through that table's model."""

    plate: str
    index: int
    old: object
    new: object

    def describe(self) -> str:
        return translate("Plates", "fiducial %1 of plate %2").replace(
            "%1", getattr(self.new, "name", "")).replace("%2", self.plate)

    def do(self, fb) -> None:
        fb.plates[self.plate].fiducials[self.index] = self.new

    def undo(self, fb) -> None:
        fb.plates[self.plate].fiducials[self.index] = self.old


def plate_of(fb, station: str):
    return (getattr(fb, "plates", None) or {}).get(station)
