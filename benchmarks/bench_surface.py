"""The surface of the object (§15) on a 4-Mpx pair: time, peak memory and accuracy against the
plain OpenCV pipeline run in the same process.

    python benchmarks/bench_surface.py [--seed 5] [--cell 5] [--width 2400 --height 1740]

The hillside of ``tests/surface_scene.py`` (tests.synthetic.synth_match: 1 to 3 km, base 250 m,
f 190 mm, 0.075 mm pixels, blur 0.7 px, noise 1.5 grey values on a texture of σ 30) is rendered
through both cameras (not timed) and oriented from 12 control points (λ, β ± 2″, clicks
± 0.1 px). Then, each timed with its peak memory (resident set, sampled every 5 ms, above what
the process held before it):

* ``core.surface.surface``: epipolar resampling, StereoSGBM coarse to fine in strips, the
  row refinement, §10's intersection of every match with its σ, the plane fit of every cell;
* the textbook pipeline on the same orientation: ``cv2.stereoRectify`` of the two cameras,
  ``initUndistortRectifyMap`` + ``remap`` of both whole plates, one StereoSGBM pass over the
  whole range of disparities (3-way mode: the 8-direction mode's cost volume for this range is
  ~10 GB), ``reprojectImageTo3D``, the points into E, N, H (with c(D), so both are on one
  datum) and the plain mean of each cell.

Both DEMs are compared with the true surface in the cells both plates really see.
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from core.surface import surface  # noqa: E402
from tests.surface_scene import book, nmad, scene, seen_by_both, true_height  # noqa: E402

PAGE = os.sysconf("SC_PAGE_SIZE")


def _trim() -> None:
    """Give the freed heap back to the system, so that each run's peak starts from the floor
    (glibc keeps freed memory otherwise, and the second run would reuse the first's)."""
    import ctypes

    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except OSError:
        pass


def _rss() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


class Peak:
    """The largest resident set above the start while the block runs (sampled every 5 ms)."""

    def __enter__(self):
        import gc

        gc.collect()
        _trim()
        self.base = self.peak = _rss()
        self.run = True
        self.t = threading.Thread(target=self._poll, daemon=True)
        self.t.start()
        self.t0 = time.perf_counter()
        return self

    def _poll(self):
        while self.run:
            self.peak = max(self.peak, _rss())
            time.sleep(0.005)

    def __exit__(self, *exc):
        self.seconds = time.perf_counter() - self.t0
        self.run = False
        self.t.join()
        self.peak = max(self.peak, _rss())
        self.mb = (self.peak - self.base) / 2 ** 20


def plain_opencv(fb, images, cell):
    """The textbook pipeline (see the module's text): E, N, H of each cell's plain mean."""
    import cv2

    from core.surface import _setup

    views, st, depths, _ = _setup(fb, images, "")
    h, w = images["L"].shape
    to_cv = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
    ks, rs = [], []
    for v in views:
        hm = v.interior.H / v.interior.H[2, 2]  # pitch: x = (u − u0)·p, z = (v0 − v)·p
        p, u0, v0 = hm[0, 0], -hm[0, 2] / hm[0, 0], hm[1, 2] / -hm[1, 1]
        ks.append(np.array([[v.f / p, 0, u0], [0, v.f / p, v0], [0, 0, 1.0]]))
        rs.append(to_cv @ v.m)
    r = rs[1] @ rs[0].T
    t = rs[1] @ (views[0].station - views[1].station)
    zero = np.zeros(5)
    r1, r2, p1, p2, q, _, _ = cv2.stereoRectify(ks[0], zero, ks[1], zero, (w, h), r, t,
                                                alpha=0)
    grey = [np.clip(np.round(images[s]), 0, 255).astype(np.uint8) for s in "LR"]
    rect = []
    for k, rr, pp, img in ((ks[0], r1, p1, grey[0]), (ks[1], r2, p2, grey[1])):
        mx, my = cv2.initUndistortRectifyMap(k, zero, rr, pp, (w, h), cv2.CV_32FC1)
        rect.append(cv2.remap(img, mx, my, cv2.INTER_LINEAR))
    fpx, base = p1[0, 0], float(np.linalg.norm(views[1].station - views[0].station))
    dmin = int(fpx * base / (depths[1])) // 16 * 16
    num = ((int(fpx * base / depths[0]) - dmin) // 16 + 1) * 16
    sgbm = cv2.StereoSGBM_create(minDisparity=dmin, numDisparities=num, blockSize=5,
                                 P1=200, P2=800, disp12MaxDiff=1, uniquenessRatio=10,
                                 speckleWindowSize=100, speckleRange=2,
                                 mode=cv2.STEREO_SGBM_MODE_SGBM_3WAY)
    disp = sgbm.compute(rect[0], rect[1]).astype(np.float32) / 16.0
    xyz = cv2.reprojectImageTo3D(disp, q)
    ok = disp > dmin
    cam = xyz[ok].astype(np.float64) @ r1  # rectified left camera → left camera
    enh = views[0].station + cam @ rs[0]
    enh[:, 2] += st.c(np.hypot(*(enh - st.L)[:, :2].T))
    e0, n0 = np.floor(enh[:, 0].min() / cell) * cell, np.ceil(enh[:, 1].max() / cell) * cell
    j = ((enh[:, 0] - e0) // cell).astype(int)
    i = ((n0 - enh[:, 1]) // cell).astype(int)
    rows, cols = i.max() + 1, j.max() + 1
    flat = i * cols + j
    s = np.bincount(flat, enh[:, 2], rows * cols)
    c = np.bincount(flat, None, rows * cols)
    with np.errstate(invalid="ignore"):
        dem = (s / c).reshape(rows, cols)
    ce, cn = np.meshgrid(e0 + (np.arange(cols) + 0.5) * cell, n0 - (np.arange(rows) + 0.5) * cell)
    return dem, ce, cn, int(ok.sum())


def _accuracy(sc, dem, ce, cn):
    both = seen_by_both(sc, ce, cn)
    ok = both & np.isfinite(dem)
    err = dem[ok] - true_height(sc, ce[ok], cn[ok])
    return nmad(err), float(np.median(err)), ok.sum() / max(both.sum(), 1), err


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--cell", type=float, default=5.0)
    ap.add_argument("--width", type=int, default=2400)
    ap.add_argument("--height", type=int, default=1740)
    ap.add_argument("--cache", metavar="FILE", help="keep the rendered scene here (pickle) and "
                    "use it when it is there")
    a = ap.parse_args()
    t0 = time.perf_counter()
    if a.cache and Path(a.cache).exists():
        import pickle

        sc = pickle.loads(Path(a.cache).read_bytes())
    else:
        sc = scene(a.width, a.height, a.seed)
        if a.cache:
            import pickle

            Path(a.cache).write_bytes(pickle.dumps(sc))
    fb = book(sc)
    print(f"pair {a.width} x {a.height} px ({a.width * a.height / 1e6:.1f} Mpx), seed {a.seed}, "
          f"rendered in {time.perf_counter() - t0:.0f} s (not timed below)")
    images = {s: np.clip(np.round(img), 0, 255).astype(np.uint8) for s, img in sc.images.items()}
    with Peak() as plain:
        dem, ce, cn, n_plain = plain_opencv(fb, images, a.cell)
    with Peak() as ours:
        res = surface(fb, images, a.cell)
    e1, e2 = res.grid.centres()
    acc_ours = _accuracy(sc, res.dem.height, e1, e2)
    acc_plain = _accuracy(sc, dem, ce, cn)
    ok = seen_by_both(sc, e1, e2) & np.isfinite(res.dem.height)
    ratio = acc_ours[0] / float(np.median(res.dem.sigma[ok]))
    print(f"{'':28}{'time s':>8}{'peak MB':>9}{'points':>10}{'NMAD m':>8}{'bias m':>8}"
          f"{'cells':>7}")
    for name, pk, n, acc in (("phototheo surface", ours, len(res.enh), acc_ours),
                             ("plain OpenCV pipeline", plain, n_plain, acc_plain)):
        print(f"  {name:26}{pk.seconds:8.1f}{pk.mb:9.0f}{n:10d}{acc[0]:8.3f}{acc[1]:8.3f}"
              f"{acc[2]:7.1%}")
    print(f"  ratio time {plain.seconds / ours.seconds:.2f}x, memory {plain.mb / ours.mb:.2f}x "
          f"(plain / ours)")
    print(f"  ours: sigma_d {res.sigma_d_px:.3f} px, level {res.level}, median sigma_H "
          f"{np.median(res.dem.sigma[ok]):.3f} m, NMAD / median sigma_H {ratio:.2f}, "
          f"coverage (its own measure) {res.coverage:.1%}")
    err = acc_ours[3]
    print(f"  ours: |error| > 1 m in {np.mean(np.abs(err) > 1):.1%} of the cells, "
          f"95th percentile {np.percentile(np.abs(err), 95):.2f} m")


if __name__ == "__main__":
    main()
