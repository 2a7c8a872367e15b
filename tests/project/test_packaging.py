"""Resources must be found from an installed (non-editable) wheel, not only from the checkout."""

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_wheel_carries_packages_resources_and_entry_point(tmp_path):
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps",
                          "--no-build-isolation", "-q", "-w", str(tmp_path), str(ROOT)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    wheel = next(tmp_path.glob("phototheo-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    for needed in ("core/solve/solver.py", "app/cli.py", "app/gui/__init__.py",
                   "app/report/__init__.py", "resources/samples/general_pair.csv",
                   "resources/samples/example.phototheo",
                   "resources/samples/general_pair.truth.json",
                   "resources/samples/general_pair_L.gsi"):
        assert needed in names, needed
    qm = [n for n in names if n.startswith("resources/translations/") and n.endswith(".qm")]
    ts = [n for n in (ROOT / "resources" / "translations").glob("*.qm")]
    assert len(qm) == len(ts)
    entry = next(n for n in names if n.endswith("entry_points.txt"))
    assert "phototheo = app.cli:main" in zipfile.ZipFile(wheel).read(entry).decode()
    assert not any(n.startswith("tests/") for n in names)
