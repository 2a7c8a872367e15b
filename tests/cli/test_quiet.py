"""The command line prints nothing on stderr but its own one line: Qt's and
matplotlib's chatter (missing glyphs, QPainter notes, start-up notes) goes to logging."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "resources" / "samples" / "general_pair.csv"


def _env(**extra):
    env = {k: v for k, v in os.environ.items()
           if k not in ("QT_QPA_PLATFORM", "XDG_RUNTIME_DIR", "DISPLAY", "PHOTOTHEO_LOG")}
    return dict(env, PYTHONPATH=str(ROOT), **extra)


@pytest.mark.parametrize("suffix", [".pdf", ".html"])
def test_a_report_with_missing_glyphs_prints_nothing_on_stderr(tmp_path, suffix):
    text = SAMPLE.read_text(encoding="utf-8").replace("\n1,", "\n🏔点1,", 1)
    book = tmp_path / "glyphs.csv"
    book.write_text(text.replace("# name: Quarry", "# name: 🏔 Quarry 点"), encoding="utf-8")
    out = tmp_path / f"r{suffix}"
    run = subprocess.run([sys.executable, "-m", "app", "solve", str(book), "--report", str(out),
                          "--xlsx", str(tmp_path / "r.xlsx")], cwd=ROOT, env=_env(),
                         capture_output=True, text=True, timeout=180)
    assert run.returncode == 0 and run.stderr == "", run.stderr
    assert out.stat().st_size > 1000
    loud = subprocess.run([sys.executable, "-m", "app", "solve", str(book), "--report", str(out)],
                          cwd=ROOT, env=_env(PHOTOTHEO_LOG="warning"), capture_output=True,
                          text=True, timeout=180)
    assert "missing from font" in loud.stderr  # routed, not lost: there when asked for


def test_qt_messages_go_to_logging():
    code = ("from app.quiet import quiet_command_line, route_qt_messages\n"
            "quiet_command_line(); route_qt_messages()\n"
            "from PySide6.QtGui import QGuiApplication, QImage, QPainter\n"
            "app = QGuiApplication(['x', '-platform', 'offscreen'])\n"
            "print(QPainter().begin(QImage()))\n")
    quiet = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=_env(),
                           capture_output=True, text=True, timeout=60)
    assert quiet.stdout.strip() == "False" and quiet.stderr == "", quiet.stderr
    loud = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=_env(PHOTOTHEO_LOG="debug"),
                          capture_output=True, text=True, timeout=60)
    assert "phototheo log: phototheo.qt: QPainter::begin" in loud.stderr


WINDOW_RUN = """
import sys
from PySide6.QtCore import QTimer, qWarning
from PySide6.QtWidgets import QApplication
from app import gui
app = QApplication(sys.argv[:1])
def warn_then_quit():  # in one timer: a slow start must not let the quit come first
    qWarning("a real warning")
    QTimer.singleShot(100, app.quit)
QTimer.singleShot(1500, warn_then_quit)
sys.exit(gui.run())
"""


def test_a_headless_window_says_nothing_of_its_platform_plugin(tmp_path):
    """The offscreen plugin's note about size hints is not the program's: dropped; anything
    else Qt says still reaches stderr."""
    run = subprocess.run([sys.executable, "-c", WINDOW_RUN], cwd=ROOT, capture_output=True,
                         text=True, timeout=120,
                         env=_env(QT_QPA_PLATFORM="offscreen", HOME=str(tmp_path),
                                  XDG_RUNTIME_DIR=str(tmp_path)))
    assert run.returncode == 0, run.stderr
    assert "propagateSizeHints" not in run.stderr
    assert "a real warning" in run.stderr
