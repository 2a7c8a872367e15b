"""Level k+1 of the pyramid from level k: rounded 2×2 means, an odd last row or column paired
with itself."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .errors import Cancelled
from .filearray import FileArray

STEP = 64  # rows of the finer level per downsampling job: two in flight are a quarter of a band


def _half_numpy(band: np.ndarray) -> np.ndarray:
    """2×2 rounded means of one band of rows (an odd last row or column pairs with itself)."""
    top, bottom = band[0::2], band[1::2]
    h2, w = top.shape[:2]
    w2 = w // 2
    # twice as wide as a pixel: a sum of four never overflows
    wide: type[np.unsignedinteger] = np.uint32 if band.dtype == np.uint16 else np.uint16
    rows = top.astype(wide)
    rows[:bottom.shape[0]] += bottom
    if bottom.shape[0] < h2:
        rows[-1] += top[-1]
    out = np.empty((h2, w2 + w % 2) + band.shape[2:], band.dtype)
    out[:, :w2] = (rows[:, 0:2 * w2:2] + rows[:, 1:2 * w2:2] + 2) >> 2
    if w % 2:
        out[:, w2] = (rows[:, -1] * 2 + 2) >> 2
    return out


def _half_band(band: np.ndarray) -> np.ndarray:
    """``_half_numpy``'s result; OpenCV's area resize computes the even part the same way,
    (a + b + c + d + 2) >> 2, ten times faster and with no temporaries (a 512 × 16 000 RGB band:
    2.6 ms against 28 ms); the odd edges, a row or a column, stay with numpy."""
    try:
        import cv2
    except ImportError:  # an install without OpenCV
        return _half_numpy(band)
    h, w = band.shape[:2]
    he, we = h - h % 2, w - w % 2
    if he == 0 or we == 0:
        return _half_numpy(band)
    out = np.empty(((h + 1) // 2, (w + 1) // 2) + band.shape[2:], band.dtype)
    out[:he // 2, :we // 2] = cv2.resize(band[:he, :we], (we // 2, he // 2),
                                         interpolation=cv2.INTER_AREA)
    if w % 2:  # the last column pairs with itself (and the corner with itself twice)
        out[:, -1:] = _half_numpy(band[:, -1:])
    if h % 2:
        out[-1:, :we // 2] = _half_numpy(band[-1:, :we])
    return out


def downsample(fine: np.ndarray | FileArray, out: np.ndarray, cancelled=None,
               progress=None) -> None:
    """``out`` = 2×2 means of ``fine`` (rounded), STEP rows at a time on two threads (OpenCV and
    numpy let go of the GIL). Short steps bound the memory: at most two steps of rows are read
    (from a scan read in place) and halved at once, a quarter of a band."""
    h = fine.shape[0]

    def job(y: int) -> None:
        if cancelled is not None and cancelled():
            raise Cancelled
        out[y // 2:y // 2 + (min(STEP, h - y) + 1) // 2] = _half_band(fine[y:y + STEP])

    starts = range(0, h, STEP)
    with ThreadPoolExecutor(max_workers=min(2, os.cpu_count() or 1)) as pool:
        for k, _ in enumerate(pool.map(job, starts), 1):
            if progress is not None and (k % 16 == 0 or k == len(starts)):
                progress(k / len(starts))
