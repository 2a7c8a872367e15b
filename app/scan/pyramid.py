"""The multi-resolution pyramid of a scan, built once and cached on disk.

Level 0 is the scan itself; level k+1 averages 2×2 pixels of level k (an odd last row or column
is paired with itself), down to one tile. Every level is a ``.npy`` file read with ``pread``
(``filearray``), never through a map, so a file cut short under us is an error and not SIGBUS;
a tile is a copy of a few rows, nothing is decoded twice and reopening reads headers only. An
uncompressed TIFF is its own level 0 (read in place, not copied). Levels are written through a
map whose blocks are allocated first (a full disk is then an OSError, not SIGBUS).

The cache folder holds one sub-folder per scan, keyed by the resolved path, size and mtime: a
changed or replaced file gets a new key. The folder is built under a temporary name and renamed
when complete (``meta.json`` last), so a cancelled or crashed build never looks finished.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import shutil
import stat
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from .filearray import open_npy
from .halve import STEP, downsample
from .reader import (
    MAX_PIXELS,
    Cancelled,
    GuardedSource,
    ScanError,
    ScanInfo,
    ScanSource,
    open_scan,
)

TILE = 256
VERSION = 1
#: Bytes of cached levels kept on disk; beyond it the scans opened longest ago are dropped whole
#: (a 200-Mpx 8-bit scan takes 67 MB when mapped in place, 267 MB when its level 0 is cached).
CACHE_BUDGET = 8 * 2**30
MADV_POPULATE_WRITE = 23  # Linux ≥ 5.14; Python's mmap does not name it
STALE_PART = 24 * 3600  # seconds: an unfinished build this old was a crash, not a build


def cache_key(path) -> str:
    p = Path(path).resolve()
    st = p.stat()
    text = f"{VERSION}|{p}|{st.st_size}|{st.st_mtime_ns}"
    return hashlib.sha1(text.encode("utf-8")).hexdigest()[:24]


class Pyramid:
    """``levels[k]`` is an array (h_k, w_k) or (h_k, w_k, 3) of uint8/uint16; ``hist`` counts
    the values of a small level (for the contrast stretch)."""

    def __init__(self, info: ScanInfo, levels: list, hist: np.ndarray,
                 folder: Path | None = None):
        self.info, self.levels, self.hist, self.folder = info, levels, hist, folder

    @property
    def width(self) -> int:
        return self.info.width

    @property
    def height(self) -> int:
        return self.info.height

    def tile(self, level: int, tx: int, ty: int) -> np.ndarray:
        a = self.levels[level]
        return a[ty * TILE:(ty + 1) * TILE, tx * TILE:(tx + 1) * TILE]

    def tiles(self, level: int) -> tuple[int, int]:
        a = self.levels[level]
        return -(-a.shape[1] // TILE), -(-a.shape[0] // TILE)

    def display_range(self, clip_percent: float) -> tuple[int, int]:
        """The values at ``clip_percent`` % and 100 − that, from the histogram."""
        cdf = np.cumsum(self.hist, dtype=np.float64)
        total = cdf[-1] if cdf.size and cdf[-1] > 0 else 1.0
        p = min(max(clip_percent, 0.0), 49.0) / 100.0
        lo = int(np.searchsorted(cdf, p * total, side="right")) if p > 0 else 0
        hi = int(np.searchsorted(cdf, (1 - p) * total, side="left")) if p > 0 \
            else len(self.hist) - 1
        if p == 0 and self.info.dtype == np.uint16:  # the full range actually used
            nz = np.flatnonzero(self.hist)
            lo, hi = (int(nz[0]), int(nz[-1])) if nz.size else (0, 65535)
        return lo, max(hi, lo + 1)

    def lut(self, clip_percent: float) -> np.ndarray:
        """Value → display grey 0…255, a linear stretch between the clip percentiles."""
        lo, hi = self.display_range(clip_percent)
        x = np.arange(len(self.hist), dtype=np.float32)
        return np.clip((x - lo) * (255.0 / (hi - lo)) + 0.5, 0, 255).astype(np.uint8)


def _level_shapes(info: ScanInfo) -> list[tuple[int, ...]]:
    shapes = [info.shape]
    while max(shapes[-1][:2]) > TILE:
        h, w = shapes[-1][:2]
        shapes.append(((h + 1) // 2, (w + 1) // 2) + shapes[-1][2:])
    return shapes


def _histogram(level: np.ndarray | GuardedSource, dtype) -> np.ndarray:
    """Counts of the values, STEP rows at a time (bincount widens each sample to 8 bytes: the
    whole 4-Mpx RGB level at once would take 96 MB)."""
    bins = 65536 if dtype == np.uint16 else 256
    hist = np.zeros(bins, np.int64)
    for y in range(0, level.shape[0], STEP):
        hist += np.bincount(np.asarray(level[y:y + STEP]).ravel(), minlength=bins)[:bins]
    return hist


def _hist_level(levels: list[np.ndarray | GuardedSource]) -> np.ndarray | GuardedSource:
    """The finest level of at most ~4 Mpx: enough samples, cheap to count."""
    for a in levels:
        if a.shape[0] * a.shape[1] <= 4_000_000:
            return a
    return levels[-1]


def _meta_info(meta: object, path) -> ScanInfo | None:
    """The scan's description from a cached meta.json, or None when any key is missing or of
    the wrong kind (a damaged or hand-edited file must not reach the code that trusts it)."""
    if not isinstance(meta, dict) or meta.get("version") != VERSION:
        return None
    w, h, ch, levels = (meta.get(k) for k in ("width", "height", "channels", "levels"))
    if not all(type(v) is int for v in (w, h, ch, levels)) or ch not in (1, 3):
        return None
    if meta.get("dtype") not in ("uint8", "uint16") or not isinstance(meta.get("format"), str) \
            or meta.get("level0") not in ("source", "cache"):
        return None
    assert isinstance(w, int) and isinstance(h, int) and isinstance(ch, int)
    if not (0 < w and 0 < h and w * h <= MAX_PIXELS):
        return None
    info = ScanInfo(str(path), w, h, ch, np.dtype(meta["dtype"]), meta["format"])
    return info if levels == len(_level_shapes(info)) else None


def _regular(path: Path) -> Path:
    """``path`` when it is a regular file: opening a FIFO put there would wait for a writer."""
    if not stat.S_ISREG(os.stat(path).st_mode):
        raise ValueError(f"{path} is not a regular file")
    return path


def load_cached(path, cache_root) -> Pyramid | None:
    """The cached pyramid of ``path``, or None; reads no pixel of the scan itself. A damaged
    entry (meta.json or a level that is not what it says) is removed, to be built again."""
    try:
        folder = Path(cache_root) / cache_key(path)
    except OSError:
        return None
    try:
        meta = json.loads(_regular(folder / "meta.json").read_bytes())
    except FileNotFoundError:
        return None
    except (OSError, ValueError):  # a FIFO, not JSON: damaged
        meta = None
    info = _meta_info(meta, path)
    pyr = None if info is None else _load_levels(info, meta["level0"] == "source", path,
                                                   folder)
    if pyr is None:
        shutil.rmtree(folder, ignore_errors=True)
        return None
    try:  # the folder's age is its last use: pruning drops the longest unused first
        os.utime(folder / "meta.json")
    except OSError:
        pass
    return pyr


def _load_levels(info: ScanInfo, in_place: bool, path, folder: Path) -> Pyramid | None:
    levels: list = []
    try:
        for k, shape in enumerate(_level_shapes(info)):
            if k == 0 and in_place:
                levels.append(GuardedSource.of_tiff(path, info.channels))
            else:
                levels.append(open_npy(_regular(folder / f"level{k}.npy")))
            if levels[-1].shape != shape or levels[-1].dtype != info.dtype:
                return None
        hist = np.load(_regular(folder / "hist.npy"))
    except (OSError, ValueError):
        return None
    bins = 65536 if info.dtype == np.uint16 else 256
    if hist.shape != (bins,) or hist.dtype.kind not in "iu":
        return None
    return Pyramid(info, levels, hist, folder)


def _reserved(path: Path, dtype, shape: tuple[int, ...], populate: bool = True) -> np.memmap:
    """A new ``.npy`` mapped for writing, its blocks allocated first: a write into a page of a
    sparse mapped file on a full disk is SIGBUS, not an error; the allocation is an OSError
    (ENOSPC) before a pixel is written."""
    out = np.lib.format.open_memmap(path, "w+", dtype, shape)
    size = out.offset + out.nbytes
    with open(path, "r+b") as fh:
        if hasattr(os, "posix_fallocate"):
            os.posix_fallocate(fh.fileno(), 0, size)
        else:  # write the zeros: the blocks are the file's then
            fh.seek(out.offset)
            for start in range(out.offset, size, 1 << 24):
                fh.write(bytes(min(1 << 24, size - start)))
    if populate:
        _populate(out)
    return out


def _populate(out: np.memmap) -> None:
    """Give the map its pages in one call (Linux's MADV_POPULATE_WRITE): a decoder writing into
    pages it meets one by one took one fault each, 140 000 for a 192-Mpx RGB level 0, and on
    this machine's virtual CPU that was 2–3 s, more than the decode (2.4 s). Where the system
    has no such call the pages come as they are written."""
    try:
        out._mmap.madvise(MADV_POPULATE_WRITE)  # type: ignore[attr-defined]
    except (AttributeError, OSError, ValueError):
        pass


def _alongside(source: ScanSource, level0: np.memmap, preview, progress, cancelled):
    """The full decode on a worker thread while this one makes the quick picture and shows it:
    a JPEG's two decodes (libjpeg into level 0, Pillow's draft at 1/8) take a core each."""
    def decode() -> None:
        _populate(level0)  # there, not before: the quick picture need not wait for it
        source.decode_into(level0, progress, cancelled)

    with ThreadPoolExecutor(max_workers=1) as pool:
        job = pool.submit(decode)
        small = source.preview()  # an error here waits for the decode, then is raised
        if small is not None and preview is not None:
            preview(small)
        job.result()
    return small


def build(source: ScanSource | str | os.PathLike, cache_root, *,
          progress: Callable[[float], None] | None = None,
          cancelled: Callable[[], bool] | None = None,
          preview: Callable[[np.ndarray], None] | None = None) -> Pyramid:
    """Decode the scan once and write its levels into the cache; returns the mapped pyramid.

    ``preview`` receives the quick picture first (if there is one), ``progress`` 0…1."""
    if not isinstance(source, ScanSource):
        source = open_scan(source)
    info = source.info
    small = None
    if preview is not None and not source.preview_alongside:
        small = source.preview()
        if small is not None:
            preview(small)
    root = Path(cache_root)
    root.mkdir(parents=True, exist_ok=True)
    key = cache_key(info.path)
    final = root / key
    part = root / f"{key}.part-{os.getpid()}-{id(source)}"
    shutil.rmtree(part, ignore_errors=True)
    part.mkdir()
    shapes = _level_shapes(info)
    # the decode is about 60 % of the work (none for a memory-mapped TIFF), the levels the rest
    decode_share = 0.0 if source.memmappable else 0.6
    report = progress or (lambda _f: None)
    try:
        out = level0 = None
        levels: list[np.ndarray | GuardedSource]
        if source.memmappable:
            levels = [source.memmap()]  # guarded: a truncation while building is caught
        else:
            level0 = _reserved(part / "level0.npy", info.dtype, shapes[0],
                               populate=not source.preview_alongside)
            if source.preview_alongside:
                small = _alongside(source, level0, preview, lambda f: report(decode_share * f),
                                   cancelled)
            else:
                source.decode_into(level0, lambda f: report(decode_share * f), cancelled)
            levels = [level0]
        # the decoder's own reduction of the quick picture is that level, made already
        k = source.reduced_level
        reduced = k if small is not None and 0 < k < len(shapes) and small.shape == shapes[k] \
            else 0
        if cancelled is not None and cancelled():
            raise Cancelled
        fine_pixels = sum(s[0] * s[1] for s in shapes[:-1]) or 1
        done = 0
        for k, shape in enumerate(shapes[1:], 1):
            out = _reserved(part / f"level{k}.npy", info.dtype, shape)
            n = shapes[k - 1][0] * shapes[k - 1][1]
            if k == reduced:
                out[...] = small
            else:
                downsample(levels[-1], out, cancelled, lambda f, d=done, n=n: report(
                    decode_share + (1 - decode_share) * (d + f * n) / fine_pixels))
            done += n
            levels.append(out)
        np.save(part / "hist.npy", _histogram(_hist_level(levels), info.dtype))
        meta = {"version": VERSION, "path": info.path, "width": info.width,
                "height": info.height, "channels": info.channels, "dtype": info.dtype.name,
                "format": info.format, "levels": len(shapes),
                "level0": "source" if source.memmappable else "cache"}
        del levels, out, level0, small  # unmap before the rename (Windows needs it); no flush:
        # the pages reach the disk anyway and meta.json, written next, is what marks it whole
        (part / "meta.json").write_text(json.dumps(meta), encoding="utf-8")
        shutil.rmtree(final, ignore_errors=True)
        os.replace(part, final)
    except BaseException as exc:
        shutil.rmtree(part, ignore_errors=True)
        if isinstance(exc, MemoryError) or getattr(exc, "errno", None) == errno.ENOMEM:
            raise ScanError("memory", info.path) from None  # a map can fail so too
        raise
    prune(root, keep={key})
    pyr = load_cached(info.path, root)
    if pyr is None:  # the folder vanished under us (another process pruned it)
        raise ScanError("unsupported", info.path, detail="a cache folder that cannot be kept")
    report(1.0)
    return pyr


def _folder_bytes(folder: Path) -> int:
    total = 0
    for f in folder.iterdir():
        try:
            total += f.stat().st_size
        except OSError:
            pass
    return total


def prune(cache_root, budget: int = CACHE_BUDGET, keep: set[str] | frozenset = frozenset(),
          now: float | None = None) -> list[str]:
    """Drop cached pyramids, the longest unused first, until the cache holds at most ``budget``
    bytes; never those in ``keep``. Unfinished builds older than STALE_PART go too. Returns the
    folders removed. A folder another window still maps is removed as well on POSIX (its pages
    stay valid until unmapped); where the system refuses, it is left for next time."""
    root = Path(cache_root)
    now = time.time() if now is None else now
    removed: list[str] = []
    done: list[tuple[float, int, Path]] = []
    try:
        entries = list(root.iterdir())
    except OSError:
        return removed
    for folder in entries:
        try:
            if not folder.is_dir():
                continue
            if ".part-" in folder.name:
                if now - folder.stat().st_mtime > STALE_PART:
                    shutil.rmtree(folder, ignore_errors=True)
                    removed.append(folder.name)
                continue
            used = (folder / "meta.json").stat().st_mtime
        except OSError:
            continue
        done.append((used, _folder_bytes(folder), folder))
    total = sum(size for _used, size, _f in done)
    for _used, size, folder in sorted(done, key=lambda d: d[0]):
        if total <= budget:
            break
        if folder.name in keep:
            continue
        shutil.rmtree(folder, ignore_errors=True)
        if not folder.exists():
            total -= size
            removed.append(folder.name)
    return removed


def open_pyramid(path, cache_root, **kw) -> Pyramid:
    """The cached pyramid when there is one, else ``build``."""
    cached = load_cached(path, cache_root) if Path(path).is_file() else None
    return cached if cached is not None else build(path, cache_root, **kw)
