"""The command line's outputs for every bundled sample, written to a folder to compare.

    python scripts/cli_outputs.py REPO OUT        (e.g. a git worktree of main, then this one)
    diff -r OUT_A OUT_B

runs ``REPO/.venv/bin/python -m app solve`` in REPO on each of resources/samples and on a copy
of each .csv sample adjusted together (``# adjustment: combined``, §14): the text, --json, the
other models and frames, --points CSV, --xlsx cell values and --report HTML in both languages.
It writes one file per run under OUT (the report's time of making and the folders replaced by
placeholders); ``diff -r OUT_A OUT_B`` then says what changed.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

RUNS = {"text": [], "json": ["--json"], "gon": ["--angles", "gon"],
        "uniform": ["--model", "uniform", "--json"], "convergent": ["--model", "convergent"],
        "base": ["--frame", "base", "--base-azimuth", "100", "--json"],
        "weighted": ["--weighted", "--json"]}


def _run(repo: Path, args: list[str], out: Path) -> str:
    p = subprocess.run([str(repo / ".venv/bin/python"), "-m", "app", "solve", *args], cwd=repo,
                       capture_output=True, text=True, env={"PATH": "/usr/bin:/bin",
                                                           "QT_QPA_PLATFORM": "offscreen"})
    text = f"rc {p.returncode}\n--- stdout\n{p.stdout}--- stderr\n{p.stderr}"
    return text.replace(str(out), "OUT").replace(str(repo), "REPO")


def _xlsx(path: Path) -> str:
    from openpyxl import load_workbook

    if not path.exists():
        return "(none)\n"
    out = []
    for ws in load_workbook(path).worksheets:
        out.append(f"== {ws.title}")
        out += ["\t".join("" if v is None else repr(v) for v in row)
                for row in ws.iter_rows(values_only=True)]
    return "\n".join(out) + "\n"


def _file(path: Path) -> str:
    return path.read_text(encoding="utf-8") if path.exists() else "(none)\n"


#: the report's "generated" time: the one thing that differs between two runs of one program
STAMP = re.compile(r"\b20\d\d-\d\d-\d\d[ T]\d\d:\d\d(:\d\d)?\b")


def _write(path: Path, text: str) -> None:
    path.write_text(STAMP.sub("<time>", text))


def main(repo: Path, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    samples = sorted(p for p in (repo / "resources/samples").iterdir()
                     if p.suffix in (".csv", ".phototheo", ".xlsx"))
    books = out / "books"
    books.mkdir(exist_ok=True)
    for p in [p for p in samples if p.suffix == ".csv"]:
        combined = books / f"{p.stem}.combined.csv"
        combined.write_bytes(b"# adjustment: combined\n" + p.read_bytes())
        samples.append(combined)
    for s in samples:
        for name, extra in RUNS.items():
            _write(out / f"{s.name}.{name}.txt", _run(repo, [*extra, str(s)], out))
        tmp = out / "tmp"
        tmp.mkdir(exist_ok=True)
        files = {"points.csv": tmp / "p.csv", "book.xlsx": tmp / "b.xlsx",
                 "report.html": tmp / "r.html", "report_ru.html": tmp / "r_ru.html"}
        for f in files.values():
            f.unlink(missing_ok=True)
        log = _run(repo, ["--points", str(files["points.csv"]), str(s)], out)
        log += _run(repo, ["--xlsx", str(files["book.xlsx"]), "--report", str(files["report.html"]),
                           str(s)], out)
        log += _run(repo, ["--lang", "ru", "--report", str(files["report_ru.html"]), str(s)], out)
        _write(out / f"{s.name}.files.log", log)
        _write(out / f"{s.name}.points.csv", _file(files["points.csv"]))
        _write(out / f"{s.name}.xlsx.txt", _xlsx(files["book.xlsx"]))
        for k in ("report.html", "report_ru.html"):
            _write(out / f"{s.name}.{k}", _file(files[k]).replace(str(out), "OUT"))
        for f in files.values():
            f.unlink(missing_ok=True)
        tmp.rmdir()
    print(f"{len(samples)} books, {len(list(out.iterdir()))} files in {out}")


if __name__ == "__main__":
    main(Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve())
