"""Menus and the toolbar of the main window (built once, texts set by ``retranslate_actions``)."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QStyle

from resources.messages import LANGUAGES

if TYPE_CHECKING:
    from app.gui.main_window import MainWindow

SP = QStyle.StandardPixmap


def _action(window: MainWindow, key: str, slot: Callable[[], object],
            shortcut: QKeySequence.StandardKey | str | None = None,
            icon: QStyle.StandardPixmap | None = None) -> QAction:
    action = QAction(window)
    action.setObjectName(key)
    if shortcut is not None:
        action.setShortcut(shortcut)
    if icon is not None:
        action.setIcon(window.style().standardIcon(icon))
    action.triggered.connect(lambda _checked=False: slot())
    return action


def build_actions(window: MainWindow) -> dict[str, QAction]:
    K = QKeySequence.StandardKey
    files, reports = window.files, window.reports
    a = {
        "new": _action(window, "new", files.new_file, K.New, SP.SP_FileIcon),
        "open": _action(window, "open", files.open_file, K.Open, SP.SP_DialogOpenButton),
        "save": _action(window, "save", files.save, K.Save, SP.SP_DialogSaveButton),
        "save_as": _action(window, "save_as", files.save_as, K.SaveAs),
        "import": _action(window, "import", files.import_file),
        "export_report": _action(window, "export_report", reports.export_report, "Ctrl+E"),
        "quit": _action(window, "quit", window.close, K.Quit),
        "insert_row": _action(window, "insert_row", window.gestures.insert_row, "Ctrl+Ins"),
        "delete_rows": _action(window, "delete_rows", window.gestures.delete_rows, "Ctrl+Del"),
        "add_new_point": _action(window, "add_new_point", window.add_new_point, "Ctrl+Shift+N"),
        "solve": _action(window, "solve", window.solve_action, "F5", SP.SP_BrowserReload),
        "about": _action(window, "about", lambda: about(window)),
        "import_gsi": _action(window, "import_gsi", lambda: _import_gsi(window)),
    }
    # Our own actions rather than QUndoStack's: those fix their "Undo %1" in the language of
    # the moment they are made and never follow a change of language.
    stack = window.undo_stack
    a["undo"] = _action(window, "undo", stack.undo, K.Undo, SP.SP_ArrowBack)
    a["redo"] = _action(window, "redo", stack.redo, K.Redo, SP.SP_ArrowForward)
    # bound to the window, not a lambda: Qt then drops the connection when the window goes
    stack.indexChanged.connect(window.refresh_undo_texts)
    stack.cleanChanged.connect(window.refresh_undo_texts)

    bar = window.menuBar()
    window.menus = {key: bar.addMenu("") for key in ("file", "edit", "solve", "language", "help")}
    m = window.menus
    for key in ("new", "open", "save", "save_as", "import", "export_report"):
        m["file"].addAction(a[key])
    m["file"].insertAction(a["export_report"], a["import_gsi"])
    window.recent_menu = window.files.recent_menu
    m["file"].addMenu(window.recent_menu)
    m["file"].addSeparator()
    m["file"].addAction(a["quit"])
    for key in ("undo", "redo", "insert_row", "delete_rows", "add_new_point"):
        m["edit"].addAction(a[key])
    m["solve"].addAction(a["solve"])
    group = QActionGroup(window)
    group.setExclusive(True)
    window.language_actions = {}
    for lang, name in LANGUAGES.items():
        act = QAction(name, window, checkable=True)
        act.setChecked(lang == window.language)
        act.triggered.connect(lambda _c=False, lg=lang: window.set_language(lg))
        group.addAction(act)
        m["language"].addAction(act)
        window.language_actions[lang] = act
    m["help"].addAction(a["about"])

    tb = window.addToolBar("main")
    tb.setObjectName("main_toolbar")
    for item in ("new", "open", "save", None, "undo", "redo", None, "solve"):
        if item is None:
            tb.addSeparator()
        else:
            tb.addAction(a[item])
    window.toolbar = tb
    return a


def _import_gsi(window: MainWindow) -> None:
    from app.gui.book.gsi_import import import_directions  # the dialog loads only when asked for

    import_directions(window)


def update_undo_texts(window: MainWindow) -> None:
    stack, a = window.undo_stack, window.menu_actions
    for key, can, what, text in (
        ("undo", stack.canUndo(), stack.undoText(),
         QCoreApplication.translate("MainWindow", "&Undo %1")),
        ("redo", stack.canRedo(), stack.redoText(),
         QCoreApplication.translate("MainWindow", "&Redo %1")),
    ):
        a[key].setEnabled(can)
        a[key].setText(text.replace("%1", what).strip())


def retranslate_actions(window: MainWindow) -> None:
    texts = {
        "new": QCoreApplication.translate("MainWindow", "&New"),
        "open": QCoreApplication.translate("MainWindow", "&Open…"),
        "save": QCoreApplication.translate("MainWindow", "&Save"),
        "save_as": QCoreApplication.translate("MainWindow", "Save &As…"),
        "import": QCoreApplication.translate("MainWindow", "&Import CSV/XLSX…"),
        "export_report": QCoreApplication.translate("MainWindow", "Export &report…"),
        "import_gsi": QCoreApplication.translate("MainWindow", "Import &directions…"),
        "quit": QCoreApplication.translate("MainWindow", "&Quit"),
        "insert_row": QCoreApplication.translate("MainWindow", "&Insert row"),
        "delete_rows": QCoreApplication.translate("MainWindow", "&Delete rows"),
        "add_new_point": QCoreApplication.translate("MainWindow", "Add &new point"),
        "solve": QCoreApplication.translate("MainWindow", "&Solve now"),
        "about": QCoreApplication.translate("MainWindow", "&About PhotoTheo"),
    }
    for key, text in texts.items():
        window.menu_actions[key].setText(text)
    menus = {
        "file": QCoreApplication.translate("MainWindow", "&File"),
        "edit": QCoreApplication.translate("MainWindow", "&Edit"),
        "solve": QCoreApplication.translate("MainWindow", "&Solution"),
        "language": QCoreApplication.translate("MainWindow", "&Language"),
        "help": QCoreApplication.translate("MainWindow", "&Help"),
    }
    for key, text in menus.items():
        window.menus[key].setTitle(text)
    window.recent_menu.setTitle(QCoreApplication.translate("MainWindow", "Recent &files"))
    window.toolbar.setWindowTitle(QCoreApplication.translate("MainWindow", "Main toolbar"))
    for lang, act in window.language_actions.items():
        act.setChecked(lang == window.language)
    update_undo_texts(window)


def about(window: MainWindow) -> None:
    from app.gui.about_dialog import show_about

    show_about(window)
