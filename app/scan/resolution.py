"""The pixel pitch a scan's own file states: TIFF XResolution/ResolutionUnit, JPEG's JFIF or
PNG's pHYs density (§12's nominal pitch when the field book gives no pixel_mm_S)."""

from __future__ import annotations

import math
from pathlib import Path

MM_PER = {2: 25.4, 3: 10.0}  # TIFF ResolutionUnit: 2 inch, 3 centimetre


def tagged_pixel_mm(path) -> float | None:
    """mm per pixel from the file's resolution tag; None when it has none (or only the
    72 dpi that programs write when they know nothing)."""
    path = Path(path)
    with open(path, "rb") as fh:
        magic = fh.read(4)
    try:
        if magic in (b"II*\0", b"MM\0*", b"II+\0", b"MM\0+"):
            return _tiff(path)
        return _pillow(path)
    except (OSError, ValueError, ZeroDivisionError, TypeError):
        return None


def _tiff(path: Path) -> float | None:
    import tifffile

    with tifffile.TiffFile(path) as tif:
        tags = tif.pages.first.tags
        x, unit = tags.get("XResolution"), tags.get("ResolutionUnit")
        if x is None:
            return None
        num, den = x.value
        dpu = num / den
        per = MM_PER.get(int(unit.value) if unit is not None else 2)
        return _pitch(dpu, per)


def _pillow(path: Path) -> float | None:
    from PIL import Image

    with Image.open(path) as img:
        dpi = img.info.get("dpi")
    return _pitch(float(dpi[0]), 25.4) if dpi else None


def _pitch(per_unit: float, mm_per_unit: float | None) -> float | None:
    if mm_per_unit is None or not (math.isfinite(per_unit) and per_unit > 0):
        return None
    if abs(per_unit - 72.0) < 1e-6 and mm_per_unit == 25.4:
        return None  # the default of programs that do not know the scanner's resolution
    return mm_per_unit / per_unit
