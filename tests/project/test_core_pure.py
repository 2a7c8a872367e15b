"""core is the pure solver: importing all of it must not pull in Qt, matplotlib or app."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_core_imports_no_qt_matplotlib_or_app():
    code = (
        "import sys, pkgutil, importlib, core\n"
        "for m in pkgutil.walk_packages(core.__path__, 'core.'):\n"
        "    importlib.import_module(m.name)\n"
        "bad = sorted(n for n in sys.modules if n.split('.')[0] in "
        "('PySide6', 'shiboken6', 'matplotlib', 'app'))\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == ""


def test_core_source_has_no_forbidden_import_lines():
    for path in (ROOT / "core").rglob("*.py"):
        for line in path.read_text(encoding="utf-8").splitlines():
            s = line.strip()
            for mod in ("PySide6", "shiboken6", "matplotlib", "app"):
                assert not s.startswith((f"import {mod}", f"from {mod}")), (path, line)


def test_the_document_model_imports_no_qt():
    code = ("import sys, app.model\n"
            "qt = ('PySide6', 'shiboken6')\n"
            "print(','.join(n for n in sys.modules if n.split('.')[0] in qt))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == ""
