"""The main window: field-book tables, project panel, results and plots, kept in step.

Files (New, Open, Save…) are ``self.files`` (FileActions) and the report is ``self.reports``
(ReportExport): collaborators given what they need, speaking back by signals. Every edit arrives
as a command by a signal (``edit_requested`` of the table models, ``changed`` of the panels)
and goes on the undo stack.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from importlib.resources import files
from typing import Any

from PySide6.QtCore import QEvent, QSettings, QSignalBlocker, Qt, QTimer
from PySide6.QtGui import QAction, QCloseEvent, QIcon, QUndoStack
from PySide6.QtWidgets import (
    QApplication,
    QGroupBox,
    QLabel,
    QLineEdit,
    QMenu,
    QScrollArea,
    QSplitter,
    QToolBar,
    QVBoxLayout,
    QWidget,
)

from app import i18n
from app.model import (
    DEFAULTS,
    Document,
    SetProject,
    angle_unit_changes,
)
from app.objects_model import COMMANDS as COORDINATE_COMMANDS
from core.base.messages import render
from core.book.fieldbook import STATIONS
from core.solve.objects import ObjectResult
from core.solve.solver import Solution

from .actions import build_actions, retranslate_actions, update_undo_texts
from .background import settle_big_book, share_the_interpreter
from .commands import DocumentCommand, GroupCommand, describe, retext_stack
from .coordinates_table import CoordinatesModel, CoordinatesView
from .drop import DropOpen
from .errors import unexpected_error
from .export import ReportExport
from .fieldbook_table import FieldBookTableModel
from .fieldbook_view import FieldBookView
from .files import FileActions
from .matching import install as install_matching
from .objects_view import ObjectsView
from .plates import install as install_plates
from .plots_view import PlotsView
from .project_panel import ProjectPanel
from .report_stage import ReportPage
from .results_view import ResultsView
from .solution_text import cell_problems, focal_problems, solved_status
from .solve_runner import SolveRunner, outlier_flags
from .stages import BookPage, Stages
from .stations_panel import StationsPanel
from .surface_stage import SurfacePage
from .table_gestures import TableGestures


class MainWindow(DropOpen):
    """``MainWindow(document)``; ``settings`` (a QSettings) is injectable for tests."""

    # made by ``build_actions`` (actions.py)
    menu_actions: dict[str, QAction]
    menus: dict[str, QMenu]
    recent_menu: QMenu
    language_actions: dict[str, QAction]
    toolbar: QToolBar

    def __init__(self, document: Document | None = None, settings: QSettings | None = None):
        super().__init__()
        share_the_interpreter()
        self.document = document or Document()
        self.settings = settings or QSettings("PhotoTheo", "PhotoTheo")
        # First start: the system's language (if we have it); afterwards the one chosen.
        self.language = str(self.settings.value("language", "") or i18n.system_language())
        self.solution: Solution | None = None
        self.solve_seconds = 0.0
        self.selected: tuple[str, str] | None = None
        self.undo_stack = QUndoStack(self)
        tables = self._build_tables()
        self._build_docks()
        self._build_central(tables)
        self._build_solver()
        self._build_collaborators()
        self.plates = install_plates(self)  # the scans: tabs "Plate L", "Plate R" by the plots
        icon = files("resources.icons") / "phototheo.svg"
        if icon.is_file():
            self.setWindowIcon(QIcon(str(icon)))
        self.menu_actions = build_actions(self)
        self.matching = install_matching(self)  # §13: after the menus it adds to
        self._connect()
        self.setup_drop()
        self.retranslate()
        self.load_document()
        self.restore_window()

    # -- building ---------------------------------------------------------------------------

    def _build_tables(self) -> QSplitter:
        """The two field-book tables side by side, each in its titled box, at full height."""
        self.table_models: dict[str, FieldBookTableModel] = {}
        self.table_views: dict[str, FieldBookView] = {}
        self.table_boxes: dict[str, QGroupBox] = {}
        tables = self.tables_split = QSplitter(Qt.Orientation.Horizontal)
        for st in STATIONS:
            model = FieldBookTableModel(self.document, st, self)
            view = FieldBookView()
            view.setModel(model)
            view.set_column_widths()
            box = QGroupBox()
            lay = QVBoxLayout(box)
            lay.setContentsMargins(2, 2, 2, 2)
            lay.addWidget(view)
            tables.addWidget(box)
            self.table_models[st], self.table_views[st], self.table_boxes[st] = model, view, box
        return tables

    def _build_docks(self) -> None:
        """The project's and stations' fields, and the object points (catalogue, plan)."""
        self.project_panel = ProjectPanel()
        self.stations_panel = StationsPanel()  # §10: under the project's own fields
        panels = QWidget()
        panels_lay = QVBoxLayout(panels)
        panels_lay.setContentsMargins(0, 0, 0, 0)
        panels_lay.addWidget(self.project_panel)
        panels_lay.addWidget(self.stations_panel)
        panels_lay.addStretch(1)
        self.project_scroll = QScrollArea()
        self.project_scroll.setWidget(panels)
        self.project_scroll.setWidgetResizable(True)
        self.objects_view = ObjectsView()  # catalogue and plan of the object points, §10
        self.coordinates_model = CoordinatesModel(self.document, self)
        self.objects_view.add_coordinates(CoordinatesView(self.coordinates_model))

    def _build_central(self, tables: QSplitter) -> None:
        """The stages (Book, Plates, Orientation, Object points) and the status line."""
        self.plots = PlotsView()
        self.results = ResultsView()
        self.stages = Stages(self.settings, self)
        self.book = BookPage(self.project_scroll, tables)
        self.stages.add("book", self.book)
        self.plates_split = QSplitter(Qt.Orientation.Horizontal)  # install_plates fills it
        self.stages.add("plates", self.plates_split)
        orientation = self.orientation_split = QSplitter(Qt.Orientation.Vertical)
        orientation.addWidget(self.results)
        orientation.addWidget(self.plots)
        orientation.setSizes([330, 420])
        self.stages.add("orientation", orientation)
        self.stages.add("objects", self.objects_view)
        self.report_page = ReportPage(self)
        self.stages.add("report", self.report_page)
        self.surface_page = SurfacePage(self)
        self.stages.add("surface", self.surface_page)
        self.stages.set_stage_visible("objects", bool(self.document.fieldbook.objects))
        for action in self.stages.actions_by_stage.values():
            self.addAction(action)
        self.setCentralWidget(self.stages)
        self.status = QLabel()
        self.statusBar().addWidget(self.status, 1)
        # what reading the file ignored (an unknown header key): tinted, there until fixed
        self.notices = QLabel()
        self.notices.setStyleSheet("QLabel { background: #ffe9a0; padding: 0 6px; }")
        self.notices.hide()
        self.statusBar().addPermanentWidget(self.notices)

    def _build_solver(self) -> None:
        debounce = int(str(self.settings.value("debounce_ms", DEFAULTS["debounce_ms"])))
        from .results_frames import prepare

        self.runner = SolveRunner(lambda: self.document.fieldbook, debounce, self, prepare)

    def _build_collaborators(self) -> None:
        """Files and the report: given what they need, they answer by signals."""
        self.files = FileActions(self.document, self.settings, self, self.commit_edits)
        self.reports = ReportExport(self.document, self.settings, self, self.solve_now,
                                    lambda: self.language)
        self.gestures = TableGestures(self.table_models, self.table_views, self.push,
                                      self.push_group, self.focusWidget)

    def _connect(self) -> None:
        """Edits to the undo stack; selection between tables, results and plots; the solver."""
        self.undo_stack.cleanChanged.connect(self._clean_changed)
        for st in STATIONS:
            self._connect_table(st)
        self.coordinates_model.edit_requested.connect(self.push)
        self.project_panel.changed.connect(self.project_changed)
        self.stations_panel.changed.connect(lambda k, old, new: self.push(SetProject(k, old,
                                                                                     new)))
        self.plots.point_picked.connect(self.select_point)
        self.results.point_selected.connect(self.select_point)
        self.results.points_view.use_requested.connect(self.gestures.use_points)
        self.objects_view.point_picked.connect(self.select_point)
        self.runner.solved.connect(self.show_solution)
        self.runner.failed.connect(lambda text: unexpected_error(self, text))
        self.runner.busy.connect(self._busy)
        self.files.replaced.connect(self.load_document)
        self.files.saved.connect(self._saved)
        self.files.message.connect(self.status.setText)
        self.reports.message.connect(self.status.setText)

    def _connect_table(self, st: str) -> None:
        self.table_models[st].edit_requested.connect(self.push)
        self.gestures.connect(st)
        self.table_views[st].selectionModel().currentRowChanged.connect(
            lambda cur, _prev: self._table_row_changed(st, cur.row()))

    # -- the window's own state: geometry, closing -----------------------------------------

    def _splitters(self) -> dict[str, QSplitter]:
        return {"book": self.book.splitter, "tables": self.tables_split,
                "plates": self.plates_split, "orientation": self.orientation_split}

    def restore_window(self) -> None:
        geometry = self.settings.value("geometry")
        if geometry is not None:
            self.restoreGeometry(geometry)
        state = self.settings.value("window_state")
        if state is not None:
            self.restoreState(state)
        self.stages.restore()
        for name, split in self._splitters().items():  # the layout of each stage, as left
            state = self.settings.value(f"splitter/{name}")
            if state is not None and split.restoreState(state) and name == "book":
                self.book.decided = True  # the person's own split, not the width's

    def closeEvent(self, event: QCloseEvent) -> None:
        if not self.files.may_close():  # asked and cancelled, or a save still running
            event.ignore()
            return
        self.settings.setValue("geometry", self.saveGeometry())
        self.settings.setValue("window_state", self.saveState())
        self.stages.remember()
        for name, split in self._splitters().items():
            self.settings.setValue(f"splitter/{name}", split.saveState())
        self.settings.setValue("angle_unit", self.document.fieldbook.settings.angle_unit)
        self.files.closing()
        self.runner.timer.stop()
        self.runner.wait(5000)
        event.accept()

    def _saved(self, _path: str, clean: bool) -> None:
        if clean:
            self.undo_stack.setClean()
        else:
            # the file holds a state between undo steps: no step may claim to match it, not
            # even the one saved before (undoing back to it would look saved)
            self.undo_stack.resetClean()
        self.update_title()
    # -- language ---------------------------------------------------------------------------

    def set_language(self, lang: str) -> None:
        self.language = i18n.set_language(lang)
        self.settings.setValue("language", self.language)
        self.retranslate()  # also when Qt sends no LanguageChange (English -> English)
        self.show_notices()
        if self.solution is not None:
            self.show_solution(self.solution, self.solve_seconds)  # the status bar too

    def changeEvent(self, event: QEvent) -> None:
        if event.type() == QEvent.Type.LanguageChange:
            self.retranslate()
        super().changeEvent(event)

    def retranslate(self) -> None:
        retext_stack(self.undo_stack)
        retranslate_actions(self)
        self.stages.retranslate()
        self.book.retranslate()
        self.report_page.retranslate()
        self.surface_page.retranslate()
        self.table_boxes["L"].setTitle(self.tr("Left station (L) — field book"))
        self.table_boxes["R"].setTitle(self.tr("Right station (R) — field book"))
        for model in self.table_models.values():
            model.retranslate()
        self.project_panel.retranslate()
        self.stations_panel.retranslate()
        self.objects_view.retranslate()
        self.plots.retranslate()
        self.plates.retranslate()
        self.matching.retranslate()
        self.results.retranslate()
        self.update_title()

    def _clean_changed(self, clean: bool) -> None:
        # Undoing back to the saved state makes the document unmodified again.
        self.document.modified = not clean
        self.update_title()

    def update_title(self) -> None:
        star = " *" if self.document.modified else ""
        self.setWindowTitle(f"{self.document.title}{star} — PhotoTheo")

    # -- the document -----------------------------------------------------------------------

    def load_document(self) -> None:
        """Show the document's field book afresh (after New, Open, recovery)."""
        modified = self.document.modified
        self.undo_stack.clear()
        self.document.modified = modified
        for model in self.table_models.values():
            model.reset()
        self.project_panel.load(self.document.fieldbook)
        self.stations_panel.load(self.document.fieldbook)
        self.coordinates_model.refresh()
        settle_big_book(sum(len(t) for t in self.document.fieldbook.stations.values()))
        self.show_notices()
        self.update_title()
        self.runner.schedule()

    def show_notices(self) -> None:
        """What reading the book ignored, in the status bar: the first, all in its tooltip."""
        said = [render(m, self.language) for m in self.document.fieldbook.ignored]
        self.notices.setVisible(bool(said))
        if said:
            more = len(said) - 1
            self.notices.setText(said[0] + (f" (+{more})" if more else ""))
            self.notices.setToolTip("\n".join(said))

    def push(self, command: Any) -> None:
        self.undo_stack.push(DocumentCommand(command, self))

    def push_group(self, describe_text: Callable[[], str], commands: Sequence[Any]) -> None:
        """``commands`` as one undo step named by ``describe_text()`` (called again on a change
        of language)."""
        if len(commands) == 1:
            self.push(commands[0])
        elif commands:
            self.undo_stack.push(GroupCommand(describe_text, commands, self))

    def project_changed(self, key: str, old: object, new: object) -> None:
        command = SetProject(key, old, new)
        if key != "settings.angle_unit":
            self.push(command)
            return
        # A bare number means degrees in deg and dms, gon in gon: switching between them
        # converts the bare numbers so every angle keeps its meaning (and is shown in the new
        # unit); DMS text says its unit and stays. One undo step.
        cells = angle_unit_changes(self.document.fieldbook, str(old), str(new))
        self.push_group(lambda: describe(command), [command, *cells])

    def document_changed(self, command: Any) -> None:
        """After every do/undo: show project values again, re-tint, re-solve (debounced)."""
        self.document.modified = True
        self.files.note_edit()  # a save under way then leaves the document modified
        if isinstance(command, COORDINATE_COMMANDS):
            self.coordinates_model.refresh(command)
        elif getattr(command, "station", None) is not None:
            self.coordinates_model.recheck()  # a renamed point may now be observed, or not
        if getattr(command, "station", None) is None:
            # a plate's marks or setup: the x, z derived from u, v and whether u, v show
            for model in self.table_models.values():
                model.refresh_pixels()
        if isinstance(command, SetProject):
            self.project_panel.load(self.document.fieldbook)
            self.stations_panel.load(self.document.fieldbook)
            if command.key in ("settings.angle_unit", "settings.vertical"):
                for model in self.table_models.values():  # validity of every angle changed
                    model.refresh_all()
        self.update_title()
        self.runner.schedule()

    def add_new_point(self) -> None:
        """Edit → Add new point: a row with a fresh name at the end of both station tables, one
        undo step; the cursor goes to its x in the table last used, to type the image
        coordinates (§10: a new point is intersected from them)."""
        from .new_point import add_new_point

        add_new_point(self)

    # -- solving ----------------------------------------------------------------------------

    def solve_now(self) -> Solution:
        self.commit_edits()
        return self.runner.solve_now()

    def refresh_undo_texts(self, *_args: object) -> None:
        if getattr(self, "menu_actions", None):
            update_undo_texts(self)

    def solve_action(self) -> None:
        """F5: the cell being typed in counts too."""
        self.commit_edits()
        self.runner.start()

    def commit_edits(self) -> None:
        """What is being typed becomes part of the book before anything reads the book."""
        for view in self.table_views.values():
            view.commit_editor()
        focus = QApplication.focusWidget()
        if isinstance(focus, QLineEdit) and self.isAncestorOf(focus):
            focus.editingFinished.emit()  # the project panel's fields commit on this

    def _busy(self, busy: bool) -> None:
        if busy:
            self.status.setText(self.tr("Solving…"))

    def show_solution(self, solution: Solution, seconds: float) -> None:
        self.solution, self.solve_seconds = solution, seconds
        settings = self.document.fieldbook.settings
        self.results.set_solution(solution, settings.angle_unit)
        self.plots.set_solution(solution, self.language, settings.angle_unit, settings.plate)
        self.objects_view.set_solution(solution, self.language)
        # Shown while the book says anything of stations or coordinates: an orientation-only
        # book keeps the window as it was.
        self.stages.set_stage_visible("objects", bool(self.document.fieldbook.objects))
        objects = solution.objects if isinstance(solution.objects, ObjectResult) else None
        for st, model in self.table_models.items():
            model.set_computed(objects.computed.get(st, {}) if objects else {},
                               objects.new_rows.get(st, ()) if objects else ())
            model.set_findings(cell_problems(solution, st), outlier_flags(solution.images.get(st)))
        self.project_panel.show_problems(focal_problems(solution, self.language))
        self.status.setText(solved_status(solution, seconds, self.language))
        self.report_page.invalidate()

    # -- selection between tables, results and plots -----------------------------------------

    def _table_row_changed(self, station: str, row: int) -> None:
        self.gestures.last_station = station
        model = self.table_models[station]
        if 0 <= row < len(model.table):
            point = str(model.table.get(row, "point")).strip()
            if point:
                self.selected = (station, point)
                self.plots.set_selected(self.selected)
                self.results.select_point(station, point)

    def select_point(self, station: str | None, point: str) -> None:
        """From a plot pick or a results row: select the point everywhere."""
        station = station or (self.selected[0] if self.selected else "L")
        self.selected = (station, point)
        view, model = self.table_views[station], self.table_models[station]
        row = model.row_of_point(point)
        if row >= 0:
            with QSignalBlocker(view.selectionModel()):
                view.selectRow(row)
                view.setCurrentIndex(model.index(row, 0))
                view.scrollTo(model.index(row, 0))
        self.results.select_point(station, point)
        self.objects_view.select_point(point)
        QTimer.singleShot(0, lambda: self.plots.set_selected(self.selected))
