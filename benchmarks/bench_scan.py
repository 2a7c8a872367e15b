"""Opening a 200-Mpx scan: first picture, the full pyramid against one Pillow decode of the same
file in this process, reopening from the cache, repaint while panning and zooming at 1920×1080,
and peak memory against a band (512 rows of level 0) and the decoded image.

    QT_QPA_PLATFORM=offscreen PYTHONPATH=. python benchmarks/bench_scan.py \
        [--kind raw|lzw|deflate|jpeg|png-grey|png-palette|png-grey-alpha|png-rgba] \
        [--mpx 200] [--repeat 3] [--no-window]

The scan (seeded) is written to a temporary folder (removed afterwards) and is then in the page
cache: these are warm-disk numbers. Each opening is repeated into an empty cache and the medians
are printed, with the runs' spread. Memory is sampled from /proc/self/status every 2 ms: RssAnon
is what the process allocated, RssFile the pages of memory-mapped files it touched (the scan and
the cache's levels: the kernel can drop those at will). A small scan of the same kind is opened
first, so imports and the allocator's first growth are not counted.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import tifffile

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


class MemorySampler:
    """Peak RssAnon and VmRSS (bytes) above the level at start, sampled in a thread."""

    def __init__(self):
        self.base = self._read()
        self.peak = dict(self.base)
        self._stop = threading.Event()
        self._t = threading.Thread(target=self._run, daemon=True)

    @staticmethod
    def _read() -> dict[str, int]:
        out = {}
        with open("/proc/self/status") as fh:
            for line in fh:
                key, _c, rest = line.partition(":")
                if key in ("RssAnon", "VmRSS", "RssFile"):
                    out[key] = int(rest.split()[0]) * 1024
        return out

    def _run(self):
        while not self._stop.is_set():
            now = self._read()
            for k, v in now.items():
                self.peak[k] = max(self.peak[k], v)
            time.sleep(0.002)

    def __enter__(self):
        self._t.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._t.join()

    def grew(self, key: str) -> int:
        return self.peak[key] - self.base[key]


KINDS = ("raw", "lzw", "deflate", "jpeg", "png-grey", "png-palette", "png-grey-alpha",
         "png-rgba")


def make_scan(path: Path, mpx: float, kind: str) -> tuple[int, int]:
    """A plate-like picture: smooth density, grain noise, a grid of dark marks; grey, or RGB for
    the JPEG, the palette and the RGBA PNG."""
    w = int(round(np.sqrt(mpx * 1e6 * 4 / 3) / 16)) * 16
    h = int(mpx * 1e6 / w)
    rng = np.random.default_rng(0)
    a = np.empty((h, w), np.uint8)
    x = np.linspace(0, 6, w, dtype=np.float32)
    for y0 in range(0, h, 1024):
        y = np.linspace(y0 / h * 6, (y0 + 1024) / h * 6, min(1024, h - y0), dtype=np.float32)
        base = 110 + 60 * np.sin(x)[None, :] * np.cos(y)[:, None]
        a[y0:y0 + len(y)] = np.clip(base + rng.normal(0, 12, (len(y), w)), 0, 255)
    a[::500, :] = 20
    a[:, ::500] = 20
    from PIL import Image

    def rgb():
        return np.stack([a, (a * 0.9).astype(np.uint8), (a * 0.8).astype(np.uint8)], -1)

    if kind in ("raw", "lzw", "deflate"):
        tifffile.imwrite(path, a, compression={"raw": None, "lzw": "lzw",
                                               "deflate": "zlib"}[kind], bigtiff=True)
    elif kind == "jpeg":
        Image.fromarray(rgb()).save(path, "JPEG", quality=90)
    elif kind == "png-grey":
        Image.fromarray(a).save(path, "PNG", compress_level=1)
    elif kind == "png-palette":
        Image.fromarray(rgb()).quantize(64).save(path, "PNG", compress_level=1)
    elif kind == "png-grey-alpha":
        Image.fromarray(np.stack([a, a // 2], -1), "LA").save(path, "PNG", compress_level=1)
    else:
        Image.fromarray(np.concatenate([rgb(), a[..., None]], -1)).save(path, "PNG",
                                                                      compress_level=1)
    return w, h


def open_once(path: Path, cache: Path, view, pyr, open_scan) -> dict:
    """One opening into an empty cache: the first picture, the sharp pyramid, peak memory."""
    import shutil

    shutil.rmtree(cache, ignore_errors=True)
    first: list[float] = []
    cpu: list[float] = []  # the process's CPU time: what the machine's load does not stretch
    with MemorySampler() as mem:
        t0, c0 = time.perf_counter(), time.process_time()
        source = open_scan(path)
        view.set_info(source.info)

        def preview(small):
            view.set_preview(small)
            view.viewport().repaint()
            first.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)

        p = pyr.build(source, cache, preview=preview)
        view.set_pyramid(p)
        view.viewport().repaint()
        t_sharp = time.perf_counter() - t0
    view.set_info(None)
    info = source.info  # the band computed here: the same for the code before the bound
    t_cpu = time.process_time() - c0
    return {"first": first[0] if first else t_sharp, "sharp": t_sharp,
            "first_cpu": cpu[0] if cpu else t_cpu, "sharp_cpu": t_cpu,
            "anon": mem.grew("RssAnon"), "rss": mem.grew("VmRSS"),
            "band": 512 * info.width * info.channels * info.dtype.itemsize, "image": info.nbytes,
            "pyramid": p}


def pillow_once(path: Path) -> dict:
    """The peer: one Pillow decode of the same file (its pixel limit lifted for it)."""
    from PIL import Image

    Image.MAX_IMAGE_PIXELS = None
    t0, c0 = time.perf_counter(), time.process_time()
    with MemorySampler() as pmem, Image.open(path) as img:
        img.load()
        t_pillow = time.perf_counter() - t0
        c_pillow = time.process_time() - c0
        pixels = np.asarray(img)  # the pixels in hand: an uncompressed file is only mapped
        t_pixels = time.perf_counter() - t0  # by load(); this copy reads it
    del pixels
    return {"pillow": t_pillow, "pillow_cpu": c_pillow, "pixels": t_pixels,
            "p_anon": pmem.grew("RssAnon")}


def _median(runs: list[dict], key: str) -> tuple[float, float, float]:
    xs = sorted(r[key] for r in runs)
    return statistics.median(xs), xs[0], xs[-1]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--mpx", type=float, default=200)
    ap.add_argument("--kind", choices=KINDS, default="raw")
    ap.add_argument("--lzw", action="store_true", help="the same as --kind lzw")
    ap.add_argument("--repeat", type=int, default=3, help="openings, medians printed")
    ap.add_argument("--no-window", action="store_true", help="no repaint measures")
    args = ap.parse_args()
    kind = "lzw" if args.lzw else args.kind
    from PySide6.QtWidgets import QApplication

    from app.gui.plates.plate_view import PlateView
    from app.scan import pyramid as pyr
    from app.scan.reader import open_scan

    app = QApplication.instance() or QApplication([])
    suffix = ".jpg" if kind == "jpeg" else ".png" if kind.startswith("png") else ".tif"
    with tempfile.TemporaryDirectory(prefix="phototheo-bench-") as tmp:
        path, cache = Path(tmp) / f"scan{suffix}", Path(tmp) / "cache"
        small = Path(tmp) / f"small{suffix}"
        make_scan(small, 2, kind)
        w, h = make_scan(path, args.mpx, kind)
        print(f"scan {w} × {h} = {w * h / 1e6:.0f} Mpx, {kind}, "
              f"{path.stat().st_size / 1e6:.0f} MB; {os.cpu_count()} cores (shared), load "
              f"{os.getloadavg()[0]:.1f}, numpy {np.__version__}")

        view = PlateView()
        view.resize(1920 + 2, 1080 + 2)  # the frame: a 1920×1080 viewport
        view.show()
        app.processEvents()
        open_once(small, cache, view, pyr, open_scan)  # imports, the allocator's first growth
        runs = []
        for _ in range(args.repeat):  # alternately: the load of the machine hits both alike
            runs.append(open_once(path, cache, view, pyr, open_scan))
            runs[-1].update(pillow_once(path))
            runs[-1].pop("pyramid")
        for r in runs:
            r["ratio"] = r["sharp"] / r["pillow"]
            r["budget"] = 1.5 * r["pillow"] + 0.3
        band, image = runs[0]["band"], runs[0]["image"]
        for key, label in (("first", "first picture"), ("first_cpu", "  its CPU time"),
                           ("sharp", "fully sharp pyramid"), ("sharp_cpu", "  its CPU time"),
                           ("pillow", "one Pillow decode"), ("pillow_cpu", "  its CPU time"),
                           ("pixels", "Pillow + numpy array"),
                           ("ratio", "pyramid / Pillow decode"),
                           ("budget", "1.5 × decode + 0.3 s")):
            med, lo, hi = _median(runs, key)
            unit = "×" if key == "ratio" else " s"
            print(f"{label:26s} median {med:7.3f}{unit}   ({lo:.3f} … {hi:.3f})")
        # memory from the first opening, before any peer's decode: the memory that decode
        # frees stays with the allocator and would hide what the next opening takes
        for key, label in (("anon", "allocated"), ("rss", "with mapped file pages"),
                           ("p_anon", "Pillow's decode allocated")):
            first_run, lo, hi = runs[0][key], _median(runs, key)[1], _median(runs, key)[2]
            print(f"peak memory {label:26s} {first_run / 1e6:7.1f} MB = "
                  f"{first_run / band:5.2f} bands = {first_run / image:.3f}× the image   "
                  f"(runs {lo / 1e6:.1f} … {hi / 1e6:.1f} MB)")
        print(f"band (512 rows) {band / 1e6:.1f} MB; decoded image {image / 1e6:.0f} MB")
        if not args.no_window:
            _repaint(view, app, pyr, path, cache, w, h)
        view.close()
    return 0


def _repaint(view, app, pyr, path, cache, w, h) -> None:
    """Reopening from the cache, then repaint while panning and zooming."""
    t0 = time.perf_counter()
    p = pyr.open_pyramid(path, cache)
    view.set_pyramid(p)
    view.viewport().repaint()
    t_reopen = time.perf_counter() - t0
    view.fit()
    view.viewport().repaint()
    pan, zoom = [], []
    for i in range(60):
        view._scroll_by(_step(i))
        t = time.perf_counter()
        view.viewport().repaint()
        pan.append(time.perf_counter() - t)
    for i in range(80):
        view.zoom_by(1.15 if (i // 20) % 2 == 0 else 1 / 1.15)
        t = time.perf_counter()
        view.viewport().repaint()
        zoom.append(time.perf_counter() - t)
    view.centre_on(w / 2, h / 2, scale=1.0)
    for i in range(60):
        view._scroll_by(_step(i))
        t = time.perf_counter()
        view.viewport().repaint()
        pan.append(time.perf_counter() - t)
    settled = []  # the smooth frame drawn once the view stops moving
    view.fit()
    for i in range(40):
        view.zoom_by(1.15 if (i // 10) % 2 == 0 else 1 / 1.15)
        view._settled()
        t = time.perf_counter()
        view.viewport().repaint()
        settled.append(time.perf_counter() - t)
    view.set_info(None)
    print(f"reopen from the cache  {t_reopen:7.3f} s   (goal < 0.3 s)")
    for name, xs in (("pan", pan), ("zoom", zoom), ("settled smooth", settled)):
        ms = sorted(x * 1e3 for x in xs)
        print(f"repaint 1920×1080 {name:14s} median {statistics.median(ms):6.1f} ms   "
              f"95 % {ms[int(0.95 * len(ms))]:6.1f} ms   (goal median ≤ 16 ms)")


def _step(i: int):
    from PySide6.QtCore import QPointF

    return QPointF(37 if (i // 15) % 2 == 0 else -37, 23 if (i // 10) % 2 == 0 else -23)


if __name__ == "__main__":
    sys.exit(main())
