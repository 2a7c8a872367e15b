"""Every write is all or nothing: a real full disk, /dev/full, a file-size
limit and a short write leave the previous file whole, name the path and fail loudly."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from core.base import atomic
from core.base.atomic import WriteError
from core.run import io
from tests.synthetic.synth import synthetic_pair

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "resources" / "samples" / "general_pair.csv"
OLD = b"the previous file, whole\n"


def _leftovers(folder: Path) -> list[str]:
    return [p.name for p in folder.iterdir() if p.name.endswith(".tmp")]


def test_write_replaces_keeps_the_mode_and_leaves_no_temporary_file(tmp_path):
    target = tmp_path / "p.phototheo"
    target.write_bytes(OLD)
    os.chmod(target, 0o640)
    atomic.write_text(target, "new ✓")
    assert target.read_text(encoding="utf-8") == "new ✓"
    assert stat.S_IMODE(target.stat().st_mode) == 0o640
    assert _leftovers(tmp_path) == []
    with atomic.open_atomic(tmp_path / "piece.csv") as f:
        f.write("a,")
        f.write(b"b\n")
    assert (tmp_path / "piece.csv").read_bytes() == b"a,b\n"


def test_an_error_inside_open_atomic_keeps_the_old_file(tmp_path):
    target = tmp_path / "p.csv"
    target.write_bytes(OLD)
    with pytest.raises(RuntimeError), atomic.open_atomic(target) as f:
        f.write("half")
        raise RuntimeError("the writer broke down")
    assert target.read_bytes() == OLD and _leftovers(tmp_path) == []


def test_a_short_write_with_no_error_is_a_full_disk(tmp_path, monkeypatch):
    """os.write that writes fewer bytes than asked and then 0 (what QSaveFile ignored)."""
    target = tmp_path / "p.phototheo"
    target.write_bytes(OLD)
    real = os.write
    calls = []

    def short(fd, data):
        calls.append(len(data))
        return real(fd, bytes(data[:10])) if len(calls) == 1 else 0

    monkeypatch.setattr(os, "write", short)
    with pytest.raises(WriteError) as exc:
        atomic.write_bytes(target, b"x" * 1000)
    monkeypatch.undo()
    assert str(target) in str(exc.value) and "no space" in str(exc.value)
    assert "previous file is intact" in str(exc.value)
    assert target.read_bytes() == OLD and _leftovers(tmp_path) == []


def test_a_real_full_disk_keeps_the_previous_project(tiny_disk):
    """A 64 KiB tmpfs: the new project does not fit, the old one stays whole."""
    target = tiny_disk / "p.phototheo"
    small, _ = synthetic_pair(1, n=4)
    io.save_project(small, target)
    before = target.read_bytes()
    big, _ = synthetic_pair(1, n=800)
    with pytest.raises(WriteError) as exc:
        io.save_project(big, target)
    assert "no space left" in str(exc.value) and str(target) in str(exc.value)
    assert target.read_bytes() == before
    assert len(io.read_project(target).stations["L"]) == 4
    assert _leftovers(tiny_disk) == []
    with pytest.raises(WriteError):
        io.write_csv(big, tiny_disk / "p.csv")
    assert not (tiny_disk / "p.csv").exists() and _leftovers(tiny_disk) == []


def test_a_device_is_never_replaced(tmp_path):
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    with pytest.raises(WriteError) as exc:
        atomic.write_bytes("/dev/full", b"data")
    assert "not a regular file" in str(exc.value)
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)


def test_a_symlink_is_written_through(tmp_path):
    real = tmp_path / "real.csv"
    real.write_bytes(OLD)
    link = tmp_path / "link.csv"
    link.symlink_to(real)
    atomic.write_bytes(link, b"new")
    assert link.is_symlink() and real.read_bytes() == b"new"


def _cli(*args, fsize: int | None = None):
    def limit():
        if fsize is not None:
            import resource

            resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))

    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "app", *map(str, args)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=180, preexec_fn=limit)


@pytest.mark.parametrize("option,suffix", [("--report", ".pdf"), ("--report", ".html"),
                                           ("--xlsx", ".xlsx")])
def test_cli_past_a_file_size_limit_fails_and_keeps_the_old_report(tmp_path, option, suffix):
    out = tmp_path / f"r{suffix}"
    out.write_bytes(OLD)
    run = _cli("solve", SAMPLE, option, out, fsize=4096)
    assert run.returncode != 0
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1, run.stderr
    assert str(out) in lines[0] and "file-size limit" in lines[0]
    assert out.read_bytes() == OLD and _leftovers(tmp_path) == []


@pytest.mark.parametrize("option,suffix", [("--report", ".pdf"), ("--report", ".html"),
                                           ("--xlsx", ".xlsx")])
def test_cli_to_dev_full_or_a_full_disk_fails(tiny_disk, tmp_path, option, suffix):
    if os.path.exists("/dev/full"):
        dev = tmp_path / f"full{suffix}"
        dev.symlink_to("/dev/full")  # the suffix is what picks the format
        run = _cli("solve", SAMPLE, option, dev)
        assert run.returncode != 0 and len(run.stderr.strip().splitlines()) == 1, run.stderr
        assert "not a regular file" in run.stderr
    filler = tiny_disk / "filler"
    filler.write_bytes(b"\0" * (56 * 1024))
    out = tiny_disk / f"r{suffix}"
    out.write_bytes(OLD)
    run = _cli("solve", SAMPLE, option, out)
    assert run.returncode != 0 and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert "no space left" in run.stderr and str(out) in run.stderr
    assert out.read_bytes() == OLD and _leftovers(tiny_disk) == []


def test_gsi_output_on_a_full_disk_and_a_fifo_as_input(tiny_disk, tmp_path, capsys):
    """``phototheo gsi -o`` writes through the atomic writer; a FIFO is refused, not waited on."""
    from app.cli import main

    gsi = tmp_path / "set.gsi"
    gsi.write_bytes(b"*110001+000000000000000L 21.022+0000000000000000 22.022+0000000010000000\n"
                    b"*110002+000000000000000R 21.022+0000000010000000 22.022+0000000010000000\n")
    assert main(["gsi", str(gsi), "--station", "L", "-o", str(tmp_path / "ok.csv")]) == 0, \
        capsys.readouterr().err
    capsys.readouterr()
    (tiny_disk / "filler").write_bytes(b"\0" * (64 * 1024))
    out = tiny_disk / "l.csv"
    assert main(["gsi", str(gsi), "--station", "L", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(out) in err and "no space left" in err
    assert not out.exists() and _leftovers(tiny_disk) == []
    fifo = tmp_path / "pipe.gsi"
    os.mkfifo(fifo)
    assert main(["gsi", str(fifo), "--station", "L"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a regular file" in err
