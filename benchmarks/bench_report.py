"""Time the orientation report of a 50-point field book: PDF and HTML (and XLSX), target ≤ 1.5 s.

Run: .venv/bin/python benchmarks/bench_report.py [N_POINTS] [REPEATS]
The first export of a process also pays for Qt start-up and font registration; it is printed
apart from the best of the following ones, which is what the window sees on every export.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.report import export  # noqa: E402
from core.run.pipeline import solve_fieldbook  # noqa: E402
from tests.synthetic.synth import synthetic_pair  # noqa: E402

TARGET_S = 1.5


def main() -> int:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    fb, _ = synthetic_pair(7, n=n)
    sol = solve_fieldbook(fb)
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for fmt in ("pdf", "html", "xlsx"):
            times = []
            for i in range(repeats + 1):
                path = Path(tmp) / f"report{i}.{fmt}"
                t0 = time.perf_counter()
                export(path, fb, sol)
                times.append(time.perf_counter() - t0)
            best = min(times[1:]) if repeats else times[0]
            worst = max(worst, best)
            size = path.stat().st_size / 1024
            print(f"{n}-point report {fmt:4s}: first {times[0]:.3f} s, best of {repeats} "
                  f"{best:.3f} s, {size:.0f} KiB")
    verdict = "ok" if worst <= TARGET_S else "SLOW"
    print(f"target ≤ {TARGET_S} s: {verdict}")
    return 0 if worst <= TARGET_S else 1


if __name__ == "__main__":
    raise SystemExit(main())
