"""A project or field book dropped on the window opens as with File → Open.

Mixed into MainWindow (which calls ``setup_drop``) for Qt's drag events, which arrive at the
window's own methods; the opening is the window's ``files`` (FileActions) ``maybe_save`` and
``open_file``, so a drop asks about unsaved changes exactly as File → Open does and a file that
cannot be read is reported the same way. Any local file is accepted: ``open_file`` names what
is wrong with one it cannot read, and kinds of file added later open without a change here.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, QMimeData, QTimer
from PySide6.QtGui import QDragEnterEvent, QDragMoveEvent, QDropEvent
from PySide6.QtWidgets import QMainWindow

if TYPE_CHECKING:
    from app.gui.files import FileActions


def dropped_files(mime: QMimeData | None) -> list[str]:
    """The local files of a drag's mime data (a browser's http URL is not one)."""
    if mime is None or not mime.hasUrls():
        return []
    return [u.toLocalFile() for u in mime.urls() if u.isLocalFile() and u.toLocalFile()]


class DropOpen(QMainWindow):
    """dragEnterEvent / dragMoveEvent / dropEvent of the main window."""

    files: FileActions

    def setup_drop(self) -> None:
        self.setAcceptDrops(True)

    def dragEnterEvent(self, event: QDragEnterEvent) -> None:
        self._accept_files(event)

    def dragMoveEvent(self, event: QDragMoveEvent) -> None:
        self._accept_files(event)

    @staticmethod
    def _accept_files(event: QDragMoveEvent) -> None:
        if dropped_files(event.mimeData()):
            event.acceptProposedAction()
        else:
            event.ignore()

    def dropEvent(self, event: QDropEvent) -> None:
        paths = dropped_files(event.mimeData())
        if not paths:
            event.ignore()
            return
        event.acceptProposedAction()
        # Opened after the drop returns: a question asked inside dropEvent would keep the file
        # manager that started the drag waiting for its answer.
        QTimer.singleShot(0, lambda: self.open_dropped(paths))

    def open_dropped(self, paths: list[str]) -> bool:
        if not self.files.maybe_save():
            return False
        if not self.files.open_file(paths[0]):
            return False
        if len(paths) > 1:
            self.statusBar().showMessage(QCoreApplication.translate(
                "DropOpen", "Opened %1; one file is opened at a time, the other %2 were not")
                .replace("%1", paths[0]).replace("%2", str(len(paths) - 1)), 15000)
        return True
