"""Read, check, solve and print a big field book, each stage against a peer in this process.

Run: .venv/bin/python benchmarks/bench_read.py [N_POINTS] [--before CHECKOUT]
(default 100 000 points, two stations). Times are CPU seconds (the machine is shared: compare the
ratios, not the seconds). Peers, the least any program writing the same must do: pandas.read_csv
of the file as text (reading), numpy.savetxt of the numbers in the summary's tables, points and
parallaxes (the text), json.dumps of ``solution_to_dict``, the dict ``--json`` prints
(``core.base.jsonout``, orjson, writes it; the text read back is checked against the peer's). Then
``phototheo solve big.csv`` and ``… --json`` as the command line runs them, in a child each: CPU
time (user + system) and peak RSS (budget: < 5 s, 800 MB); with ``--before``, the same two of
another checkout (e.g. the main branch) in the same sitting, interleaved.
"""

from __future__ import annotations

import io as stdio
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from app.textsummary import summary  # noqa: E402
from core.base import jsonout  # noqa: E402
from core.run import io  # noqa: E402
from core.run.serialize import solution_to_dict  # noqa: E402
from core.solve.solver import solve  # noqa: E402
from tests.synthetic.synth import synthetic_pair  # noqa: E402

TABLE = ("x", "z", "x0", "z0", "v_x", "v_z", "w_x", "w_z")


def _cpu(fn):
    t = time.process_time()
    out = fn()
    return out, time.process_time() - t


#: The child's own peak RSS: VmHWM of its address space after exec (ru_maxrss would count the
#: memory of this process, which the child had before exec).
CHILD_RUN = """import atexit, sys
def hwm():
    with open("/proc/self/status") as f:
        kb = [line.split()[1] for line in f if line.startswith("VmHWM:")][0]
    sys.stderr.write(f"VmHWM {kb}\\n")
atexit.register(hwm)
from app.cli import main
sys.exit(main(sys.argv[1:]))
"""


def _child(args: list[str], root: Path = ROOT) -> tuple[float, float]:
    """CPU seconds (user + system) and peak RSS (MB) of one command-line run of ``root``."""
    env = dict(os.environ, PYTHONPATH=str(root))
    # cwd too: ``python -c`` puts the working folder before PYTHONPATH on sys.path
    proc = subprocess.Popen([sys.executable, "-c", CHILD_RUN, *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, env=env, text=True, cwd=root)
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode not in (0, 1) or "VmHWM" not in err:
        raise SystemExit(f"phototheo {' '.join(args)} exited with {proc.returncode}: {err}")
    kb = int(err.rsplit("VmHWM", 1)[1].split()[0])
    return usage.ru_utime + usage.ru_stime, kb / 1024


def _row(name: str, t: float, peer: float | None = None) -> None:
    ratio = f"   ratio {t / peer:5.1f}x" if peer else ""
    print(f"  {name:34s} {t:6.2f}{ratio}")


def main() -> int:
    argv = sys.argv[1:]
    before = None
    if "--before" in argv:
        at = argv.index("--before")
        before = Path(argv[at + 1]).resolve()
        del argv[at:at + 2]
    n = int(argv[0]) if argv else 100_000
    fb, _ = synthetic_pair(0, n)
    options = {"ensure_ascii": False, "allow_nan": False}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "big.csv"
        io.write_csv(fb, path)
        _, peer_read = _cpu(lambda: pd.read_csv(path, comment="#", dtype=str))
        book, read = _cpu(lambda: io.load(path))
        obs, check = _cpu(book.checked_observations)
        sol, solved = _cpu(lambda: solve(obs, book.settings))
        _, text = _cpu(lambda: summary(book, sol, "big.csv"))
        numbers = [np.column_stack([getattr(r.points, c) for c in TABLE])
                   for r in sol.images.values()]
        par = sol.parallax  # its table too
        numbers.append(np.column_stack([par.p, par.p0, par.v_p]))
        _, peer_text = _cpu(lambda: [np.savetxt(stdio.StringIO(), a, fmt="%10.4f")
                                     for a in numbers])
        # The JSON as --json makes it: a fresh solution (the summary built its DataFrames).
        sol = solve(obs, book.settings)
        plain, as_dict = _cpu(lambda: solution_to_dict(sol, "big.csv"))
        out, written = _cpu(lambda: jsonout.dumps(plain))
        peer, dumps = _cpu(lambda: json.dumps(plain, **options))
        same = json.loads(out) == json.loads(peer)
        plain = peer = out = None  # their memory back before the children run
        runs = [("phototheo solve big.csv", ["solve", str(path)], ROOT),
                ("phototheo solve big.csv --json", ["solve", str(path), "--json"], ROOT)]
        if before is not None:
            runs[1:1] = [("before: phototheo solve big.csv", runs[0][1], before)]
            runs.append(("before: … --json", runs[-1][1], before))
        cli = [(name, _child(args, root)) for name, args, root in runs]
    rows = sum(len(t) for t in book.stations.values())
    print(f"{rows} rows ({n} points, two stations), CPU seconds, load average "
          f"{os.getloadavg()[0]:.2f}")
    _row("peer pandas.read_csv (text)", peer_read)
    _row("read  (io.load)", read, peer_read)
    _row("check (observations)", check, peer_read)
    _row("solve", solved)
    _row("peer numpy.savetxt of its numbers", peer_text)
    _row("text summary", text, peer_text)
    _row("--json: peer solution_to_dict", as_dict)
    _row("--json: peer json.dumps of it", dumps)
    _row("--json: jsonout.dumps of it (orjson)", written, dumps)
    print(f"  --json: read back, the peer's JSON     {'yes' if same else 'NO'}")
    _row("total, text", read + check + solved + text)
    _row("total, --json", read + check + solved + as_dict + written)
    for name, (cpu, rss) in cli:
        print(f"  {name:34s} {cpu:6.2f} s CPU, peak RSS {rss:5.0f} MB")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
