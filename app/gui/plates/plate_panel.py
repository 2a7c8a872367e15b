"""A station's plate: the view with its tool row, and the worker that opens the scan.

The scan is read and its pyramid built (or found in the cache) in a QThread; the quick preview,
the progress and the result come back by signals. A refusal is shown in the panel in words.
"""

from __future__ import annotations

import threading
from pathlib import Path

from PySide6.QtCore import QEvent, QSignalBlocker, QStandardPaths, Qt, QThread, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QProgressBar,
    QPushButton,
    QSlider,
    QToolBar,
    QVBoxLayout,
    QWidget,
)
from shiboken6 import isValid

from app.gui.plates.plate_view import PlateView
from app.i18n import current_language
from app.scan import pyramid as pyr
from app.scan.reader import Cancelled, ScanError, open_scan
from core.base.messages import message_of, render, text


def default_cache_root() -> Path:
    base = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.CacheLocation)
    return Path(base or Path.home() / ".cache" / "phototheo") / "scans"


class ScanLoader(QThread):
    info = Signal(object)
    preview = Signal(object)
    progress = Signal(float)
    done = Signal(object)
    failed = Signal(object)  # a ScanError, or another exception's text
    cancelled = Signal()

    def __init__(self, path: str, cache_root: Path, parent=None):
        super().__init__(parent)
        self.path, self.cache_root = path, cache_root
        self._stop = threading.Event()

    def cancel(self) -> None:
        self._stop.set()

    def run(self) -> None:
        try:
            cached = pyr.load_cached(self.path, self.cache_root) if Path(self.path).is_file() \
                else None
            if cached is not None:
                self.info.emit(cached.info)
                self.done.emit(cached)
                return
            source = open_scan(self.path)
            self.info.emit(source.info)
            result = pyr.build(source, self.cache_root, progress=self.progress.emit,
                               cancelled=self._stop.is_set, preview=self.preview.emit)
            self.done.emit(result)
        except Cancelled:
            self.cancelled.emit()
        except ScanError as exc:
            self.failed.emit(exc)
        except MemoryError:
            self.failed.emit(ScanError("memory", self.path))
        except OSError as exc:  # the cache folder: full disk, no permission
            self.failed.emit(f"{self.path}: {exc.strerror or exc}")
        except Exception as exc:  # a file no check foresaw: said, never left at 'Opening…'
            self.failed.emit(ScanError("failed", self.path, detail=type(exc).__name__))


_RUNNING: set[ScanLoader] = set()  # loaders alive; none may be destroyed while it runs


def stop_loaders() -> None:
    """Stop every scan loader still running and wait for it: before the process ends, with
    or without an event loop (a screenshot run never enters one, so never says aboutToQuit)."""
    for loader in list(_RUNNING):
        loader.cancel()
        loader.wait()


def _keep(loader: ScanLoader) -> None:
    """Hold the loader until it has finished, and stop it when the application quits (a QThread
    destroyed while running aborts the process)."""
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance()
    if app is not None and not app.property("phototheo_scan_quit_hook"):
        app.aboutToQuit.connect(stop_loaders)
        app.setProperty("phototheo_scan_quit_hook", True)
    _RUNNING.add(loader)
    loader.finished.connect(lambda: _RUNNING.discard(loader))


class PlatePanel(QWidget):
    loaded = Signal()

    def __init__(self, station: str, cache_root: Path | None = None, parent=None):
        super().__init__(parent)
        self.station = station
        self.cache_root = cache_root or default_cache_root()
        self.path: str | None = None
        self.loader: ScanLoader | None = None
        self.view = PlateView()
        self.open_button = QPushButton()
        self.open_button.clicked.connect(self.choose_scan)
        self.fit_button = QPushButton()
        self.fit_button.clicked.connect(self.view.fit)
        self.loupe_box = QCheckBox()
        self.loupe_box.toggled.connect(self._set_loupe)
        self.refine_box = QCheckBox()
        self.refine_box.toggled.connect(lambda on: setattr(self.view, "refine", on))
        self.target = QComboBox()  # what a click measures: the selected row, or a fiducial
        self.target.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToContents)
        self.next_button = QPushButton()
        self.next_button.clicked.connect(self.go_to_next)
        self.find_button = QPushButton()  # app/gui/plates/find_marks.py: every fiducial, no click
        self.contrast_label = QLabel()
        self.contrast = QSlider(Qt.Orientation.Horizontal)
        self.contrast.setRange(0, 100)  # tenths of a percent clipped at each end
        self.contrast.setMaximumWidth(140)
        self.contrast.valueChanged.connect(lambda v: self.view.set_contrast(v / 10.0))
        self.where = QLabel()
        self.where.setMinimumWidth(0)
        self.view.source_lost.connect(self._failed)
        self.view.cursor_moved.connect(
            lambda u, v: self.where.setText(f"u {u:.1f}  v {v:.1f} px"))
        # a tool bar, not a row of buttons: when the panel is narrow (1024-px screens) it folds
        # its last tools behind an arrow instead of widening the window's right half; Find
        # marks comes second, so that a plate's first step is never behind the arrow
        tools = QToolBar()
        for w in (self.open_button, self.find_button, self.fit_button, self.loupe_box,
                  self.refine_box, self.target, self.next_button):
            tools.addWidget(w)
        self.progress = QProgressBar()
        self.progress.setRange(0, 1000)
        self.cancel_button = QPushButton()
        self.cancel_button.clicked.connect(self.cancel)
        busy = QHBoxLayout()  # the second row: contrast, the loader's progress, the cursor
        self.contrast.setMinimumWidth(60)
        busy.addWidget(self.contrast_label)
        busy.addWidget(self.contrast)
        busy.addWidget(self.progress, 1)
        busy.addWidget(self.cancel_button)
        busy.addStretch(0)
        busy.addWidget(self.where)
        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(tools)
        lay.addLayout(busy)
        lay.addWidget(self.message)
        lay.addWidget(self.view, 1)
        self.selected: str | None = None
        self.target.setVisible(False)
        self._show_busy(False)
        self.retranslate()

    def retranslate(self) -> None:
        self.open_button.setText(self.tr("Open scan…"))
        self.fit_button.setText(self.tr("Fit"))
        self.loupe_box.setText(self.tr("Loupe"))
        self.refine_box.setText(self.tr("Centre on the mark"))
        self.refine_box.setToolTip(self.tr("A click finds the centre of the mark near it "
                                           "(sub-pixel)"))
        self.next_button.setText(self.tr("Next unmeasured"))
        self.find_button.setText(text("marks.find_button", current_language()))
        self.find_button.setToolTip(text("marks.find_tip", current_language()))
        self.contrast_label.setText(self.tr("Contrast"))
        self.contrast.setToolTip(self.tr("Per cent of the values clipped at each end"))
        self.cancel_button.setText(self.tr("Cancel"))
        self.target.setToolTip(self.tr("What a click on the scan measures"))
        if self.target.count():
            self.target.setItemText(0, self.tr("Point of the selected row"))
        for i in range(1, self.target.count()):
            self.target.setItemText(i, self.tr("Fiducial %1").replace(
                "%1", self.target.itemData(i)))
        self._keep_target_whole()
        if self.path is None and not self.message.property("error"):
            self.message.setText(self.tr("No scan for station %1.").replace("%1", self.station))

    def changeEvent(self, event):
        if event.type() == QEvent.Type.LanguageChange:
            self.retranslate()
        super().changeEvent(event)

    def _set_loupe(self, on: bool) -> None:
        self.view.loupe = on
        self.view.viewport().update()

    def _show_busy(self, busy: bool) -> None:
        self.progress.setVisible(busy)
        self.cancel_button.setVisible(busy)

    def choose_scan(self) -> None:
        folder = str(Path(self.path).parent) if self.path else ""
        path, _f = QFileDialog.getOpenFileName(
            self, self.tr("Open scan"), folder,
            self.tr("Scans (*.tif *.tiff *.jpg *.jpeg *.png);;All files (*)"))
        if path:
            self.open(path)

    def open(self, path: str | None) -> None:
        """Show the scan at ``path`` (None: none); the work runs in the loader thread."""
        self.cancel()
        self.path = path
        self.message.setProperty("error", False)
        self.message.setStyleSheet("")
        self.view.set_info(None)
        if path is None:
            self.retranslate()
            self.message.show()
            return
        self.message.setText(self.tr("Opening %1…").replace("%1", Path(path).name))
        self.message.show()
        loader = ScanLoader(path, self.cache_root)  # no parent: it may outlive the panel
        _keep(loader)
        def mine(slot):  # a replaced loader's late signals are dropped, not shown, and so
            # are those that come after the panel was deleted (its window closed)
            return lambda *args: slot(*args) if isValid(self) and self.loader is loader \
                else None

        loader.info.connect(mine(self.view.set_info))
        loader.preview.connect(mine(self.view.set_preview))
        loader.progress.connect(mine(lambda f: self.progress.setValue(int(f * 1000))))
        loader.done.connect(mine(self._loaded))
        loader.failed.connect(mine(self._failed))
        loader.cancelled.connect(mine(lambda: self._finish(self.tr("Opening was cancelled."))))
        self.loader = loader
        self.progress.setValue(0)
        self._show_busy(True)
        loader.start()

    def cancel(self) -> None:
        """Stop opening (the Cancel button; also before another scan is opened)."""
        if self.loader is not None:
            running = self.loader.isRunning()
            self.loader.cancel()
            self.loader.wait()
            self.loader = None  # its queued signals are dropped from now on
            self._show_busy(False)
            if running:
                self.view.set_info(None)
                self.path = None
                self._finish(self.tr("Opening was cancelled."))

    def wait_loaded(self) -> None:
        """Block until the loader is done and its signals are delivered (screenshots, tests)."""
        from PySide6.QtWidgets import QApplication

        if self.loader is not None:
            self.loader.wait()
        QApplication.processEvents()

    def _finish(self, text: str | None) -> None:
        self._show_busy(False)
        self.loader = None
        self.message.setVisible(bool(text))
        self.message.setText(text or "")

    def _loaded(self, pyramid) -> None:
        self.view.set_pyramid(pyramid)
        with QSignalBlocker(self.contrast):  # the view may start stretched (16-bit): show it
            self.contrast.setValue(round(self.view.clip_percent * 10))
        self._finish(None)
        self.loaded.emit()

    def _failed(self, exc) -> None:
        text = render(message_of(exc) if isinstance(exc, BaseException) else exc,
                      current_language())  # a ScanError through its catalogue code
        self.message.setProperty("error", True)
        self._finish(text)
        self.message.setStyleSheet("color: #c03030")
        self.loaded.emit()

    def set_fiducials(self, names: list[str]) -> None:
        """The marks a click can measure (the choice is kept if that mark is still there)."""
        keep = self.fiducial_target()
        if [self.target.itemData(i) for i in range(1, self.target.count())] == names:
            return
        with QSignalBlocker(self.target):
            self.target.clear()
            self.target.addItem("", None)
            for n in names:
                self.target.addItem("", n)
            self.target.setCurrentIndex(max(self.target.findData(keep), 0) if keep else 0)
        self.target.setVisible(bool(names))
        self.retranslate()

    def _keep_target_whole(self) -> None:
        """The tool bar folds a tool it has no room for behind its arrow, but squeezes one
        that may shrink: the choice's text is never cut."""
        self.target.setMinimumWidth(0)
        self.target.setMinimumWidth(self.target.sizeHint().width())

    def fiducial_target(self) -> str | None:
        return self.target.currentData() if self.target.currentIndex() > 0 else None

    def next_fiducial(self) -> None:
        """After a mark is measured, the next one is chosen (the last goes back to points)."""
        i = self.target.currentIndex()
        self.target.setCurrentIndex(i + 1 if 0 < i < self.target.count() - 1 else 0)

    def note(self, text: str) -> None:
        """A passing remark (not an error) in the message line."""
        self.message.setProperty("error", False)
        self.message.setStyleSheet("")
        self.message.setText(text)
        self.message.show()

    def go_to_next(self) -> None:
        name = self.view.next_unmeasured(self.selected)
        if name is not None:
            self.selected = name
