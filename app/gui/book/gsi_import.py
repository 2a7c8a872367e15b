"""File → Import directions…: a Leica GSI file into a station's table (§11).

The dialog previews what the file gives (λ, β, faces, spreads; bad lines by number); on OK the
directions are merged by point name as one undo step, asking first where a typed value differs.
The reading and the merge are pure (core.book.gsi, app.gsi_merge); this module only shows them.
"""

from __future__ import annotations

from PySide6.QtCore import QAbstractTableModel, QCoreApplication, QModelIndex, QSignalBlocker, Qt
from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QListWidget,
    QMessageBox,
    QPushButton,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from app.gsi_merge import plan_merge
from app.gui.tints import INVALID
from app.i18n import current_language
from core.base.angles import format_angle, parse_angle
from core.base.errors import AngleError, FieldBookError, printable
from core.base.messages import msg, render
from core.base.vocab import STATIONS, Station
from core.book.gsi import (
    OTHER_STATION,
    GsiError,
    GsiFile,
    GsiProblem,
    StationDirection,
    average_faces,
    read_gsi_file,
    reference_note,
    station_directions,
)
from resources.messages import ENGLISH

ROOT = QModelIndex()
translate = QCoreApplication.translate


def problem_text(p: GsiProblem) -> str:
    """A problem of the file in the interface language, in the dialog's words (codes
    ``gsi.dialog.<kind>``; the core's own message, meant for the command line, otherwise)."""
    code = f"gsi.dialog.{p.kind}"
    lang = current_language()
    if code not in ENGLISH:
        return p.render(lang)
    text = render(msg(code, **{**p.args, "word": printable(p.word),
                               "format": p.args.get("format", ""),
                               "first": p.args.get("first", ""), "ref": p.args.get("ref", "")}),
                  lang)
    return render(msg("gsi.dialog.line", line=p.line, text=text), lang) if p.line else text


def _seconds(value: float | None) -> str:
    return "" if value is None else f"{value:.1f}"


class PreviewModel(QAbstractTableModel):
    """The directions the file gives one station, and what the book holds for each."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.rows: list[StationDirection] = []
        self.status: dict[str, str] = {}
        self.unit = "dms"
        self.headers: list[str] = []
        self.retranslate()

    def retranslate(self) -> None:
        self.headers = [self.tr("Point"), "λ", "β", self.tr("Faces"), self.tr("Spread Hz (″)"),
                        self.tr("Spread V (″)"), self.tr("In the book")]
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, len(self.headers) - 1)

    def set_rows(self, rows, status, unit) -> None:
        self.beginResetModel()
        self.rows, self.status, self.unit = list(rows), dict(status), unit
        self.endResetModel()

    def rowCount(self, parent=ROOT):
        return 0 if parent.isValid() else len(self.rows)

    def columnCount(self, parent=ROOT):
        return 0 if parent.isValid() else len(self.headers)

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        if orientation == Qt.Orientation.Horizontal:
            return self.headers[section] if 0 <= section < len(self.headers) else None
        return str(section + 1)

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid() or not 0 <= index.row() < len(self.rows):
            return None
        r, col = self.rows[index.row()], index.column()
        d = r.source
        if role == Qt.ItemDataRole.DisplayRole:
            cells = [r.point, format_angle(r.lam, self.unit), format_angle(r.beta, self.unit),
                     d.faces, _seconds(d.spread_hz_arcsec), _seconds(d.spread_v_arcsec),
                     self.status.get(r.point, "")]
            return cells[col] if col < len(cells) else None
        if role == Qt.ItemDataRole.ToolTipRole and col == 3:
            if not d.both_faces:
                return self.tr("Seen in one face only: the collimation and index errors are "
                               "not cancelled")
            return self.tr("Face I − face II: Hz %1″, V index %2″").replace(
                "%1", f"{d.hz_faces_arcsec:.1f}").replace("%2", f"{d.index_arcsec:.1f}")
        if role == Qt.ItemDataRole.BackgroundRole and col == 3 and not d.both_faces:
            return INVALID.lighter(108)
        return None


class GsiImportDialog(QDialog):
    """Pick the file, the station, the reference sight and its azimuth; preview; OK imports."""

    def __init__(self, fieldbook, station: str = Station.L, path: str | None = None, parent=None,
                 folder: str = ""):
        super().__init__(parent)
        self.fieldbook = fieldbook
        self.folder = folder
        self.gsi: GsiFile | None = None
        self.error = ""
        self.directions: list[StationDirection] = []
        self.path_edit = QLineEdit()
        self.path_edit.setReadOnly(True)
        self.browse_button = QPushButton()
        self.browse_button.clicked.connect(self.browse)
        self.station_combo = QComboBox()
        for st in STATIONS:
            self.station_combo.addItem("", st)
        self.station_combo.setCurrentIndex(STATIONS.index(station))
        self.ref_combo = QComboBox()
        self.azimuth_edit = QLineEdit()
        self.frame_label = QLabel()
        self.frame_label.setWordWrap(True)
        self.model = PreviewModel(self)
        self.table = QTableView()
        self.table.setModel(self.model)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.problems = QListWidget()
        self.problems.setMaximumHeight(110)
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok
                                        | QDialogButtonBox.StandardButton.Cancel)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)

        file_row = QWidget()
        h = QHBoxLayout(file_row)
        h.setContentsMargins(0, 0, 0, 0)
        h.addWidget(self.path_edit, 1)
        h.addWidget(self.browse_button)
        self.form = QFormLayout()
        self.form_labels = [QLabel() for _ in range(4)]
        for label, widget in zip(self.form_labels, (file_row, self.station_combo, self.ref_combo,
                                                    self.azimuth_edit), strict=True):
            self.form.addRow(label, widget)
        lay = QVBoxLayout(self)
        lay.addLayout(self.form)
        lay.addWidget(self.frame_label)
        lay.addWidget(self.table, 1)
        self.problems_label = QLabel()
        lay.addWidget(self.problems_label)
        lay.addWidget(self.problems)
        lay.addWidget(self.summary)
        lay.addWidget(self.buttons)
        self.resize(640, 560)
        self.problems.setVisible(False)
        self.problems_label.setVisible(False)
        self.retranslate()
        self.station_combo.currentIndexChanged.connect(self._station_changed)
        self.ref_combo.currentIndexChanged.connect(lambda _i: self.refresh())
        self.azimuth_edit.textChanged.connect(lambda _t: self.refresh())
        if path:
            self.load(path)
        else:
            self.refresh()

    def retranslate(self) -> None:
        self.setWindowTitle(self.tr("Import directions from a Leica GSI file"))
        self.browse_button.setText(self.tr("Browse…"))
        self.station_combo.setItemText(0, self.tr("Left station (L)"))
        self.station_combo.setItemText(1, self.tr("Right station (R)"))
        labels = [self.tr("GSI file:"), self.tr("Station:"), self.tr("Reference sight:"),
                  self.tr("Its direction angle:")]
        for label, text in zip(self.form_labels, labels, strict=True):
            label.setText(text)
        self.azimuth_edit.setPlaceholderText(self.tr("empty: the base frame"))
        self.problems_label.setText(self.tr("Lines that were not read:"))
        self.model.retranslate()

    # -- what the person picked ------------------------------------------------------------

    @property
    def station(self) -> str:
        return self.station_combo.currentData()

    @property
    def ref(self) -> str:
        return self.ref_combo.currentText()

    def azimuth(self) -> tuple[float | None, bool]:
        """(the typed direction angle or None for the base frame, whether the text is valid)."""
        text = self.azimuth_edit.text().strip()
        if not text:
            return None, True
        try:
            return parse_angle(text, self.fieldbook.settings.angle_unit) % 360.0, True
        except AngleError:
            return None, False

    def browse(self) -> None:
        path, _f = QFileDialog.getOpenFileName(
            self, self.tr("Open a GSI file"), self.folder,
            self.tr("Leica GSI (*.gsi *.GSI *.txt);;All files (*)"))
        if path:
            self.load(path)

    def load(self, path: str) -> None:
        self.path_edit.setText(str(path))
        try:
            self.gsi = read_gsi_file(path)  # bounded and streamed, as the command line
            self.error = ""
        except FieldBookError as exc:  # not a regular file, too big, unreadable
            self.gsi = None
            self.error = exc.one_line(current_language())
        with QSignalBlocker(self.ref_combo):
            self.ref_combo.clear()
            if self.gsi is not None:
                self.ref_combo.addItems(self.gsi.points())
            self.ref_combo.setCurrentIndex(self.ref_combo.findText(OTHER_STATION[self.station]))
        self.problems.clear()
        if self.gsi is not None:
            self.problems.addItems([problem_text(p) for p in self.gsi.problems])
            if self.gsi.problem_count > len(self.gsi.problems):
                self.problems.addItem(render(msg("gsi.dialog.more", n=self.gsi.problem_count
                                                 - len(self.gsi.problems)), current_language()))
        shown = self.problems.count() > 0  # the list takes room only when there is a bad line
        self.problems.setVisible(shown)
        self.problems_label.setVisible(shown)
        self.refresh()

    def _station_changed(self, _index: int) -> None:
        old_default = OTHER_STATION[OTHER_STATION[self.station]]  # the station before the change
        if self.ref in ("", old_default):
            self.ref_combo.setCurrentIndex(self.ref_combo.findText(OTHER_STATION[self.station]))
        self.refresh()

    def refresh(self) -> None:
        """Recompute the directions; OK only when there is something valid to import."""
        azimuth, valid = self.azimuth()
        self.azimuth_edit.setStyleSheet("" if valid else
                                        f"background-color: {INVALID.name()}")
        self.azimuth_edit.setToolTip("" if valid else self.tr("Not an angle"))
        if azimuth is None:
            text = self.tr("Base frame: λ counted from the normal to the base; the reference "
                           "sight must be the other station.")
            theta = self.fieldbook.settings.base_azimuth % 360.0
            if abs(theta - 90.0) > 1e-9:  # the book's λ are azimuths: say how to match them
                toward = theta if self.station == Station.L else (theta + 180.0) % 360.0
                unit = self.fieldbook.settings.angle_unit
                text += " " + self.tr("For direction angles like the book's (base azimuth %1), "
                                      "enter %2.").replace("%1", format_angle(theta, unit)) \
                    .replace("%2", format_angle(toward, unit))
            self.frame_label.setText(text)
        else:
            self.frame_label.setText(self.tr("Direction angles: λ = Hz − Hz_ref + the "
                                             "reference's direction angle."))
        self.directions, message = [], self.error
        reference = None
        if self.gsi is not None and self.gsi.readings and valid:
            if self.ref:
                averaged = average_faces(self.gsi.readings)
                try:
                    self.directions = station_directions(averaged, self.station, self.ref,
                                                         azimuth)
                except GsiError as exc:
                    message = problem_text(exc.problem)
                reference = next((d for d in averaged if d.point == self.ref), None)
            else:
                message = self.tr("Pick the reference sight: the file has no sighting of %1.") \
                    .replace("%1", OTHER_STATION[self.station])
        elif self.gsi is not None and not self.gsi.readings and self.gsi.problems:
            message = self.tr("Nothing to import.")
        status = self._book_status()
        self.model.set_rows(self.directions, status, self.fieldbook.settings.angle_unit)
        if not message and self.directions:
            message = self.tr("%1 points: %2 new to the book, %3 differ from typed values.") \
                .replace("%1", str(len(self.directions))) \
                .replace("%2", str(sum(v == self.tr("new") for v in status.values()))) \
                .replace("%3", str(sum(v == self.tr("differs") for v in status.values())))
        if reference is not None:  # a λ is only as good as its reference: say how good
            message += "\n" + render(reference_note(reference), current_language())
        self.summary.setText(message)
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setEnabled(bool(self.directions))

    def _book_status(self) -> dict[str, str]:
        if not self.directions:
            return {}
        plan = plan_merge(self.fieldbook, self.station, self.directions)
        status = {r.point: self.tr("new") for r in plan.new_rows}
        status.update({p: self.tr("same") for p in plan.unchanged})
        status.update({str(self.fieldbook.stations[self.station].get(r, "point")).strip():
                       self.tr("to fill") for r, *_ in plan.fills})
        status.update({c.point: self.tr("differs") for c in plan.conflicts})
        return status


def ask_conflicts(parent, conflicts) -> str | None:
    """'overwrite', 'keep' (typed values stay) or None (cancel the import)."""
    box = QMessageBox(parent)
    box.setIcon(QMessageBox.Icon.Question)
    box.setWindowTitle(translate("gsi_import", "Typed values differ"))
    names = {"lam": "λ", "beta": "β"}
    lines = [f"{c.point} {names[c.column]}: {c.typed} → {c.imported}" for c in conflicts]
    shown = lines[:12] + ([f"… (+{len(lines) - 12})"] if len(lines) > 12 else [])
    box.setText(translate("gsi_import", "%1 typed value(s) differ from the file:")
                .replace("%1", str(len(conflicts))) + "\n" + "\n".join(shown))
    box.setDetailedText("\n".join(lines))
    overwrite = box.addButton(translate("gsi_import", "Overwrite"),
                              QMessageBox.ButtonRole.AcceptRole)
    keep = box.addButton(translate("gsi_import", "Keep typed"), QMessageBox.ButtonRole.ActionRole)
    box.addButton(QMessageBox.StandardButton.Cancel)
    box.exec()
    clicked = box.clickedButton()
    return "overwrite" if clicked is overwrite else "keep" if clicked is keep else None


def merge_into(window, station: str, rows: list[StationDirection]) -> bool:
    """Merge ``rows`` into the station's table as ONE undo step; False if nothing changed."""
    plan = plan_merge(window.document.fieldbook, station, rows)
    overwrite = False
    if plan.conflicts:
        answer = ask_conflicts(window, plan.conflicts)
        if answer is None:
            return False
        overwrite = answer == "overwrite"
    commands = plan.commands(overwrite)
    if not commands:
        window.status.setText(translate("gsi_import", "The book already holds these directions."))
        return False
    window.undo_stack.beginMacro(translate("gsi_import", "import directions"))
    for command in commands:
        window.push(command)
    window.undo_stack.endMacro()
    return True


def import_directions(window, path: str | None = None) -> bool:
    """The menu action: the dialog on the focused station's table, then the merge."""
    window.commit_edits()
    folder = str(window.settings.value("last_folder", ""))
    station = window.gestures.focused_station()
    dialog = GsiImportDialog(window.document.fieldbook, station, path, window,
                             folder)
    if dialog.exec() != QDialog.DialogCode.Accepted:
        return False
    return merge_into(window, dialog.station, dialog.directions)
