"""The parts of the main window and where they sit: the two field-book tables, the project's and
stations' panels, the object points, and the stages (Book, Plates, Orientation, Object points,
Report, Surface) with the status line. Built here once; each part follows the document's
events itself, so the window keeps no list of who to refresh."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QGroupBox, QLabel, QScrollArea, QSplitter, QVBoxLayout, QWidget

from app.gui.book.coordinates_table import CoordinatesModel, CoordinatesView
from app.gui.book.fieldbook_table import FieldBookTableModel
from app.gui.book.fieldbook_view import FieldBookView
from app.gui.book.project_panel import ProjectPanel
from app.gui.book.stations_panel import StationsPanel
from app.gui.objects.objects_view import ObjectsView
from app.gui.orientation.results_view import ResultsView
from app.gui.plots.plots_view import PlotsView
from app.gui.report.stage import ReportPage
from app.gui.stages import BookPage, Stages
from app.gui.surface.stage import SurfacePage
from core.base.vocab import STATIONS


@dataclass
class Tables:
    """The two field-book tables: per station its model, view and titled box."""

    models: dict[str, FieldBookTableModel]
    views: dict[str, FieldBookView]
    boxes: dict[str, QGroupBox]
    split: QSplitter


@dataclass
class Docks:
    project_panel: ProjectPanel
    stations_panel: StationsPanel
    scroll: QScrollArea  # both panels, one above the other
    objects_view: ObjectsView
    coordinates_model: CoordinatesModel


@dataclass
class Central:
    plots: PlotsView
    results: ResultsView
    stages: Stages
    book: BookPage
    plates_split: QSplitter
    orientation_split: QSplitter
    report_page: ReportPage
    surface_page: SurfacePage
    status: QLabel
    notices: QLabel  # what reading the file ignored (an unknown header key)


def build_tables(document, parent: QWidget) -> Tables:
    """The two field-book tables side by side, each in its titled box, at full height."""
    out = Tables({}, {}, {}, QSplitter(Qt.Orientation.Horizontal))
    for st in STATIONS:
        model = FieldBookTableModel(document, st, parent)
        view = FieldBookView()
        view.setModel(model)
        view.set_column_widths()
        box = QGroupBox()
        lay = QVBoxLayout(box)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(view)
        out.split.addWidget(box)
        out.models[st], out.views[st], out.boxes[st] = model, view, box
    return out


def build_docks(document, parent: QWidget, language: Callable[[], str]) -> Docks:
    """The project's and stations' fields, and the object points (catalogue, plan)."""
    project_panel = ProjectPanel()
    project_panel.watch(document, language)
    stations_panel = StationsPanel()  # §10: under the project's own fields
    stations_panel.watch(document)
    panels = QWidget()
    panels_lay = QVBoxLayout(panels)
    panels_lay.setContentsMargins(0, 0, 0, 0)
    panels_lay.addWidget(project_panel)
    panels_lay.addWidget(stations_panel)
    panels_lay.addStretch(1)
    scroll = QScrollArea()
    scroll.setWidget(panels)
    scroll.setWidgetResizable(True)
    objects_view = ObjectsView()  # catalogue and plan of the object points, §10
    coordinates_model = CoordinatesModel(document, parent)
    objects_view.add_coordinates(CoordinatesView(coordinates_model))
    return Docks(project_panel, stations_panel, scroll, objects_view, coordinates_model)


def build_central(window, tables: QSplitter, docks: Docks) -> Central:
    """The stages (Book, Plates, Orientation, Object points) and the status line."""
    plots, results = PlotsView(), ResultsView()
    stages = Stages(window.settings, window)
    book = BookPage(docks.scroll, tables)
    stages.add("book", book)
    plates_split = QSplitter(Qt.Orientation.Horizontal)  # install_plates fills it
    stages.add("plates", plates_split)
    orientation = QSplitter(Qt.Orientation.Vertical)
    orientation.addWidget(results)
    orientation.addWidget(plots)
    orientation.setSizes([330, 420])
    stages.add("orientation", orientation)
    stages.add("objects", docks.objects_view)
    report_page = ReportPage(window)
    stages.add("report", report_page)
    surface_page = SurfacePage(window)
    stages.add("surface", surface_page)
    stages.set_stage_visible("objects", bool(window.document.fieldbook.objects))
    for action in stages.actions_by_stage.values():
        window.addAction(action)
    window.setCentralWidget(stages)
    status = QLabel()
    window.statusBar().addWidget(status, 1)
    # what reading the file ignored (an unknown header key): tinted, there until fixed
    notices = QLabel()
    notices.setStyleSheet("QLabel { background: #ffe9a0; padding: 0 6px; }")
    notices.hide()
    window.statusBar().addPermanentWidget(notices)
    return Central(plots, results, stages, book, plates_split, orientation, report_page,
                   surface_page, status, notices)
