"""`phototheo surface` on a pair of big scans: does it work, in what time and peak memory?

    python benchmarks/bench_surface_big.py [--scale 24] [--cell 10] [--keep FOLDER]

The hillside of ``tests/surface_scene.py`` (480 × 348 px plates of 0.075 mm) is rendered, then
each plate is upsampled ``--scale`` times (cubic) into an 8-bit TIFF: at 24, 11 520 × 8 352 px,
96 Mpx a plate, pixels of 3.1 µm; the book's clicks, principal point and pitch are carried over
as in ``tests/plates/test_surface.py``. The command line then runs as a person runs it, in a
child: wall and CPU time and the child's own peak resident set (VmHWM), against the size of
one plate as a float64 array (what a whole copy would cost), and the DEM's errors against the
true surface next to those of the 480 × 348 pair itself.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench_read import CHILD_RUN  # noqa: E402 — the child that says its own peak memory

from tests.surface_scene import book, nmad, rendered, seen_by_both, true_height  # noqa: E402


def _write_big(sc, k: int, folder: Path) -> Path:
    import cv2
    import tifffile

    from core.run import io

    fb = book(sc)
    for st in ("L", "R"):
        setup = fb.plates[st]
        setup.pixel_mm = sc.pitch_mm / k
        setup.principal_px = ((sc.u0 + 0.5) * k - 0.5, (sc.v0 + 0.5) * k - 0.5)
        t = fb.stations[st]
        for i in range(len(t)):
            for c in ("u", "v"):
                t.at[i, c] = f"{(float(t[c].iat[i]) + 0.5) * k - 0.5:.3f}"
        big = cv2.resize(sc.images[st].astype(np.float32), None, fx=k, fy=k,
                         interpolation=cv2.INTER_CUBIC)
        tifffile.imwrite(folder / f"big_{st}.tif", np.clip(np.round(big), 0, 255)
                         .astype(np.uint8), compression="lzw", rowsperstrip=64)
        del big
        setup.scan = f"big_{st}.tif"
    path = folder / "big.csv"
    io.write_csv(fb, path)
    return path


def _dem_errors(sc, dem_path: Path) -> tuple[float, float, float]:
    """NMAD, median error (m) and the share of the seen cells with a height."""
    import tifffile

    with tifffile.TiffFile(dem_path) as tif:
        band = tif.pages[0].asarray()
        height = band[0] if band.ndim == 3 else band
        geo = tif.geotiff_metadata
    sx, sy = geo["ModelPixelScale"][:2]
    e0, n0 = geo["ModelTiepoint"][3], geo["ModelTiepoint"][4]
    rows, cols = height.shape
    ce, cn = np.meshgrid(e0 + (np.arange(cols) + 0.5) * sx, n0 - (np.arange(rows) + 0.5) * sy)
    height = np.where(height == -9999, np.nan, height)
    seen = seen_by_both(sc, ce, cn)
    ok = seen & np.isfinite(height)
    err = height[ok] - true_height(sc, ce[ok], cn[ok])
    return nmad(err), float(np.median(err)), float(ok.sum() / max(1, seen.sum()))


def _run(book_path: Path, cell: float, out: Path) -> tuple[float, float, float, dict]:
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", CHILD_RUN, "surface", str(book_path), "--cell",
                           str(cell), "-o", str(out), "--json"], capture_output=True,
                          text=True, cwd=ROOT)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"surface failed ({done.returncode}): {done.stderr.strip()}")
    kb = int([ln for ln in done.stderr.splitlines() if ln.startswith("VmHWM")][0].split()[1])
    import resource

    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, usage.ru_utime + usage.ru_stime, kb / 1024, json.loads(done.stdout)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scale", type=int, default=24)
    ap.add_argument("--cell", type=float, default=10.0)
    ap.add_argument("--keep", type=Path, help="leave the big scans in this folder")
    args = ap.parse_args()
    sc = rendered()
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.keep or Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        from tests.synthetic.synth_match import write_scene

        small = write_scene(sc, book(sc), folder, "small")
        t0 = time.perf_counter()
        big = _write_big(sc, args.scale, folder)
        h, w = sc.images["L"].shape[:2]
        mpx = h * w * args.scale ** 2 / 1e6
        print(f"plates of {w * args.scale} x {h * args.scale} px ({mpx:.0f} Mpx), made in "
              f"{time.perf_counter() - t0:.0f} s; one as float64: {mpx * 8:.0f} MB")
        cpu0 = 0.0
        for name, path in (("480 x 348 pair", small), (f"{mpx:.0f}-Mpx pair", big)):
            wall, cpu, peak, doc = _run(path, args.cell, folder / f"{path.stem}.tif")
            cpu, cpu0 = cpu - cpu0, cpu
            n, bias, share = _dem_errors(sc, folder / f"{path.stem}.tif")
            s = doc["surface"]
            print(f"  {name:16s} {wall:6.1f} s wall, {cpu:6.1f} s CPU, peak RSS {peak:6.0f} MB; "
                  f"{s['points']} points, {s['cells']} cells of {args.cell:g} m; NMAD "
                  f"{n:.3f} m, median {bias:+.3f} m, {share:.0%} of the seen cells")


if __name__ == "__main__":
    main()
