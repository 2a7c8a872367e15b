"""The desktop window. ``run()`` is the command line's entry; Qt is imported only inside it, so
``import app.gui`` stays light for the command-line tools."""

from __future__ import annotations

from app.gui.stage_names import STAGES

SCREENSHOT_SIZE = (1440, 900)
__all__ = ["SCREENSHOT_SIZE", "STAGES", "run"]


def preload() -> None:
    """Import the big libraries that are not Qt before PySide6 is first imported.

    Once PySide6 is loaded its import hook (shibokensupport's feature check) inspects every
    later module; pandas and matplotlib then load some 0.3 s slower (measured
    here: 0.52 s before PySide6, 0.80 s after), which is most of a cold start's excess."""
    import matplotlib.figure  # noqa: F401

    import app.model  # noqa: F401
    import app.plots  # noqa: F401
    import core.solve.solver  # noqa: F401


def run(file: str | None = None, screenshot: str | None = None, lang: str | None = None,
        view: str | None = None, size: tuple[int, int] | None = None) -> int:
    """Open the window on ``file`` (or the bundled example); with ``screenshot`` save a picture
    of the solved window there and return 0 without entering the event loop. ``view``
    ("plate-L", "plate-R") puts that station's scan, fitted, in front for the picture."""
    import sys
    from pathlib import Path

    preload()
    from app.quiet import drop_platform_notes

    drop_platform_notes()  # a no-op where the command line routed Qt's messages already
    from PySide6.QtCore import QStandardPaths
    from PySide6.QtWidgets import QApplication

    from app import i18n
    from app.gui.errors import ExceptHook, set_interactive
    from app.gui.main_window import MainWindow
    from app.model import Document, example_fieldbook

    existing = QApplication.instance()
    app = existing if isinstance(existing, QApplication) else QApplication(sys.argv[:1])
    app.setOrganizationName("PhotoTheo")
    app.setApplicationName("PhotoTheo")
    app.setDesktopFileName("phototheo")  # Wayland: the window belongs to install-desktop's entry
    recovery = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    settings = None
    set_interactive(not screenshot)  # nobody is there to click a box away
    if screenshot:  # the same picture on every machine: no remembered geometry or language
        import tempfile

        from PySide6.QtCore import QSettings

        scratch = tempfile.mkdtemp(prefix="phototheo-shot-")
        settings = QSettings(str(Path(scratch) / "settings.ini"), QSettings.Format.IniFormat)
        recovery = str(Path(scratch) / "recovery")
    document = Document(example_fieldbook(), None, recovery_dir=Path(recovery))
    window = MainWindow(document, settings)
    language = lang or (window.language if not screenshot else "en") or i18n.system_language()
    window.set_language(language)
    hook = ExceptHook(lambda: window)
    if screenshot:
        try:
            if file and not window.files.open_file(file):
                return 2
            return save_screenshot(window, screenshot, view, size)
        finally:
            from app.gui.background import wait_all
            from app.gui.plates.plate_panel import stop_loaders

            stop_loaders()  # a loader still reading a scan at exit aborts the process
            wait_all(10_000)  # and a preview still being made may crash it
            set_interactive(True)  # the next window in this process has a person again
    if file:
        window.files.open_file(file)
    hook.install()
    window.show()
    from app.gui.about_dialog import show_home_note

    show_home_note(window)
    window.files.offer_recovery()
    try:
        return app.exec()
    finally:
        from app.gui.background import wait_all

        wait_all(10_000)
        hook.uninstall()


def save_screenshot(window, path: str, view: str | None = None,
                    size: tuple[int, int] | None = None) -> int:
    import sys

    from PySide6.QtWidgets import QApplication

    window.resize(*(size or SCREENSHOT_SIZE))
    window.show()
    window.solve_now()
    QApplication.processEvents()
    window.plots.redraw_all_now()
    QApplication.processEvents()
    plate_ok = True
    if view in STAGES:
        if not window.stages.show_stage(view):
            print(f"phototheo: the stage {view!r} is not shown for this book", file=sys.stderr)
            plate_ok = False
        QApplication.processEvents()
        window.plots.redraw_all_now()
        if view == "plates":  # the scans read and fitted, not the loaders' progress
            from app.gui.plates.stage import scan_path

            for st in ("L", "R"):
                if scan_path(window.document, st):
                    window.plates.show_plate(st)
        if view == "report":
            window.report_page.wait_ready()
        if view == "surface":
            window.surface_page.compute()
            window.surface_page.wait_ready()
        QApplication.processEvents()
    elif view is not None:  # "plate-L" / "plate-R": that scan in front, loaded and fitted
        station = view.rsplit("-", 1)[-1]
        plate_ok = window.plates.show_plate(station)
        QApplication.processEvents()
        if not plate_ok:
            text = window.plates.panels[station].message.text()
            print(f"phototheo: plate {station}: {text}", file=sys.stderr)
    ok = window.grab().save(str(path))
    window.document.modified = False  # nothing was typed: closing must not ask
    window.close()
    return (0 if plate_ok else 2) if ok else 1
