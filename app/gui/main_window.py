"""The main window: field-book tables, project panel, results and plots, kept in step.

Its parts are built by ``window_parts`` and follow the document's events themselves (a changed
cell, a new solution, a new book): the window does not refresh them one by one. Files (New,
Open, Save…) are ``self.files`` (FileActions) and the report is ``self.reports``
(ReportExport): collaborators given what they need, speaking back by signals. Every edit arrives
as a command by a signal (``edit_requested`` of the table models, ``changed`` of the panels)
and goes on the undo stack.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from importlib.resources import files
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QEvent, QSettings, QSignalBlocker, QTimer
from PySide6.QtGui import QAction, QCloseEvent, QIcon, QUndoStack
from PySide6.QtWidgets import QApplication, QLineEdit, QMenu, QSplitter, QToolBar

from app import i18n
from app.angle_unit import angle_unit_changes
from app.gui.actions import build_actions, retranslate_actions, update_undo_texts
from app.gui.background import settle_big_book, share_the_interpreter
from app.gui.book.commands import DocumentCommand, GroupCommand, describe, retext_stack
from app.gui.book.solution_text import solved_status
from app.gui.book.table_gestures import TableGestures
from app.gui.drop import DropOpen
from app.gui.errors import unexpected_error
from app.gui.files import FileActions
from app.gui.plates.matching import install as install_matching
from app.gui.plates.stage import install as install_plates
from app.gui.report.export import ReportExport
from app.gui.solve_runner import SolveRunner
from app.gui.subscribe import subscribe
from app.gui.window_parts import build_central, build_docks, build_tables
from app.model import DEFAULTS, Document, SetProject
from core.base.messages import render

if TYPE_CHECKING:
    from core.solve.solver import Solution


def prepare_solution(solution, fieldbook, context) -> None:
    """On the solve's worker: what showing the solution takes long to make for a big book (the
    results' tables, the plots' sample, the outliers' rows in the book; context: the names the
    tables flag now)."""
    from app.gui.book import outlier_rows
    from app.gui.orientation import results_frames

    results_frames.prepare(solution)
    outlier_rows.prepare(solution, fieldbook, context)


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
        self.selected: tuple[str, str] | None = None
        self.undo_stack = QUndoStack(self)
        tables = build_tables(self.document, self)
        self.table_models, self.table_views = tables.models, tables.views
        self.table_boxes, self.tables_split = tables.boxes, tables.split
        docks = build_docks(self.document, self, lambda: self.language)
        self.project_panel, self.stations_panel = docks.project_panel, docks.stations_panel
        self.project_scroll, self.objects_view = docks.scroll, docks.objects_view
        self.coordinates_model = docks.coordinates_model
        c = build_central(self, tables.split, docks)
        self.plots, self.results, self.stages, self.book = c.plots, c.results, c.stages, c.book
        self.plates_split, self.orientation_split = c.plates_split, c.orientation_split
        self.report_page, self.surface_page = c.report_page, c.surface_page
        self.status, self.notices = c.status, c.notices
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
        self.document.show_afresh()  # every part shows the book, as after Open
        self.restore_window()

    # -- building ---------------------------------------------------------------------------

    def _build_solver(self) -> None:
        debounce = int(str(self.settings.value("debounce_ms", DEFAULTS["debounce_ms"])))
        self.runner = SolveRunner(
            lambda: self.document.fieldbook, debounce, self, prepare_solution,
            context=lambda: {st: set(m.outliers) for st, m in self.table_models.items()})

    def _build_collaborators(self) -> None:
        """Files and the report: given what they need, they answer by signals."""
        self.files = FileActions(self.document, self.settings, self, self.commit_edits)
        self.reports = ReportExport(self.document, self.settings, self, self.solve_now,
                                    lambda: self.language)
        self.gestures = TableGestures(self.table_models, self.table_views, self.push,
                                      self.push_group, self.focusWidget)

    def _connect(self) -> None:
        """Edits to the undo stack; selection between tables, results and plots; the solver;
        the document's events the window itself answers."""
        events = self.document.events
        subscribe(self, events.replaced, lambda _e: self.load_document())
        subscribe(self, events.edited, lambda _e: self._edited())
        subscribe(self, events.solution, lambda e: self._solved(e.solution, e.seconds))
        for event in (events.dirty, events.path):
            subscribe(self, event, lambda _e: self.update_title())
        self.undo_stack.cleanChanged.connect(self._clean_changed)
        for st in self.table_models:
            self._connect_table(st)
        self.coordinates_model.edit_requested.connect(self.push)
        self.project_panel.changed.connect(self.project_changed)
        self.stations_panel.changed.connect(lambda k, old, new: self.push(SetProject(k, old,
                                                                                     new)))
        self.plots.point_picked.connect(self.select_point)
        self.results.point_selected.connect(self.select_point)
        self.results.points_view.use_requested.connect(self.gestures.use_points)
        self.objects_view.point_picked.connect(self.select_point)
        self.runner.solved.connect(self.document.set_solution)
        self.runner.failed.connect(lambda text: unexpected_error(self, text))
        self.runner.busy.connect(self._busy)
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
        self.surface_page.cancel()  # a surface being matched stops at its next strip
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
        if self.solution is not None:  # the status bar too
            self.document.set_solution(self.solution, self.document.solve_seconds)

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

    def update_title(self) -> None:
        star = " *" if self.document.modified else ""
        self.setWindowTitle(f"{self.document.title}{star} — PhotoTheo")

    # -- the document -----------------------------------------------------------------------

    @property
    def solution(self) -> Solution | None:
        return self.document.solution

    def load_document(self) -> None:
        """After a new field book (New, Open, recovery; the parts reset themselves): a fresh
        undo stack, what reading it ignored, the title, a solve."""
        modified = self.document.modified
        self.undo_stack.clear()
        self.document.modified = modified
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

    def _edited(self) -> None:
        """After every do/undo (the parts follow the document's events): re-solve, debounced."""
        self.update_title()  # the project's name may be the title
        self.runner.schedule()

    def add_new_point(self) -> None:
        """Edit → Add new point: a row with a fresh name at the end of both station tables, one
        undo step; the cursor goes to its x in the table last used, to type the image
        coordinates (§10: a new point is intersected from them)."""
        from app.gui.book.new_point import add_new_point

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
        """A solution for every part to show (the solver's, or one given)."""
        self.document.set_solution(solution, seconds)

    def _solved(self, solution: Solution, seconds: float) -> None:
        """The parts that are not the document's own views: results, plots, object points."""
        settings = self.document.fieldbook.settings
        self.results.set_solution(solution, settings.angle_unit)
        self.plots.set_solution(solution, self.language, settings.angle_unit, settings.plate)
        self.objects_view.set_solution(solution, self.language)
        # Shown while the book says anything of stations or coordinates: an orientation-only
        # book keeps the window as it was.
        self.stages.set_stage_visible("objects", bool(self.document.fieldbook.objects))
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
