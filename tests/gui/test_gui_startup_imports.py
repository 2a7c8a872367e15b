"""The window's cold start loads only what the first solved picture needs (issue 7, item 19).

A fresh interpreter builds the window on the bundled example offscreen, solves and draws, as
benchmarks/bench_gui.py does, then lists sys.modules: the libraries for reports, workbooks, DXF,
scans and statistics load when they are first used, never at start; nor does pandas: the
field book and the results are ``core.table.Table``s (pandas was a seventh of a cold start)."""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

_START = """
import json, sys, tempfile
from pathlib import Path
import app.gui; app.gui.preload()  # what app.gui.run() does first
from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication
from app.gui.main_window import MainWindow
from app.model import Document, example_fieldbook
qt = QApplication([])
d = Path(tempfile.mkdtemp(prefix="phototheo-start-"))
w = MainWindow(Document(example_fieldbook(), recovery_dir=d / "rec"),
               QSettings(str(d / "s.ini"), QSettings.Format.IniFormat))
w.resize(1440, 900)
w.show()
w.solve_now()
qt.processEvents()
w.plots.pages["vectors"].canvas.draw()
solved = w.solution is not None and all(r.success for r in w.solution.images.values())
w.document.modified = False
w.close()
print(json.dumps({"solved": solved, "modules": sorted(sys.modules)}))
"""

#: Loaded on first use only: each is tens of milliseconds or more of a start that is measured
#: against a bare PySide6 + matplotlib window.
LAZY = ("pandas", "scipy", "openpyxl", "ezdxf", "tifffile", "imagecodecs", "pypdf", "app.report",
        "app.textsummary", "app.cli_gsi", "core.gsi", "core.gsi_write", "app.gsi_merge")


def test_the_window_starts_without_the_libraries_it_loads_on_first_use():
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(ROOT))
    proc = subprocess.run([sys.executable, "-c", _START], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["solved"]  # the start measured is the one that ends in a solved picture
    modules = out["modules"]
    assert "matplotlib.figure" in modules and "app.gui.main_window" in modules
    loaded = sorted(m for m in modules if m.split(".")[0] in LAZY or m.startswith(LAZY))
    assert not loaded, f"imported at start: {loaded}"
