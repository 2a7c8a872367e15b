"""The stations of the base (§10), edited as typed: 'objects.<key>' project values.

Each field keeps its text exactly as typed (a half-typed station stays, and the solution names
the problem); ``changed(key, old, new)`` goes on the window's undo stack like the project panel's.
"""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import QCheckBox, QGroupBox, QLineEdit

from app.gui.book.project_panel import FIELD_MIN_WIDTH, form_label, panel_form
from app.model import project_value

FIELDS = ("station_L", "station_R", "base_length", "base_dh", "refraction_k")


class StationsPanel(QGroupBox):
    changed = Signal(str, object, object)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.fieldbook = None
        self._loading = False
        self.form = panel_form(self)
        self.edits: dict[str, QLineEdit] = {}
        for key in FIELDS:
            edit = QLineEdit()
            # a long label wraps rather than squeeze it; E N H needs room for three numbers
            edit.setMinimumWidth(FIELD_MIN_WIDTH + 60 if key.startswith("station_")
                                 else FIELD_MIN_WIDTH)
            edit.editingFinished.connect(lambda k=key, e=edit: self._done(k, e.text()))
            self.edits[key] = edit
            self.form.addRow(key, edit)
            form_label(self.form, edit).setWordWrap(True)
        self.curvature = QCheckBox()
        self.curvature.toggled.connect(self._curvature)
        self.form.addRow("curvature", self.curvature)
        self.retranslate()

    def retranslate(self) -> None:
        self.setTitle(self.tr("Stations (object points)"))
        labels = {"station_L": self.tr("Station L: E N H, m"),
                  "station_R": self.tr("Station R: E N H, m"),
                  "base_length": self.tr("or base length, m"),
                  "base_dh": self.tr("base height difference, m"),
                  "refraction_k": self.tr("Refraction coefficient k")}
        for key, edit in self.edits.items():
            form_label(self.form, edit).setText(labels[key])
            edit.setPlaceholderText(self.tr("0.13") if key == "refraction_k" else "")
        form_label(self.form, self.curvature).setText(self.tr("Earth curvature"))
        self.edits["base_length"].setToolTip(self.tr(
            "With a base length (and the base azimuth of the project) station L stands at "
            "0, 0, 0 and station R follows from them"))

    def watch(self, document) -> None:
        """Follow ``document``: its station keys after a change or a new book."""
        from app.gui.subscribe import subscribe

        for event in (document.events.project, document.events.replaced):
            subscribe(self, event, lambda _e: self.load(document.fieldbook))

    def load(self, fieldbook) -> None:
        self.fieldbook = fieldbook
        self._loading = True
        try:
            for key, edit in self.edits.items():
                text = str(project_value(fieldbook, f"objects.{key}"))
                if edit.text() != text:
                    edit.setText(text)
            curv = str(project_value(fieldbook, "objects.curvature")).strip().lower()
            self.curvature.setChecked(curv not in ("off", "no", "false", "0", "нет", "выкл"))
        finally:
            self._loading = False

    def _done(self, key: str, text: str) -> None:
        if self._loading or self.fieldbook is None:
            return
        old = project_value(self.fieldbook, f"objects.{key}")
        if text.strip() != str(old).strip():
            self.changed.emit(f"objects.{key}", old, text.strip())

    def _curvature(self, on: bool) -> None:
        if self._loading or self.fieldbook is None:
            return
        old = project_value(self.fieldbook, "objects.curvature")
        self.changed.emit("objects.curvature", old, "" if on else "off")
