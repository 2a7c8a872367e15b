"""The window's cold start loads only what the first solved picture needs.

A fresh interpreter builds the window on the bundled example offscreen, solves and draws, as
benchmarks/bench_gui.py does, then lists sys.modules: the libraries for reports, workbooks, DXF,
scans and statistics load when they are first used, never at start; nor does pandas: the
field book is rows of typed cells (``core.book.rows``) and the results are dataclasses of numpy
arrays (pandas was a seventh of a cold start)."""

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _start_script(tmp: Path) -> str:
    """benchmarks/bench_gui.py's own cold start (so the test and the benchmark start the same
    window), then whether it solved and which modules it loaded."""
    spec = importlib.util.spec_from_file_location("bench_gui", ROOT / "benchmarks" / "bench_gui.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    return "import json, sys\n" + bench.OURS.format(tmp=str(tmp)) + """
solved = w.solution is not None and all(r.success for r in w.solution.images.values())
w.document.modified = False
w.close()
print(json.dumps({"solved": solved, "modules": sorted(sys.modules)}))
"""


#: Loaded on first use only: each is tens of milliseconds or more of a start that is measured
#: against a bare PySide6 + matplotlib window.
LAZY = ("pandas", "scipy", "openpyxl", "ezdxf", "tifffile", "imagecodecs", "pypdf", "app.report",
        "app.textsummary", "app.cli_gsi", "core.book.gsi", "tests.synthetic.gsi_write",
        "app.gsi_merge")


def test_the_window_starts_without_the_libraries_it_loads_on_first_use(tmp_path):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(ROOT))
    proc = subprocess.run([sys.executable, "-c", _start_script(tmp_path)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["solved"]  # the start measured is the one that ends in a solved picture
    modules = out["modules"]
    assert "matplotlib.figure" in modules and "app.gui.main_window" in modules
    loaded = sorted(m for m in modules if m.split(".")[0] in LAZY or m.startswith(LAZY))
    assert not loaded, f"imported at start: {loaded}"
