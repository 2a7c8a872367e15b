# PyInstaller spec of the one-folder bundle dist/phototheo/ (the window and the command line).
#
# Linux (tested here):   make bundle
#   or by hand:          python -m pip install -e ".[bundle]"
#                        python -m PyInstaller --noconfirm --clean \
#                            --distpath dist --workpath build/pyinstaller packaging/phototheo.spec
#
# Windows (NOT tested here; the same spec is written to work there), in PowerShell:
#   py -3.11 -m venv .venv
#   .venv\Scripts\python -m pip install -e ".[bundle]"
#   .venv\Scripts\python -m PyInstaller --noconfirm --clean `
#       --distpath dist --workpath build\pyinstaller packaging\phototheo.spec
# This gives dist\phototheo\phototheo.exe (a console program: `phototheo.exe solve FILE`) and
# dist\phototheo\phototheo-window.exe (the same program without a console window, for a
# desktop shortcut and for "Open with"). Zip the folder dist\phototheo to hand it out.
# PyInstaller does not cross-compile: build the Windows bundle on Windows.
#
# What goes in: our packages (app, core, resources with the samples, translations and icons),
# Qt's plugins for the platforms (xcb, wayland, offscreen; windows on Windows), image formats
# (incl. SVG) and icon engines, Qt's own Russian translations, matplotlib's data (the DejaVu
# fonts the report embeds) and, if installed, the readers and writers other features import
# lazily (ezdxf, tifffile, imagecodecs, Pillow). What stays out: tests, tkinter, Qt WebEngine,
# QML/Quick and the other Qt modules the program never imports.

import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_data_files, collect_submodules

ROOT = Path(SPECPATH).resolve().parent  # noqa: F821 — SPECPATH is set by PyInstaller
sys.path.insert(0, str(ROOT))
WINDOWS = sys.platform == "win32"


def importable(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):
        return False


# Our data: every file under resources/ but the translation sources and caches, kept at the
# same package paths so importlib.resources.files("resources.…") finds them in the bundle.
datas = []
for path in sorted((ROOT / "resources").rglob("*")):
    if path.is_file() and path.suffix not in (".py", ".pyc", ".ts") \
            and "__pycache__" not in path.parts:
        datas.append((str(path), str(path.parent.relative_to(ROOT))))

# Imported by name at run time (importlib.resources, lazy imports inside functions).
hiddenimports = (collect_submodules("app") + collect_submodules("core")
                 + collect_submodules("resources")
                 + ["matplotlib.backends.backend_qtagg", "matplotlib.backends.backend_agg",
                    "matplotlib.backends.backend_svg"])

# Optional readers and writers (DXF export, scanned plates): in the bundle when installed.
if importable("ezdxf"):
    hiddenimports += collect_submodules("ezdxf", filter=lambda n: ".acc." not in n
                                        and ".addons.drawing.qtviewer"
                                        not in n and ".addons.xqt" not in n
                                        and "pyqt" not in n.lower())
    datas += collect_data_files("ezdxf")
if importable("tifffile"):
    hiddenimports += ["tifffile"]
if importable("imagecodecs"):
    # imagecodecs imports each codec on first use; the bundle carries the ones a scanned
    # plate is stored with (TIFF's own compressions, JPEG, JPEG 2000, PNG, WebP, ZStd, LZMA;
    # LZW, PackBits and the predictors live in _imcd) rather than all ~90 (80 MB). A codec
    # left out fails with imagecodecs' own "cannot import" message, which the reader reports.
    hiddenimports += ["imagecodecs", "imagecodecs._imcd", "imagecodecs._shared",
                      *[f"imagecodecs._{c}" for c in ("zlib", "deflate", "jpeg8", "jpeg2k",
                                                      "png", "webp", "zstd", "lzma")
                        if importable(f"imagecodecs._{c}")]]
if importable("PIL"):
    hiddenimports += ["PIL.Image", "PIL.TiffImagePlugin", "PIL.JpegImagePlugin",
                      "PIL.PngImagePlugin"]


def _imports(module: str) -> bool:
    """Whether our own code imports ``module`` (then the bundle must carry it)."""
    pattern = re.compile(rf"^\s*(import|from)\s+{re.escape(module)}\b", re.M)
    return any(pattern.search(f.read_text(encoding="utf-8", errors="replace"))
               for pkg in ("app", "core") for f in (ROOT / pkg).rglob("*.py"))


excludes = [
    # never used by the program
    "tkinter", "_tkinter", "turtle", "idlelib", "matplotlib.backends._backend_tk",
    "matplotlib.backends.backend_tkagg", "matplotlib.backends.backend_tkcairo",
    "matplotlib.backends.backend_wx", "matplotlib.backends.backend_wxagg",
    "matplotlib.backends.backend_gtk3agg", "matplotlib.backends.backend_gtk4agg",
    "PyQt5", "PyQt6", "PySide2", "IPython", "jupyter_client", "ipykernel", "notebook",
    # tests and development tools
    "pytest", "_pytest", "pytestqt", "hypothesis", "mypy", "ruff", "pypdf", "setuptools",
    "pip", "numpy.f2py", "sphinx", "docutils",
    # Qt modules the program never imports (the PySide6 hooks would otherwise follow
    # matplotlib's or pandas's optional imports into them)
    "PySide6.QtWebEngineCore", "PySide6.QtWebEngineWidgets", "PySide6.QtWebEngineQuick",
    "PySide6.QtWebChannel", "PySide6.QtWebSockets", "PySide6.QtQml", "PySide6.QtQuick",
    "PySide6.QtQuickWidgets", "PySide6.QtQuick3D", "PySide6.QtNetwork", "PySide6.QtSql",
    "PySide6.QtMultimedia", "PySide6.QtMultimediaWidgets", "PySide6.Qt3DCore",
    "PySide6.QtCharts", "PySide6.QtDataVisualization", "PySide6.QtGraphs",
    "PySide6.QtDesigner", "PySide6.QtUiTools", "PySide6.QtHelp", "PySide6.QtTest",
    "PySide6.QtOpenGL", "PySide6.QtOpenGLWidgets", "PySide6.QtPdf", "PySide6.QtPdfWidgets",
    "PySide6.QtBluetooth", "PySide6.QtPositioning", "PySide6.QtLocation",
    "PySide6.QtSerialPort", "PySide6.QtRemoteObjects", "PySide6.QtScxml",
    "PySide6.QtStateMachine", "PySide6.QtTextToSpeech", "PySide6.QtConcurrent",
    # ezdxf's compiled accelerators (13 MB): ezdxf falls back to its pure-Python code
    # (as with EZDXF_DISABLE_C_EXT=1); the package ezdxf.acc itself is needed
    *[f"ezdxf.acc.{m}" for m in ("bezier3p", "bezier4p", "bspline", "construct", "linetypes",
                                  "mapbox_earcut", "matrix44", "np_support", "vector")],
    # Pillow's AVIF codec (libavif, 5 MB) and its Tk bridge: no plate is stored as AVIF
    "PIL._avif", "PIL.AvifImagePlugin", "PIL._imagingtk", "PIL.ImageTk",
]
# pandas imports scipy only for interpolation methods the program never calls; 73 MB saved
# unless our own code starts to import scipy.
if not _imports("scipy"):
    excludes.append("scipy")
else:  # scipy's own modules import numpy.f2py (fiducials and matching failed without it)
    excludes.remove("numpy.f2py")

a = Analysis(  # noqa: F821 — the names below are PyInstaller's spec globals
    [str(ROOT / "packaging" / "phototheo_main.py")],
    pathex=[str(ROOT)],
    datas=datas,
    hiddenimports=hiddenimports,
    excludes=excludes,
    hooksconfig={"matplotlib": {"backends": ["QtAgg", "Agg", "SVG"]}},
    noarchive=False,
)


def _keep(entry) -> bool:
    """Drop Qt's translations of languages the program does not offer, and test folders."""
    dest = entry[0].replace("\\", "/")
    parts = dest.split("/")
    if "mpl-data/sample_data" in dest:
        return False
    if "/translations/" in dest and dest.endswith(".qm") and "PySide6" in parts:
        return dest.endswith(("_ru.qm", "_en.qm"))
    return "tests" not in parts


# Qt platform plugins for embedded devices and remote frame buffers (eglfs, linuxfb, vnc,
# vkkhrdisplay, touch input from evdev/tuio) and the Wayland compositor-side plugins: a desktop
# program runs on xcb, wayland, windows, or offscreen for the smoke test and screenshots.
_UNUSED_QT = re.compile(r"plugins/(egldeviceintegrations|generic|"
                        r"wayland-graphics-integration-server)/|"
                        r"plugins/platforms/lib(qeglfs|qlinuxfb|qvnc|qvkkhrdisplay|qminimalegl)|"
                        r"libQt6EglFs|libQt6EglFSDeviceIntegration|"
                        r"libQt6Network")  # only the excluded plugins and QtNetwork use it


def _keep_binary(entry) -> bool:
    dest = entry[0].replace("\\", "/")
    return "tests" not in dest.split("/") and not _UNUSED_QT.search(dest)


def _has_debug_info(path: str) -> bool:
    out = subprocess.run(["readelf", "-S", "-W", path], capture_output=True, text=True)
    return out.returncode == 0 and ".debug_info" in out.stdout


def _strip_debug(entry):
    """Some libraries arrive with their debug information (pyenv's libpython: 22 MB of 28;
    kiwisolver, fontTools' and Pillow's extensions). Those are copied with --strip-debug, which
    leaves the symbol and dynamic tables alone; the vendored libraries of wheels (*.libs
    folders, patched by auditwheel) are left as they are."""
    dest, src, kind = entry
    if WINDOWS or not shutil.which("strip") or not shutil.which("readelf") \
            or any(p.endswith(".libs") for p in Path(dest).parts) or not _has_debug_info(src):
        return entry
    out = Path(workpath) / "stripped" / dest  # noqa: F821 — workpath is set by PyInstaller
    out.parent.mkdir(parents=True, exist_ok=True)
    if subprocess.run(["strip", "--strip-debug", "-o", str(out), src]).returncode != 0:
        return entry
    return (dest, str(out), kind)


a.datas = [e for e in a.datas if _keep(e)]
a.binaries = [_strip_debug(e) for e in a.binaries if _keep_binary(e)]

pyz = PYZ(a.pure)  # noqa: F821
ico = ROOT / "packaging" / "phototheo.ico"  # Windows only; made by packaging/make_ico.py
icon = str(ico) if WINDOWS and ico.is_file() else None
exes = [EXE(  # noqa: F821
    pyz, a.scripts, [], exclude_binaries=True, name="phototheo", console=True,
    strip=False, upx=False, icon=icon)]
if WINDOWS:  # a second launcher without a console window for the desktop
    exes.append(EXE(  # noqa: F821
        pyz, a.scripts, [], exclude_binaries=True, name="phototheo-window", console=False,
        strip=False, upx=False, icon=icon))
coll = COLLECT(*exes, a.binaries, a.datas, strip=False, upx=False, name="phototheo")  # noqa: F821
