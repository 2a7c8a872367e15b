"""Fiducial marks found on synthetic 15-Mpx scans (§12) against their sub-pixel truth, and two
plain estimators in the same run: a thresholded centroid and the correlation peak (with and
without a parabola through it), each started from the same coarse position.

    PYTHONPATH=. python benchmarks/bench_fiducials.py [--seeds 3] [--mpx 15]

Plates: 186 × 136 mm, eight marks (corners and side middles), turned up to 2.5°, shifted by
hundreds of px, the film shrunk by −300/+200 ppm and sheared; every shape in both polarities.
"clean": blur 0.8 px, 16-bit TIFF. "noisy": blur 1.5 px, noise σ 4, film grain 4 %, a scratch,
structure beside every mark, JPEG quality 85, two marks covered. Time: the file's decode against
the search (untold shape) on the decoded array.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import tifffile
from PIL import Image
from scipy import ndimage

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from core.photo.interior import Fiducial  # noqa: E402
from core.photo.marks.find import find_marks  # noqa: E402
from core.photo.marks.locate import grey_window  # noqa: E402
from core.photo.marks.shapes import WIDTH_RATIO, template  # noqa: E402
from tests.synthetic.marks_synth import SCAN_MM, as_uint8, as_uint16, render  # noqa: E402


def centroid(image, u, v, half):
    """The thresholded centroid of the window around (u, v): the older 'Centre on the mark'."""
    r = int(1.3 * half) + 3
    win = grey_window(image, int(u) - r, int(v) - r, int(u) + r + 1, int(v) + r + 1)
    d = win - np.median(win)
    w = d if d.max() >= -d.min() else -d
    w = np.clip(w - 0.5 * w.max(), 0, None)
    ys, xs = np.mgrid[0:win.shape[0], 0:win.shape[1]]
    return int(u) - r + (w * xs).sum() / w.sum(), int(v) - r + (w * ys).sum() / w.sum()


def correlation_peak(image, u, v, kind, half, parabola):
    """The full-scale correlation peak of the mark's template near (u, v), optionally refined by
    a parabola through the peak and its neighbours (per axis)."""
    t = -template(kind, half, max(2.0, WIDTH_RATIO * 2 * half))
    m = t.shape[0]
    r = m // 2 + 6
    win = grey_window(image, int(u) - r, int(v) - r, int(u) + r + 1, int(v) + r + 1)
    num = ndimage.correlate(win - win.mean(), t, mode="nearest")
    s = np.abs(num[m // 2:-(m // 2), m // 2:-(m // 2)])
    iy, ix = np.unravel_index(int(np.argmax(s)), s.shape)
    du = dv = 0.0
    if parabola and 0 < ix < s.shape[1] - 1 and 0 < iy < s.shape[0] - 1:
        a, b, c = s[iy, ix - 1], s[iy, ix], s[iy, ix + 1]
        du = 0.5 * (a - c) / (a - 2 * b + c)
        a, b, c = s[iy - 1, ix], s[iy, ix], s[iy + 1, ix]
        dv = 0.5 * (a - c) / (a - 2 * b + c)
    off = int(u) - r + m // 2, int(v) - r + m // 2
    return off[0] + ix + du, off[1] + iy + dv


def decode(path):
    c = time.process_time()
    if path.suffix == ".tif":
        a = tifffile.imread(path)
    else:
        with Image.open(path) as img:
            a = np.asarray(img)
    return a, time.process_time() - c


def run(seed, kind, dark, noisy, pitch, folder):
    kw = dict(kind=kind, pitch=pitch, half_mm=0.8, dark=dark, turn_deg=2.5 * (-1) ** seed,
              shift=(100.0 * (-1) ** seed, -60.0), scale_ppm=(-300.0, 200.0))
    if noisy:
        kw.update(blur=1.5, noise=4.0, grain=0.04, scratch=True, covered=("F2", "F7"))
    else:
        kw.update(blur=0.8, structure=False)
    plate = render(seed, **kw)
    path = folder / (f"p{seed}.jpg" if noisy else f"p{seed}.tif")
    if noisy:
        Image.fromarray(as_uint8(plate.image)).save(path, quality=85)
    else:
        tifffile.imwrite(path, as_uint16(plate.image))
    image, t_decode = decode(path)
    lay = [Fiducial(n, x, z) for n, (x, z) in plate.layout.items()]
    t, c = time.perf_counter(), time.process_time()
    res = find_marks(image, lay, pitch)
    t_find, c_find = time.perf_counter() - t, time.process_time() - c
    half = 0.8 / pitch
    rows = {"ours": [], "centroid": [], "peak": [], "peak+parabola": [], "ratio": []}
    bad = []
    for m in res.marks:
        tu, tv = plate.truth[m.name]
        if m.name in plate.covered:
            if m.found:
                bad.append(f"{m.name} covered but found")
            continue
        if not m.found:
            bad.append(f"{m.name} {m.status}: {m.message}")
            continue
        rows["ours"].append(math.hypot(m.u - tu, m.v - tv))
        rows["ratio"] += [(m.u - tu) / m.sigma_u, (m.v - tv) / m.sigma_v]
        if kind == "corner":
            continue  # neither a centroid nor a symmetric peak is a corner's vertex
        su, sv = round(m.u) + 2, round(m.v) - 1  # the same coarse start for the others
        cu, cv = centroid(image, su, sv, half)
        rows["centroid"].append(math.hypot(cu - tu, cv - tv))
        for name, par in (("peak", False), ("peak+parabola", True)):
            pu, pv = correlation_peak(image, su, sv, kind, half, par)
            rows[name].append(math.hypot(pu - tu, pv - tv))
    return rows, bad, t_decode, (t_find, c_find), len(lay), image.shape


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--mpx", type=float, default=15.0)
    args = ap.parse_args()
    pitch = math.sqrt(SCAN_MM[0] * SCAN_MM[1] / (args.mpx * 1e6))
    with tempfile.TemporaryDirectory() as tmp:
        for noisy in (False, True):
            agg = {"ours": [], "centroid": [], "peak": [], "peak+parabola": [], "ratio": []}
            times, problems, per_kind = [], [], {}
            for kind in ("cross", "dot", "ring", "corner"):
                for seed in range(args.seeds):
                    rows, bad, td, tf, n, shape = run(seed, kind, seed % 2 == 0, noisy, pitch,
                                                      Path(tmp))
                    for k, v in rows.items():
                        agg[k] += v
                    e, c = per_kind.setdefault(kind, ([], []))
                    e += rows["ours"]
                    c.append(tf[1])
                    times.append((td, tf, n, kind, seed))
                    problems += [f"{kind} seed {seed}: {b}" for b in bad]
            label = "noisy (JPEG)" if noisy else "clean (16-bit TIFF)"
            print(f"{label}, {shape[1]}x{shape[0]} px, pitch {pitch * 1000:.1f} µm")
            ratio_rms = math.sqrt(float(np.mean(np.square(agg.pop("ratio")))))
            for k, v in agg.items():
                e = np.array(v)
                print(f"  {k:<14} RMS {math.sqrt((e ** 2).mean()):.3f} px, max {e.max():.3f} px,"
                      f" n {len(e)}" + ("" if k == "ours" else " (no corners)"))
            print(f"  reported σ: RMS of error / σ {ratio_rms:.2f} (1 when σ is the error's size)")
            td = np.array([t[0] for t in times])
            wall = np.array([t[1][0] for t in times])
            cpu = np.array([t[1][1] for t in times])
            budget = 2 * td + 0.4 * np.array([t[2] for t in times])
            print(f"  CPU: decode {np.median(td):.2f} s, find {np.median(cpu):.2f} s (max "
                  f"{cpu.max():.2f}; wall {np.median(wall):.2f} s at this load), budget "
                  f"2×decode + 0.4 s/mark = {np.median(budget):.2f} s")
            # every plate against its own budget: the worst plate decides, not the median
            ratio = cpu / budget
            w = int(np.argmax(ratio))
            print(f"  worst plate: {times[w][3]} seed {times[w][4]}, find {cpu[w]:.2f} s of its "
                  f"budget {budget[w]:.2f} s ({ratio[w]:.0%}); plates over budget: "
                  f"{int((ratio > 1).sum())} of {len(ratio)}")
            for kind, (e, n) in per_kind.items():
                print(f"    {kind:<7} RMS {math.sqrt(np.mean(np.square(e))):.3f} px, "
                      f"max {max(e):.3f} px, CPU {np.median(n):.2f} s")
            for p in problems:
                print("  !", p)


if __name__ == "__main__":
    main()
