"""The bundle's build files stay usable (the bundle itself is built and run by make bundle-test)."""

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_spec_and_smoke_script_parse():
    compile((ROOT / "packaging" / "phototheo.spec").read_text(encoding="utf-8"),
            "phototheo.spec", "exec")
    out = subprocess.run(["bash", "-n", str(ROOT / "scripts" / "bundle_smoke.sh")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_ci_runs_the_suite_then_the_bundle_and_the_extra_installs_pyinstaller():
    steps = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()
             if line.strip().startswith("make ")]
    assert steps == ["make test", "make bundle-test"]
    pyproject = (ROOT / "pyproject.toml").read_text()  # no tomllib before Python 3.11
    assert re.search(r'^bundle = \[[^\]]*"pyinstaller', pyproject, re.M | re.I)
    # what `make bundle` would run on a fresh machine (-n: said, not done; -B: as if new)
    plan = subprocess.run(["make", "-n", "-B", "bundle"], cwd=ROOT, capture_output=True,
                          text=True, check=True).stdout
    assert '-e ".[bundle]"' in plan and "-c constraints.txt" in plan
    assert re.search(r"-m PyInstaller .*\n?.*packaging/phototheo\.spec", plan)
