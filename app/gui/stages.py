"""The window by the surveyor's stages: Book, Plates, Orientation, Object points, Report,
Surface.

Each stage is a page with the room it needs; the tab bar is always visible, Ctrl+1 … Ctrl+6
switch, and the stage shown at closing comes back at the next start. The selected point is the
window's (``MainWindow.selected``), so it stays selected whichever stage shows it.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QSettings, QSignalBlocker, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QSplitter, QTabWidget, QToolButton, QVBoxLayout, QWidget

from app.gui.stage_names import STAGES


def stage_title(name: str) -> str:
    titles = {"book": QCoreApplication.translate("Stages", "Book"),
              "plates": QCoreApplication.translate("Stages", "Plates"),
              "orientation": QCoreApplication.translate("Stages", "Orientation"),
              "objects": QCoreApplication.translate("Stages", "Object points"),
              "report": QCoreApplication.translate("Stages", "Report"),
              "surface": QCoreApplication.translate("Stages", "Surface")}
    return titles[name]


class Stages(QTabWidget):
    """The stage pages; ``show_stage(name)`` brings one to the front."""

    def __init__(self, settings: QSettings, parent=None):
        super().__init__(parent)
        self.setObjectName("stages")
        self.setDocumentMode(True)
        self.settings = settings
        self.pages: dict[str, QWidget] = {}
        self.actions_by_stage: dict[str, QAction] = {}

    def add(self, name: str, page: QWidget) -> None:
        self.pages[name] = page
        self.addTab(page, stage_title(name))
        action = QAction(self)
        action.setShortcut(QKeySequence(f"Ctrl+{len(self.pages)}"))
        action.setShortcutContext(Qt.ShortcutContext.WindowShortcut)
        action.triggered.connect(lambda _c=False, n=name: self.show_stage(n))
        self.actions_by_stage[name] = action
        self.retranslate()

    def show_stage(self, name: str) -> bool:
        """Bring the stage to the front; False when it is hidden (no object points yet)."""
        page = self.pages[name]
        index = self.indexOf(page)
        if not self.isTabVisible(index):
            return False
        self.setCurrentIndex(index)
        return True

    def current_stage(self) -> str:
        page = self.currentWidget()
        return next((n for n, p in self.pages.items() if p is page), STAGES[0])

    def set_stage_visible(self, name: str, visible: bool) -> None:
        index = self.indexOf(self.pages[name])
        if self.isTabVisible(index) != visible:
            self.setTabVisible(index, visible)
        self.actions_by_stage[name].setEnabled(visible)

    def is_stage_visible(self, name: str) -> bool:
        return self.isTabVisible(self.indexOf(self.pages[name]))

    def restore(self) -> None:
        name = str(self.settings.value("stage", STAGES[0]) or STAGES[0])
        if name in self.pages:
            self.show_stage(name)

    def remember(self) -> None:
        """On closing, with the window's geometry: the stage the next start opens on."""
        self.settings.setValue("stage", self.current_stage())

    def retranslate(self) -> None:
        for name, page in self.pages.items():
            self.setTabText(self.indexOf(page), stage_title(name))
            self.setTabToolTip(self.indexOf(page), f"{stage_title(name)} (Ctrl+"
                               f"{list(self.pages).index(name) + 1})")
            self.actions_by_stage[name].setText(stage_title(name))


class BookPage(QWidget):
    """The Book stage: the project's and stations' fields beside both field books.

    Both tables side by side need about 840 px for their Point … Use columns, so the fields
    are a pane beside them that shows by itself where there is room for both (from 1280 px)
    and otherwise opens with the "Project" button (or by dragging the splitter's handle)."""

    WIDE = 1280  # from this window width the fields are shown beside the tables at start
    PANEL = 290

    def __init__(self, panel: QWidget, tables: QWidget, parent=None):
        super().__init__(parent)
        self.toggle = QToolButton()
        self.toggle.setCheckable(True)
        self.toggle.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.toggle.setArrowType(Qt.ArrowType.RightArrow)
        self.toggle.toggled.connect(self.show_panel)
        self.splitter = QSplitter(Qt.Orientation.Horizontal)
        self.splitter.addWidget(panel)
        self.splitter.addWidget(tables)
        self.splitter.setCollapsible(1, False)
        self.splitter.setStretchFactor(1, 1)
        self.splitter.splitterMoved.connect(self._moved)
        self.decided = False  # the first layout decides by the width; then the person does
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(2)
        lay.addWidget(self.toggle, 0, Qt.AlignmentFlag.AlignLeft)
        lay.addWidget(self.splitter, 1)
        self.retranslate()

    def panel_shown(self) -> bool:
        return self.splitter.sizes()[0] > 0

    def show_panel(self, shown: bool) -> None:
        """The person's choice (the button, or a restored layout): kept from now on."""
        self.decided = True
        self._set_panel(shown)

    def _set_panel(self, shown: bool) -> None:
        total = max(1, self.splitter.width())
        panel = min(self.PANEL, total // 2) if shown else 0
        self.splitter.setSizes([panel, total - panel])
        with QSignalBlocker(self.toggle):
            self.toggle.setChecked(shown)
        self.toggle.setArrowType(Qt.ArrowType.LeftArrow if shown else Qt.ArrowType.RightArrow)

    def _moved(self, *_args) -> None:
        self.decided = True
        shown = self.panel_shown()
        with QSignalBlocker(self.toggle):
            self.toggle.setChecked(shown)
        self.toggle.setArrowType(Qt.ArrowType.LeftArrow if shown else Qt.ArrowType.RightArrow)

    def resizeEvent(self, event):  # noqa: N802 - Qt's name
        super().resizeEvent(event)
        if not self.decided and self.window().width() > 0:  # until the person acts
            self._set_panel(self.window().width() >= self.WIDE)

    def retranslate(self) -> None:
        self.toggle.setText(QCoreApplication.translate("Stages", "Project and stations"))
        self.toggle.setToolTip(QCoreApplication.translate(
            "Stages", "Show or hide the project's and the stations' fields beside the tables"))
