"""The report is put in place by the one atomic writer: fsynced with its folder, never renamed
over a device, and no scratch file left behind."""

from __future__ import annotations

import os
import stat

import pytest

from core.base import atomic


def test_a_report_is_committed_through_core_atomic(window, tmp_path, monkeypatch):
    synced, folders = [], []
    real_fsync, real_folder = os.fsync, atomic._fsync_folder
    monkeypatch.setattr(atomic.os, "fsync", lambda fd: (synced.append(fd), real_fsync(fd)))
    monkeypatch.setattr(atomic, "_fsync_folder",
                        lambda folder: (folders.append(folder), real_folder(folder)))
    path = tmp_path / "r.html"
    path.write_text("old")
    path.chmod(0o640)
    assert window.reports.export_report(str(path))
    assert path.read_text(encoding="utf-8").startswith("<!DOCTYPE")
    assert synced and folders and folders[-1] == tmp_path.resolve()
    assert stat.S_IMODE(path.stat().st_mode) == 0o640  # the report keeps its permissions
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html"]


@pytest.mark.skipif(not os.path.exists("/dev/null"), reason="needs /dev/null")
def test_a_report_never_replaces_a_device(window, tmp_path, messages):
    link = tmp_path / "r.html"
    link.symlink_to("/dev/null")
    assert not window.reports.export_report(str(link))
    assert messages and messages[-1][0] == "Cannot export the report"
    assert "not a regular file" in messages[-1][1]
    assert link.is_symlink() and stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html"]
    assert not any(p.name.startswith(".null") for p in os.scandir("/dev"))
