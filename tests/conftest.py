"""Headless Qt for every test: without a display Qt aborts unless the offscreen platform is set."""

import atexit
import os
import shutil
import tempfile

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ.setdefault("MPLBACKEND", "Agg")

# A home of the run's own, as on a fresh machine: Qt's test mode still writes under $HOME
# (~/.qttest, the scan caches of every run: gigabytes after a few weeks), and a cache left by
# an earlier run hides what a first run does (CI's is always first).
_HOME = tempfile.mkdtemp(prefix="phototheo-tests-home-")
os.environ["HOME"] = _HOME
for _name in ("XDG_CONFIG_HOME", "XDG_CACHE_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME"):
    os.environ.pop(_name, None)
atexit.register(shutil.rmtree, _HOME, ignore_errors=True)


import subprocess  # noqa: E402

import pytest  # noqa: E402


@pytest.fixture
def small_disk(tmp_path):
    """``small_disk(size)``: a real file system of that size ("64k", "2m"), to fill up, a tmpfs
    mounted for the test (needs root) and unmounted after it (-l: even with a file open)."""
    mounted = []

    def mount(size: str):
        folder = tmp_path / f"disk{len(mounted)}"
        folder.mkdir()
        done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs",
                               str(folder)], capture_output=True)
        if done.returncode != 0:
            reason = done.stderr.decode(errors="replace").strip()
            pytest.skip(f"cannot mount a tmpfs here: {reason}")
        mounted.append(folder)
        return folder

    yield mount
    for folder in mounted:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


@pytest.fixture
def tiny_disk(small_disk):
    """A real file system of 64 KiB, to fill up (see small_disk)."""
    return small_disk("64k")

