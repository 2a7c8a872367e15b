"""QUndoCommands that only wrap the pure commands of ``app.model``."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QUndoCommand

from app.i18n import current_language
from app.model import InsertRows, RemoveRows, SetCells, SetProject
from core.base.messages import text as words
from core.base.vocab import Station
from resources.messages import ENGLISH

translate = QCoreApplication.translate  # lupdate reads calls of this name with literal texts


def _column(col: str) -> str:
    names = {"point": translate("commands", "point"), "use": translate("commands", "Use"),
             "lam": "λ", "beta": "β"}
    return names.get(col, col)


def table_name(station: str) -> str:
    if station == Station.L:
        return translate("commands", "the left table")
    return translate("commands", "the right table")


def _project(key: str) -> str:
    names = {
        "settings.model": translate("commands", "model"),
        "settings.frame": translate("commands", "frame"),
        "settings.base_azimuth": translate("commands", "base azimuth"),
        "settings.angle_unit": translate("commands", "angle unit"),
        "settings.vertical": translate("commands", "vertical angles"),
        "settings.sigma_xz_um": translate("commands", "σ of x, z"),
        "settings.sigma_dir_arcsec": translate("commands", "σ of directions"),
        "settings.weighted": translate("commands", "weighting"),
        "settings.plate": translate("commands", "plate format"),
        "focal.L": translate("commands", "focal length, left"),
        "focal.R": translate("commands", "focal length, right"),
        "meta.name": translate("commands", "project name"),
        "meta.operator": translate("commands", "operator"),
        "meta.date": translate("commands", "date"),
        "meta.camera": translate("commands", "camera"),
    }
    if key not in names and f"gui.project.{key}" in ENGLISH:  # named in the catalogue
        return words(f"gui.project.{key}", current_language())
    return names.get(key, key)


def describe(command) -> str:
    """What the Undo and Redo menu items say, in the language of the moment."""
    if getattr(command, "undo_text", ""):  # commands that bring their own (the coordinates)
        return command.undo_text
    if hasattr(command, "describe"):  # commands made outside app.model say it themselves
        return command.describe()
    if isinstance(command, SetCells):
        n = len(command.changes)
        table = table_name(command.station)
        if n == 1:
            row, col = command.changes[0][:2]
            text = translate("commands", "%1 in row %2 of %3")
            return text.replace("%1", _column(col)).replace("%2", str(row + 1)).replace("%3", table)
        return words("count.cells_of", current_language(), n=n, table=table)
    if isinstance(command, InsertRows):
        return words("count.rows_inserted", current_language(), n=command.count,
                    table=table_name(command.station))
    if isinstance(command, RemoveRows):
        return words("count.rows_deleted", current_language(), n=command.count,
                    table=table_name(command.station))
    if isinstance(command, SetProject):
        return _project(command.key)
    return type(command).__name__


class DocumentCommand(QUndoCommand):
    """Runs ``command`` on the window's document, which tells its views what changed."""

    def __init__(self, command, window, parent=None):
        super().__init__(describe(command), parent)
        self.command = command
        self.window = window

    def redo(self):
        run_command(self.window, self.command, False)

    def undo(self):
        run_command(self.window, self.command, True)


def run_command(window, command, undo: bool) -> None:
    """On the document, which tells its views what changed."""
    window.document.apply(command, undo)


class GroupCommand(QUndoCommand):
    """Several document commands as one undo step (paste, delete rows, a unit switch).

    Our own command rather than QUndoStack.beginMacro: a macro's text is fixed in the language
    of the moment, this one is made again by ``retext`` when the language changes. The parts are
    plain commands run here, not child QUndoCommands, whose Python side Qt does not keep alive.
    """

    def __init__(self, describe_text, commands, window):
        super().__init__(describe_text())
        self.describe_text = describe_text
        self.commands = list(commands)
        self.window = window

    def retext(self) -> None:
        self.setText(self.describe_text())

    def redo(self):
        for command in self.commands:
            run_command(self.window, command, False)

    def undo(self):
        for command in reversed(self.commands):
            run_command(self.window, command, True)


def retext_stack(stack) -> None:
    """Every text on the undo stack again, in the language now in force."""
    for i in range(stack.count()):
        command = stack.command(i)
        if isinstance(command, GroupCommand):
            command.retext()
        elif isinstance(command, DocumentCommand):
            command.setText(describe(command.command))
