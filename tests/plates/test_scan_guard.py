"""A scan memory-mapped in place that another program truncates: reading it must raise a
ScanError, not kill the process with SIGBUS (run in a child process, so a crash is a failure)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

CHILD = textwrap.dedent("""
    import os, sys
    import numpy as np, tifffile
    from app.scan import pyramid as pyr
    from app.scan.reader import ScanError
    path, cache = sys.argv[1], sys.argv[2]
    a = np.arange(900 * 1200, dtype=np.uint32).astype(np.uint8).reshape(900, 1200)
    tifffile.imwrite(path, a)  # uncompressed: level 0 is the file itself, mapped
    p = pyr.build(path, cache)
    assert type(p.levels[0]).__name__ == "GuardedSource"
    assert np.array_equal(p.tile(0, 4, 3), a[768:900, 1024:1200])
    with open(path, "r+b") as f:  # a scanner or an editor saving over it in place
        f.truncate(4096)
    try:
        p.tile(0, 4, 3)
    except ScanError as exc:
        print(exc.kind)
    try:
        np.asarray(p.levels[0])
    except ScanError as exc:
        print(exc.kind)
    print(p.tile(2, 0, 0).shape)  # the cached levels are ours and stay readable
    # truncated while its pyramid is first built (the build reads level 0 band by band)
    path2 = path + ".2.tif"
    tifffile.imwrite(path2, a)
    real = pyr.downsample
    def truncating(fine, *args, **kw):
        if type(fine).__name__ == "GuardedSource":
            os.truncate(path2, 4096)  # another program saves over the scan meanwhile
        return real(fine, *args, **kw)
    pyr.downsample = truncating
    try:
        pyr.build(path2, cache)
    except ScanError as exc:
        print(exc.kind)
    pyr.downsample = real
    # and its quick preview, read straight from the mapped file
    from app.scan.reader import open_scan
    path3 = path + ".3.tif"
    tifffile.imwrite(path3, a)
    source = open_scan(path3)
    os.truncate(path3, 4096)
    try:
        source.preview()
    except ScanError as exc:
        print(exc.kind)
""")


def test_a_truncated_mapped_scan_raises_instead_of_crashing(tmp_path):
    out = subprocess.run([sys.executable, "-c", CHILD, str(tmp_path / "s.tif"),
                          str(tmp_path / "cache")], cwd=ROOT, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, (out.returncode, out.stderr[-2000:])  # -7 would be SIGBUS
    assert out.stdout.split("\n")[:5] == ["changed", "changed", "(225, 256)", "changed",
                                           "truncated"]
