"""``phototheo install-desktop [--remove]``: the program in a Linux desktop's menu, with its icon,
and ``*.phototheo`` files known as application/x-phototheo that open in it on a double-click.

User level only, after the freedesktop.org specifications: the desktop entry in
$XDG_DATA_HOME/applications, a shared-mime-info package in $XDG_DATA_HOME/mime/packages, the icon
in $XDG_DATA_HOME/icons/hicolor/scalable ($XDG_DATA_HOME is ~/.local/share when unset). The
caches are refreshed with update-mime-database / update-desktop-database when they are installed
(a desktop without them rescans the folders itself); their absence is never an error.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from importlib.resources import files
from pathlib import Path

from core.base import atomic
from core.base.vocab import PROJECT_SUFFIX

MIME_TYPE = "application/x-phototheo"
MIME_ICON = MIME_TYPE.replace("/", "-")  # the icon-naming spec's name of a type's icon
DESKTOP_NAME = "phototheo.desktop"
MIME_PACKAGE = "phototheo.xml"
ICON_APP = Path("icons/hicolor/scalable/apps/phototheo.svg")
ICON_MIME = Path(f"icons/hicolor/scalable/mimetypes/{MIME_ICON}.svg")
TOOL_TIMEOUT = 60  # seconds; a hung cache tool must not hang the command

MIME_XML = f"""<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="{MIME_TYPE}">
    <comment>PhotoTheo project</comment>
    <comment xml:lang="ru">Проект PhotoTheo</comment>
    <sub-class-of type="application/json"/>
    <icon name="{MIME_ICON}"/>
    <glob pattern="*{PROJECT_SUFFIX}"/>
  </mime-type>
</mime-info>
"""

DESKTOP_ENTRY = """[Desktop Entry]
Type=Application
Version=1.4
Name=PhotoTheo
GenericName=Phototheodolite image orientation
GenericName[ru]=Ориентирование фототеодолитных снимков
Comment=Angular exterior orientation of phototheodolite images from control directions
Comment[ru]=Угловые элементы внешнего ориентирования снимков по корректурным направлениям
TryExec={try_exec}
Exec={exec} gui %f
Icon=phototheo
Terminal=false
MimeType={mime};
Categories=Science;Geoscience;
Keywords=photogrammetry;phototheodolite;survey;фотограмметрия;фототеодолит;
X-PhotoTheo-Installed-By=phototheo install-desktop
"""


def data_home() -> Path:
    """$XDG_DATA_HOME when it is an absolute path (the specification ignores a relative one)."""
    value = os.environ.get("XDG_DATA_HOME", "")
    if value and os.path.isabs(value):
        return Path(value)
    return Path.home() / ".local" / "share"


def program_command() -> list[str]:
    """The command that starts this very program, as it was started now."""
    if getattr(sys, "frozen", False):  # the bundle: its executable, wherever it was unpacked
        return [str(Path(sys.executable).resolve())]
    script = Path(sys.executable).parent / "phototheo"  # the console script of this venv
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script.absolute())]
    found = shutil.which("phototheo")
    if found:
        return [str(Path(found).absolute())]
    return [str(Path(sys.executable).absolute()), "-m", "app"]


def quote_exec(arg: str) -> str:
    """One argument of an Exec key: quoted when needed, then escaped as a desktop-file string."""
    if any(c in arg for c in " \t\n\"'\\><~|&;$*?#()`="):
        arg = '"' + "".join("\\" + c if c in '"`$\\' else c for c in arg) + '"'
    return arg.replace("\\", "\\\\").replace("%", "%%")


def _tool(name: str) -> str | None:
    return shutil.which(name)


def _refresh(base: Path, say, mime: bool = True, apps: bool = True) -> None:
    for tool, folder, wanted in (("update-mime-database", base / "mime", mime),
                                 ("update-desktop-database", base / "applications", apps)):
        if not wanted:
            continue
        exe = _tool(tool)
        if exe is None:
            say(f"{tool} not found: skipped (the desktop rescans {folder} itself)")
            continue
        if not folder.is_dir():
            continue
        try:
            out = subprocess.run([exe, str(folder)], capture_output=True, text=True,
                                 timeout=TOOL_TIMEOUT)
        except (OSError, subprocess.TimeoutExpired) as exc:
            say(f"{tool} failed ({exc}); the files are in place")
            continue
        if out.returncode != 0:
            last = (out.stderr.strip().splitlines() or ["?"])[-1]
            say(f"{tool} failed ({last}); the files are in place")


def install(base: Path | None = None, command: list[str] | None = None, say=print) -> list[Path]:
    """Write the desktop entry, the MIME package and the icons; returns the files written."""
    base = base or data_home()
    command = command or program_command()
    exec_line = " ".join(quote_exec(a) for a in command)
    # TryExec: the menu hides the entry once the program is moved or deleted
    try_exec = command[0].replace("\\", "\\\\")
    icon = (files("resources.icons") / "phototheo.svg").read_bytes()
    written = []
    for rel, data in ((Path("applications") / DESKTOP_NAME,
                       DESKTOP_ENTRY.format(exec=exec_line, try_exec=try_exec,
                                            mime=MIME_TYPE).encode("utf-8")),
                      (Path("mime/packages") / MIME_PACKAGE, MIME_XML.encode("utf-8")),
                      (ICON_APP, icon), (ICON_MIME, icon)):
        path = base / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic.write_bytes(path, data)  # never a half-written entry the menu would choke on
        written.append(path)
        say(f"wrote {path}")
    _refresh(base, say)
    say(f"*.phototheo files now open with: {exec_line} gui FILE")
    return written


# What update-mime-database generates in a user's mime folder: it holds only what the
# packages/ there describe, so with no package left these go too.
_MIME_GENERATED = ("aliases", "generic-icons", "globs", "globs2", "icons", "magic", "mime.cache",
                   "subclasses", "treemagic", "types", "version", "XMLnamespaces")


def remove(base: Path | None = None, say=print) -> list[Path]:
    """Undo ``install``: our files, then the caches and folders that only they needed."""
    base = base or data_home()
    removed = []
    for rel in (Path("applications") / DESKTOP_NAME, Path("mime/packages") / MIME_PACKAGE,
                ICON_APP, ICON_MIME):
        path = base / rel
        if path.is_file():
            path.unlink()
            removed.append(path)
            say(f"removed {path}")
    if not removed:
        say(f"nothing of PhotoTheo's was installed under {base}")
    mime, apps = base / "mime", base / "applications"
    other_types = any((mime / "packages").glob("*.xml"))
    other_apps = any(apps.glob("*.desktop"))
    if mime.is_dir() and not other_types:
        for name in _MIME_GENERATED:
            (mime / name).unlink(missing_ok=True)
        shutil.rmtree(mime / "application", ignore_errors=True)
    if apps.is_dir() and not other_apps:
        (apps / "mimeinfo.cache").unlink(missing_ok=True)
    _refresh(base, say, mime=other_types, apps=other_apps)
    for folder in ("mime/packages", "mime", "applications", "icons/hicolor/scalable/apps",
                   "icons/hicolor/scalable/mimetypes", "icons/hicolor/scalable",
                   "icons/hicolor", "icons"):
        try:
            (base / folder).rmdir()  # only when empty: never anything that is not ours
        except OSError:
            pass
    return removed


def add_parser(sub) -> None:
    d = sub.add_parser("install-desktop", help="add PhotoTheo to this Linux user's desktop menu "
                       "and open *.phototheo files with it")
    d.add_argument("--remove", action="store_true", help="take it out again")


def run(args) -> int:
    """The command; 0 done, 2 not a freedesktop.org desktop or a folder that cannot be written."""
    if os.name != "posix" or sys.platform == "darwin":
        print("phototheo: install-desktop is for Linux desktops; on Windows make a shortcut to "
              "phototheo-window.exe and choose it in \"Open with\" for .phototheo files",
              file=sys.stderr)
        return 2
    try:
        if args.remove:
            remove()
        else:
            install()
    except OSError as exc:
        print(f"phototheo: install-desktop: {exc.filename or ''}: {exc.strerror or exc}",
              file=sys.stderr)
        return 2
    return 0
