"""A recovered field book that came from a CSV still knows that file, so its scans (named
relative to it) are found again (before, the copy kept only the project path: None)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from app.model import Document, example_fieldbook

ROOT = Path(__file__).resolve().parents[2]

CRASHED = """
import os, sys
from pathlib import Path
from app.model import Document, example_fieldbook
doc = Document(example_fieldbook(), None, recovery_dir=Path(sys.argv[1]), source=sys.argv[2])
doc.modified = True
doc.write_recovery()
os._exit(1)  # a crash: no cleanup
"""


def test_a_recovered_csv_book_keeps_its_source(tmp_path):
    rec, csv = tmp_path / "rec", str(tmp_path / "survey" / "book.csv")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    assert subprocess.run([sys.executable, "-c", CRASHED, str(rec), csv], env=env,
                          timeout=120).returncode == 1
    doc = Document(example_fieldbook(), None, recovery_dir=rec)
    copies = doc.orphaned_recovery()
    assert len(copies) == 1 and copies[0].source is None and copies[0].origin == csv
    doc.restore_recovery(copies[0])
    assert doc.path is None and doc.source == csv and doc.modified
