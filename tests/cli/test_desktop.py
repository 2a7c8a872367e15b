"""phototheo install-desktop / --remove, and phototheo --version --verbose."""

from __future__ import annotations

import configparser
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from app import desktop
from app.cli import main

ROOT = Path(__file__).resolve().parents[2]


def _files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if not p.is_dir())


@pytest.fixture
def xdg(tmp_path, monkeypatch):
    data = tmp_path / "data home"
    monkeypatch.setenv("XDG_DATA_HOME", str(data))
    return data


def _entry(data: Path) -> configparser.SectionProxy:
    parser = configparser.ConfigParser(interpolation=None, strict=True)
    parser.optionxform = str  # keys are case-sensitive in a desktop entry
    parser.read(data / "applications" / "phototheo.desktop", encoding="utf-8")
    return parser["Desktop Entry"]


def test_install_writes_entry_type_and_icons_and_remove_leaves_nothing(xdg, capsys):
    assert main(["install-desktop"]) == 0
    entry = _entry(xdg)
    assert entry["Type"] == "Application" and entry["Name"] == "PhotoTheo"
    assert entry["MimeType"] == "application/x-phototheo;"
    assert entry["Exec"].endswith(" gui %f") and entry["Icon"] == "phototheo"
    assert entry["Terminal"] == "false"
    mime = ET.parse(xdg / "mime" / "packages" / "phototheo.xml").getroot()
    ns = "{http://www.freedesktop.org/standards/shared-mime-info}"
    kind = mime.find(f"{ns}mime-type")
    assert kind.get("type") == "application/x-phototheo"
    assert kind.find(f"{ns}glob").get("pattern") == "*.phototheo"
    for icon in ("icons/hicolor/scalable/apps/phototheo.svg",
                 "icons/hicolor/scalable/mimetypes/application-x-phototheo.svg"):
        assert (xdg / icon).read_bytes().lstrip().startswith(b"<")
    validate = desktop._tool("desktop-file-validate")
    if validate:  # desktop-file-utils, when installed, finds the entry valid
        out = subprocess.run([validate, str(xdg / "applications" / "phototheo.desktop")],
                             capture_output=True, text=True)
        assert out.returncode == 0 and not out.stdout.strip(), out.stdout
    if desktop._tool("update-mime-database"):  # the database now knows the suffix
        assert "*.phototheo" in (xdg / "mime" / "globs2").read_text(encoding="utf-8")
    out = capsys.readouterr().out
    assert str(xdg / "applications" / "phototheo.desktop") in out

    assert main(["install-desktop", "--remove"]) == 0
    assert _files(xdg) == []
    assert main(["install-desktop", "--remove"]) == 0  # twice is harmless
    assert "nothing of PhotoTheo's" in capsys.readouterr().out


def test_remove_keeps_what_is_not_ours(xdg):
    other = xdg / "applications" / "other.desktop"
    other.parent.mkdir(parents=True)
    other.write_text("[Desktop Entry]\nType=Application\nName=Other\nExec=other\n")
    theirs = xdg / "mime" / "packages" / "other.xml"
    theirs.parent.mkdir(parents=True)
    theirs.write_text('<?xml version="1.0"?><mime-info xmlns="http://www.freedesktop.org/'
                      'standards/shared-mime-info"><mime-type type="application/x-other">'
                      '<glob pattern="*.other"/></mime-type></mime-info>')
    desktop.install(xdg, ["/opt/p/phototheo"], say=lambda _t: None)
    desktop.remove(xdg, say=lambda _t: None)
    assert other.is_file() and theirs.is_file()
    left = {p.relative_to(xdg).as_posix() for p in _files(xdg)}
    assert not any("phototheo" in p for p in left), left
    if desktop._tool("update-mime-database"):
        globs = (xdg / "mime" / "globs2").read_text(encoding="utf-8")
        assert "*.other" in globs and "phototheo" not in globs


def test_missing_cache_tools_are_not_an_error(xdg, monkeypatch):
    monkeypatch.setattr(desktop, "_tool", lambda name: None)
    said = []
    written = desktop.install(xdg, ["/opt/p/phototheo"], say=said.append)
    assert len(written) == 4 and all(p.is_file() for p in written)
    assert any("update-mime-database not found" in s for s in said)
    desktop.remove(xdg, say=said.append)
    assert _files(xdg) == []


def test_exec_line_quotes_spaces_cyrillic_and_specials(xdg):
    command = ["/home/ivan/Мои программы/photo theo/phototheo"]
    desktop.install(xdg, command, say=lambda _t: None)
    assert _entry(xdg)["Exec"] == '"/home/ivan/Мои программы/photo theo/phototheo" gui %f'
    assert _entry(xdg)["TryExec"] == command[0]
    assert desktop.quote_exec("/opt/phototheo") == "/opt/phototheo"
    # $ and " are escaped inside the quotes, then every backslash and % once more for the file
    assert desktop.quote_exec('/a$b/"c"/100%') == '"/a\\\\$b/\\\\"c\\\\"/100%%"'


def test_exec_command_of_bundle_and_of_installed_program(monkeypatch, tmp_path):
    exe = tmp_path / "Программа с пробелом" / "phototheo"
    monkeypatch.setattr(sys, "frozen", True, raising=False)
    monkeypatch.setattr(sys, "executable", str(exe))
    assert desktop.program_command() == [str(exe.resolve())]
    monkeypatch.delattr(sys, "frozen")
    venv_bin = tmp_path / "venv" / "bin"
    venv_bin.mkdir(parents=True)
    script = venv_bin / "phototheo"
    script.write_text("#!/bin/sh\n")
    script.chmod(0o755)
    monkeypatch.setattr(sys, "executable", str(venv_bin / "python"))
    assert desktop.program_command() == [str(script)]


def test_relative_xdg_data_home_is_ignored(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_DATA_HOME", "relative/data")
    monkeypatch.setenv("HOME", str(tmp_path))
    assert desktop.data_home() == tmp_path / ".local" / "share"


def test_version_and_verbose_version(capsys):
    import matplotlib
    import numpy
    import pandas
    import PySide6
    from PySide6.QtCore import qVersion

    from core import __version__

    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"phototheo {__version__}"
    assert main(["--version", "--verbose"]) == 0
    text = capsys.readouterr().out
    rows = {}
    for line in text.splitlines()[1:]:
        if line.startswith("  "):
            name, _sep, value = line.strip().partition("  ")
            rows[name] = value.strip()
    assert text.splitlines()[0] == f"phototheo {__version__} (installed)"
    assert rows["Qt"] == qVersion() and rows["PySide6"] == PySide6.__version__
    assert rows["numpy"] == numpy.__version__ and rows["pandas"] == pandas.__version__
    assert rows["matplotlib"] == matplotlib.__version__
    assert rows["Python"].startswith(".".join(map(str, sys.version_info[:3])))
    assert "scipy" in rows
    for key in ("settings", "recovery", "scan cache", "program"):
        assert rows[key], key
    assert "PhotoTheo" in rows["settings"] and rows["scan cache"].endswith("scans")


def test_verbose_version_without_home_says_where_the_data_goes(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("HOME", "XDG_CONFIG_HOME",
                                                           "XDG_DATA_HOME", "XDG_CACHE_HOME")}
    env["PYTHONPATH"] = str(ROOT)
    out = subprocess.run([sys.executable, "-m", "app", "--version", "--verbose"], env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    note = next(line for line in out.stdout.splitlines() if line.strip().startswith("note"))
    home = note.rsplit(" under ", 1)[1].strip()
    assert "HOME is not set" in note and os.path.isdir(home)
    recovery = next(line for line in out.stdout.splitlines() if "recovery" in line)
    assert recovery.split()[-1].startswith(home.rstrip("/") + "/")


def test_ensure_home_without_home_uses_the_account_or_a_private_temp_folder(monkeypatch,
                                                                           tmp_path):
    import pwd
    import tempfile

    from app import paths

    monkeypatch.setattr(paths, "_note", [None])
    monkeypatch.setattr(paths, "_chosen", [None])
    home = tmp_path / "ivan"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    assert paths.ensure_home() is None and paths.chosen_home() is None  # a usable HOME stays

    account = tmp_path / "account home"
    account.mkdir()
    monkeypatch.delenv("HOME")
    monkeypatch.setattr(pwd, "getpwuid", lambda uid: type("P", (), {"pw_dir": str(account)}))
    note = paths.ensure_home()
    assert os.environ["HOME"] == str(account) == paths.chosen_home()
    assert "HOME is not set" in note and str(account) in note and paths.home_note() == note

    monkeypatch.setenv("HOME", str(tmp_path / "gone"))
    monkeypatch.setattr(pwd, "getpwuid", lambda uid: type("P", (), {"pw_dir": "/nonexistent"}))
    monkeypatch.setattr(tempfile, "gettempdir", lambda: str(tmp_path))
    note = paths.ensure_home()
    chosen = tmp_path / f"phototheo-{os.getuid()}"
    assert os.environ["HOME"] == str(chosen) and chosen.is_dir()
    assert (chosen.stat().st_mode & 0o777) == 0o700
    assert "is not a writable folder" in note and str(chosen) in note
    # a symlink planted under that name is never followed
    monkeypatch.setenv("HOME", "")
    chosen.rmdir()
    chosen.symlink_to(tmp_path / "ivan")
    paths.ensure_home()
    assert os.environ["HOME"] not in (str(chosen), str(tmp_path / "ivan"))
    assert Path(os.environ["HOME"]).name.startswith("phototheo-")
