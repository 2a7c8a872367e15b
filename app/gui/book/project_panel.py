"""The project's description, camera and how to read and solve the field book."""

from __future__ import annotations

import math
from typing import TypeVar

from PySide6.QtCore import Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFormLayout,
    QLabel,
    QLineEdit,
    QWidget,
)

from app.gui.book.spinbox import NumberBox
from app.i18n import current_language
from app.model import project_value
from app.plots import is_plate
from core.base.angles import format_angle, parse_angle
from core.base.errors import AngleError
from core.base.messages import message_of, msg, render
from core.base.messages import text as catalogue_text
from core.base.vocab import (
    FOCAL_MM,
    FRAMES,
    MODELS,
    PLATES,
    SIGMA_DIR_ARCSEC,
    SIGMA_XZ_UM,
    STATIONS,
    UNITS,
    VERTICALS,
    Frame,
    plain,
)
from core.book.fieldbook import ADJUSTMENTS, SIGMA_ENH_M

_W = TypeVar("_W", bound=QWidget)


def form_label(form: QFormLayout, field: QWidget) -> QLabel:
    """The label a form row of ``field`` was made with (``addRow(text, field)`` makes a QLabel)."""
    label = form.labelForField(field)
    if not isinstance(label, QLabel):
        raise TypeError(f"{field!r} has no label in its form")
    return label


FIELD_MIN_WIDTH = 110  # px


def panel_form(owner: QWidget) -> QFormLayout:
    """The form of a panel of fields: narrow margins, and a long label on a row of its own."""
    form = QFormLayout(owner)
    form.setContentsMargins(4, 4, 4, 4)
    form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
    return form
COMBO_ROOM = 34  # px beside a combo's text: its frame and arrow


class ProjectPanel(QWidget):
    """Every widget edits one project key ('settings.model', 'focal.L', 'meta.name', ...).

    A change is announced as ``changed(key, old, new)`` so the window can push it on the undo
    stack; ``load(fb)`` shows a field book without announcing anything.
    """

    changed = Signal(str, object, object)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.fieldbook = None
        self._loading = False
        self.form = panel_form(self)
        self.widgets: dict[str, QWidget] = {}
        for key in ("meta.name", "meta.operator", "meta.date", "meta.camera"):
            self._line(key)
        for st in STATIONS:
            box = NumberBox()
            box.setRange(*FOCAL_MM)
            box.setDecimals(3)
            box.setSuffix(" mm")
            box.committed.connect(lambda v, k=f"focal.{st}": self._emit(k, v))
            self._add(f"focal.{st}", box)
        self._combo("settings.plate", PLATES, editable=True)
        self._combo("settings.angle_unit", plain(UNITS))
        self._combo("settings.vertical", plain(VERTICALS))
        self._combo("settings.frame", plain(FRAMES))
        self._line("settings.base_azimuth")
        self._combo("settings.model", plain(MODELS))
        for key, limits, suffix in (("settings.sigma_xz_um", SIGMA_XZ_UM, " µm"),
                                    ("settings.sigma_dir_arcsec", SIGMA_DIR_ARCSEC, " ″")):
            box = NumberBox()
            box.setRange(*limits)
            box.setDecimals(2)
            box.setSuffix(suffix)
            box.committed.connect(lambda v, k=key: self._emit(k, v))
            self._add(key, box)
        check = QCheckBox()
        check.toggled.connect(lambda on: self._emit("settings.weighted", bool(on)))
        self._add("settings.weighted", check)
        self._combined_fields()
        self.retranslate()

    def _widget(self, key: str, kind: type[_W]) -> _W:
        """The widget of ``key``, known to be a ``kind`` (a line, combo, number or check box)."""
        widget = self.widgets[key]
        if not isinstance(widget, kind):
            raise TypeError(f"{key}: {type(widget).__name__}, not {kind.__name__}")
        return widget

    def _add(self, key, widget):
        self.widgets[key] = widget
        self.form.addRow(key, widget)
        form_label(self.form, widget).setWordWrap(True)  # a narrow panel: two lines, not cut

    def _line(self, key):
        edit = QLineEdit()
        # a field never narrower than this: a long label (Russian) goes above it instead of
        # squeezing it to a few letters (WrapLongRows wraps a row that cannot fit both)
        edit.setMinimumWidth(FIELD_MIN_WIDTH)
        edit.editingFinished.connect(lambda k=key, e=edit: self._line_done(k, e.text()))
        self._add(key, edit)

    def _combo(self, key, values, editable=False):
        box = QComboBox()
        box.setMinimumWidth(FIELD_MIN_WIDTH)
        box.setEditable(editable)
        for v in values:
            box.addItem(v, v)
        box.currentIndexChanged.connect(
            lambda _i, k=key, b=box: self._emit(k, b.currentData() or b.currentText()))
        if editable and (line := box.lineEdit()) is not None:
            line.editingFinished.connect(
                lambda k=key, b=box: self._plate_done(k, b))
        self._add(key, box)

    def retranslate(self) -> None:
        labels = {
            "meta.name": self.tr("Project"), "meta.operator": self.tr("Operator"),
            "meta.date": self.tr("Date"), "meta.camera": self.tr("Camera"),
            "focal.L": self.tr("Focal length, left"), "focal.R": self.tr("Focal length, right"),
            "settings.plate": self.tr("Plate format"), "settings.angle_unit": self.tr("Angle unit"),
            "settings.vertical": self.tr("Vertical angles"), "settings.frame": self.tr("Frame"),
            "settings.base_azimuth": self.tr("Base azimuth"), "settings.model": self.tr("Model"),
            "settings.sigma_xz_um": self.tr("σ of x, z"),
            "settings.sigma_dir_arcsec": self.tr("σ of directions"),
            "settings.weighted": self.tr("Weighting"),
        }
        suffixes = {"focal.L": self.tr(" mm"), "focal.R": self.tr(" mm"),
                    "settings.sigma_xz_um": self.tr(" µm")}
        for key, suffix in suffixes.items():
            self._widget(key, NumberBox).setSuffix(suffix)
        self.widgets["settings.angle_unit"].setToolTip(self.tr(
            "How angles are shown. A bare number is always decimal degrees (gon with gon); "
            "type DMS with its marks or spaces: 330°51'29.5\" or 330 51 29.5"))
        items = {
            "settings.angle_unit": {"dms": self.tr("DMS"), "deg": self.tr("degrees"),
                                    "gon": self.tr("gon")},
            "settings.vertical": {"elevation": self.tr("elevation β"),
                                  "zenith": self.tr("zenith distance Z")},
            "settings.frame": {"azimuth": self.tr("azimuth"), "base": self.tr("base")},
            "settings.model": {"general": self.tr("general (α, ω, κ)"),
                               "convergent": self.tr("convergent (α)"),
                               "uniform": self.tr("uniformly deviated (one α)")},
        }
        for key, text in labels.items():
            form_label(self.form, self.widgets[key]).setText(text)
        for key, names in items.items():
            box = self._widget(key, QComboBox)
            for i in range(box.count()):
                box.setItemText(i, names.get(box.itemData(i), box.itemData(i)))
        self._widget("settings.weighted", QCheckBox).setText(self.tr("propagate direction σ"))
        self._adjustment_words()
        for widget in self.widgets.values():
            if isinstance(widget, QComboBox):  # its longest choice whole, in this language
                fm = widget.fontMetrics()
                longest = max((fm.horizontalAdvance(widget.itemText(i))
                               for i in range(widget.count())), default=0)
                widget.setMinimumWidth(max(FIELD_MIN_WIDTH, longest + COMBO_ROOM))

    def _combined_fields(self) -> None:
        """§14: the adjustment, the σ of control coordinates and the variance components."""
        self._combo("settings.adjustment", ADJUSTMENTS)
        box = NumberBox()
        box.setRange(*SIGMA_ENH_M)
        box.setDecimals(3)
        box.setSuffix(" m")
        box.committed.connect(lambda v: self._emit("settings.sigma_enh_m", v))
        self._add("settings.sigma_enh_m", box)
        check = QCheckBox()
        check.toggled.connect(lambda on: self._emit("settings.variance_components", bool(on)))
        self._add("settings.variance_components", check)

    def _adjustment_words(self) -> None:
        """§14's combo in the message catalogue's words (gui.adjustment*), so it follows the
        window's language as the rest of the panel does."""
        lang = current_language()
        box = self._widget("settings.adjustment", QComboBox)
        form_label(self.form, box).setText(catalogue_text("gui.adjustment", lang))
        for i in range(box.count()):
            code = f"gui.adjustment.{box.itemData(i)}"
            box.setItemText(i, catalogue_text(code, lang) if box.itemData(i) in ADJUSTMENTS
                            else str(box.itemData(i)))
        box.setToolTip(catalogue_text("gui.adjustment.tip", lang))
        for key, code in (("settings.sigma_enh_m", "gui.sigma_enh"),
                          ("settings.variance_components", "gui.variance_components")):
            form_label(self.form, self.widgets[key]).setText(catalogue_text(code, lang))
            self.widgets[key].setToolTip(catalogue_text(f"{code}.tip", lang))

    def watch(self, document, language) -> None:
        """Follow ``document``: its values after a change or a new book, the focal lengths a
        solution found wrong (said in ``language()``)."""
        from app.gui.book.solution_text import focal_problems
        from app.gui.subscribe import subscribe

        events = document.events
        for event in (events.project, events.replaced):
            subscribe(self, event, lambda _e: self.load(document.fieldbook))
        subscribe(self, events.solution, lambda e: self.show_problems(
            focal_problems(e.solution, language())))

    def load(self, fb) -> None:
        self.fieldbook = fb
        self._loading = True
        try:
            for key, widget in self.widgets.items():
                value = project_value(fb, key)
                if isinstance(widget, QLineEdit):
                    if key == "settings.base_azimuth":
                        value = format_angle(float(value), fb.settings.angle_unit)
                    widget.setText(str(value))
                    widget.setCursorPosition(0)  # a long name shows its beginning
                    widget.setToolTip(str(value))
                elif isinstance(widget, NumberBox):
                    ok = isinstance(value, (int, float)) and math.isfinite(value)
                    widget.set_quietly(float(value) if ok else widget.minimum())
                elif isinstance(widget, QCheckBox):
                    widget.setChecked(bool(value))
                elif isinstance(widget, QComboBox):
                    i = widget.findData(value)
                    if i < 0:
                        widget.addItem(str(value), str(value))
                        i = widget.count() - 1
                    widget.setCurrentIndex(i)
            self.widgets["settings.base_azimuth"].setEnabled(fb.settings.frame == Frame.BASE)
        finally:
            self._loading = False

    def show_problems(self, problems: dict[str, str]) -> None:
        """Tint the fields the solution found wrong ({"focal.L": message}); clear the others."""
        for st in STATIONS:
            key = f"focal.{st}"
            _refuse(self.widgets[key], problems.get(key))

    def _line_done(self, key, text):
        if key == "settings.base_azimuth":
            edit = self._widget(key, QLineEdit)
            unit = self.fieldbook.settings.angle_unit if self.fieldbook else "deg"
            try:
                value = parse_angle(text, unit)
                if not -360.0 <= value <= 720.0:
                    raise AngleError(msg("settings.direction", text=text))
            except (AngleError, ValueError) as exc:
                _refuse(edit, render(message_of(exc), current_language()))
                return
            _refuse(edit, None)
            # As on the command line: a direction angle of 400 is 40°.
            self._emit(key, value % 360.0)
            if self.fieldbook is not None:
                edit.setText(format_angle(self.fieldbook.settings.base_azimuth, unit))
            return
        self._emit(key, text.strip())

    def _plate_done(self, key, box):
        """A plate format is a size in cm ("18x24"); anything else is refused, not guessed."""
        text = box.currentText().strip()
        if not is_plate(text):
            _refuse(box, self.tr("%1 is not a plate format: write its size in cm, like 18x24")
                    .replace("%1", repr(text)))
            return
        _refuse(box, None)
        self._emit(key, text)

    def _emit(self, key, value):
        if key == "settings.plate" and not is_plate(str(value)):
            return
        if self._loading or self.fieldbook is None:
            return
        old = project_value(self.fieldbook, key)
        if old != value:
            self.changed.emit(key, old, value)


def _refuse(widget, message) -> None:
    """Tint ``widget`` and say why in its tooltip, or clear both with ``message`` None."""
    widget.setStyleSheet("" if message is None else "background: #ffcdcd")
    widget.setToolTip(message or "")
