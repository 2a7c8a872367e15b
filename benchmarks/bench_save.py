"""How long Save keeps the GUI thread busy, against making the project text on it (the old way).

Run: QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/bench_save.py [N_ROWS]
A 20 ms QTimer ticks on the GUI thread while ``FileActions.save_to`` runs; the longest gap
between ticks is the longest the window could not repaint or take a key. The peer, in the same
process, is the project text made and written on the GUI thread (what Save did before).
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from PySide6.QtCore import QSettings, QTimer  # noqa: E402
from PySide6.QtWidgets import QApplication, QWidget  # noqa: E402

from app.gui.files import FileActions  # noqa: E402
from app.model import Document  # noqa: E402
from core.base import atomic  # noqa: E402
from core.run import io  # noqa: E402
from tests.synthetic.synth import synthetic_pair  # noqa: E402


def main() -> int:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    app = QApplication.instance() or QApplication([])
    fb, _ = synthetic_pair(3, n=n)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        doc = Document(fb, None, recovery_dir=folder / "rec")
        parent = QWidget()
        settings = QSettings(str(folder / "s.ini"), QSettings.Format.IniFormat)
        files = FileActions(doc, settings, parent, lambda: None)
        files.autosave_timer.stop()
        t0 = time.perf_counter()
        atomic.write_text(folder / "peer.phototheo", io.project_to_json(doc.fieldbook.copy()))
        peer = time.perf_counter() - t0

        ticks: list[float] = []
        timer = QTimer()
        timer.timeout.connect(lambda: ticks.append(time.perf_counter()))
        timer.start(20)
        doc.modified = True
        t0 = time.perf_counter()
        ticks.append(t0)
        ok = files.save_to(str(folder / "p.phototheo"))
        total = time.perf_counter() - t0
        ticks.append(time.perf_counter())
        timer.stop()
        gap = max(b - a for a, b in zip(ticks[:-1], ticks[1:], strict=True))
        app.processEvents()
    print(f"rows per station      {n}")
    print(f"saved                 {ok}")
    print(f"peer (on GUI thread)  {peer:.2f} s blocked")
    print(f"save_to total         {total:.2f} s, {len(ticks) - 2} timer ticks meanwhile")
    print(f"longest GUI stall     {gap * 1000:.0f} ms = {gap / peer:.4f} × the peer's stall")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
