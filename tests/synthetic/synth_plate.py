"""Scanned plates with a known truth: the general pair as if its plates had been scanned.

Each plate gets its calibrated fiducial marks, a scan at 1200 dpi with a small affine distortion
(film shrinkage that differs in x and z, a slightly rotated plate on the scanner bed, a trace of
shear), the marks and most points measured in pixels (u, v) instead of millimetres, and some
control points left unmeasured for the prediction to find. ``draw_scan`` renders a picture of such
a scan (Pillow, imported only there) with the marks and the point targets at their true pixels.
Nothing here is used by the solver.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from core.base.hints import StrPath
from core.book.fieldbook import FieldBook
from core.book.plate import PlateSetup
from core.photo.interior import Fiducial
from tests.synthetic.synth import synthetic_pair

if TYPE_CHECKING:
    from PIL.ImageDraw import ImageDraw

#: Draws a mark on a canvas: (draw, cx, cy, ss) with the centre (cx, cy) in canvas px, ss× finer.
Shapes = Callable[["ImageDraw", float, float, int], None]

PITCH_MM = 25.4 / 1200  # 1200 dpi
SCAN_MM = (186.0, 136.0)  # the scanned area: the 13×18 plate with a margin
#: Calibrated fiducial marks of the (synthetic) camera: plate corners and side middles, mm.
FIDUCIALS_MM = {"F1": (-86.0, 0.0), "F2": (0.0, 61.0), "F3": (86.0, 0.0), "F4": (0.0, -61.0),
                "F5": (-84.0, 59.0), "F6": (84.0, 59.0), "F7": (84.0, -59.0),
                "F8": (-84.0, -59.0)}
#: Per plate: film scale change x, z (ppm), rotation on the bed (°), shear (°), shift (px)
DISTORTION = {"L": (-260.0, 170.0, 0.35, 0.012, (3.0, -5.0)),
              "R": (-240.0, 210.0, -0.22, -0.008, (-6.0, 4.0))}


def scan_size() -> tuple[int, int]:
    """Width and height in px of the synthetic scan."""
    return round(SCAN_MM[0] / PITCH_MM), round(SCAN_MM[1] / PITCH_MM)


def true_interior(station: str) -> np.ndarray:
    """The true map (u, v, 1) → (x, z, 1) of a plate's scan, (3, 3) (affine)."""
    sx_ppm, sz_ppm, rot_deg, shear_deg, (du, dv) = DISTORTION[station]
    sx, sz = PITCH_MM * (1 + sx_ppm * 1e-6), PITCH_MM * (1 + sz_ppm * 1e-6)
    r, sh = math.radians(rot_deg), math.radians(shear_deg)
    # Columns: the plate-mm images of one px along +u and along −v (z runs up, v down).
    ex = sx * np.array([math.cos(r), math.sin(r)])
    ez = sz * np.array([-math.sin(r + sh), math.cos(r + sh)])
    w, h = scan_size()
    u0, v0 = (w - 1) / 2 + du, (h - 1) / 2 + dv  # where the principal point falls on the scan
    a = np.column_stack([ex, -ez])
    m = np.eye(3)
    m[:2, :2] = a
    m[:2, 2] = -a @ [u0, v0]
    return m


def _to_px(m: np.ndarray, x: ArrayLike, z: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    inv = np.linalg.inv(m)
    x, z = np.asarray(x, float), np.asarray(z, float)
    return inv[0, 0] * x + inv[0, 1] * z + inv[0, 2], inv[1, 0] * x + inv[1, 1] * z + inv[1, 2]


def scanned_pair(seed: int = 11, n: int = 12, *, mm_points: Sequence[str] = ("1", "2"),
                 unmeasured: Sequence[tuple[str, Sequence[str]]] = (("L", ("11", "12")),
                                                                     ("R", ("12",))),
                 mark_noise_px: float = 0.3, **pair: Any) -> tuple[FieldBook, dict[str, Any]]:
    """The general pair of ``synthetic_pair(seed, n, **pair)`` on scanned plates.

    Rows named in ``mm_points`` keep x, z as measured on a comparator; the rows of
    ``unmeasured`` lose their image coordinates; every other row gives u, v (px, 0.01 px) of its
    measured x, z. Returns the field book and the truth (the pair's, with per plate the true
    interior matrix, the true pixels of the marks and of every point)."""
    exact: dict = {}
    fb, truth = synthetic_pair(seed, n, "general", exact_out=exact, **pair)
    rng = np.random.default_rng(seed + 1000)
    skip = dict(unmeasured)
    truth["plates"] = {}
    for st, table in fb.stations.items():
        m = true_interior(st)
        names = list(FIDUCIALS_MM)
        fx, fz = (np.array([FIDUCIALS_MM[k][i] for k in names]) for i in (0, 1))
        fu, fv = _to_px(m, fx, fz)
        mu = fu + rng.normal(0, mark_noise_px, len(names))
        mv = fv + rng.normal(0, mark_noise_px, len(names))
        fids = [Fiducial(k, float(x), float(z), round(float(u), 2), round(float(v), 2))
                for k, x, z, u, v in zip(names, fx, fz, mu, mv, strict=True)]
        fb.plates[st] = PlateSetup(f"scanned_pair_{st}.png", "affine", PITCH_MM, None, fids)
        x = np.array(table.column("x"), dtype=float)
        z = np.array(table.column("z"), dtype=float)
        u, v = _to_px(m, x, z)
        for i, name in enumerate(table.column("point")):
            if name in skip.get(st, ()):
                table.set(i, "x", "")
                table.set(i, "z", "")
            elif name not in mm_points:
                table.set(i, "x", "")
                table.set(i, "z", "")
                table.set(i, "u", f"{u[i]:.2f}")
                table.set(i, "v", f"{v[i]:.2f}")
        tu, tv = _to_px(m, *exact[st])
        truth["plates"][st] = {
            "interior_matrix": m.tolist(), "distortion": list(DISTORTION[st][:4]),
            "fiducials_px": {k: [float(a), float(b)] for k, a, b in zip(names, fu, fv,
                                                                         strict=True)},
            "points_px": {str(p): [float(a), float(b)]
                          for p, a, b in zip(table.cells("point"), tu, tv, strict=True)},
            "unmeasured": list(skip.get(st, ())), "scan_px": list(scan_size())}
    truth["pitch_mm"] = PITCH_MM
    return fb, truth


def _stamp(arr: np.ndarray, u: float, v: float, radius: int, shapes: Shapes, dark: bool,
           ss: int = 16) -> None:
    """Draw ``shapes(draw, cx, cy, ss)`` centred at the sub-pixel position (u, v) of ``arr``:
    drawn ``ss`` times finer and box-filtered down, so that the mark's centre is where the truth
    says to a small fraction of a pixel (Pillow alone rounds every shape to whole pixels)."""
    from PIL import Image, ImageDraw

    iu, iv = math.floor(u), math.floor(v)
    size = 2 * radius + 3
    canvas = Image.new("L", (size * ss, size * ss), 255 if dark else 0)
    # In the patch, pixel k has its centre at k (§9); at ss× its centre is at (k + ½)·ss − ½.
    cx = (radius + 1 + u - iu + 0.5) * ss - 0.5
    cy = (radius + 1 + v - iv + 0.5) * ss - 0.5
    shapes(ImageDraw.Draw(canvas), cx, cy, ss)
    patch = np.asarray(canvas.reduce(ss))
    u0, v0 = iu - radius - 1, iv - radius - 1
    h, w = arr.shape
    a0, b0 = max(u0, 0), max(v0, 0)
    a1, b1 = min(u0 + size, w), min(v0 + size, h)
    if a0 >= a1 or b0 >= b1:
        return
    part = patch[b0 - v0:b1 - v0, a0 - u0:a1 - u0]
    region = arr[b0:b1, a0:a1]
    arr[b0:b1, a0:a1] = np.minimum(region, part) if dark else np.maximum(region, part)


def _fiducial_shape(r: int, ink: int) -> Shapes:
    def shapes(d: ImageDraw, cx: float, cy: float, ss: int) -> None:
        rr = r * ss
        d.ellipse([cx - rr, cy - rr, cx + rr, cy + rr], outline=ink, width=5 * ss)
        d.line([cx - 1.6 * rr, cy, cx + 1.6 * rr, cy], fill=ink, width=3 * ss)
        d.line([cx, cy - 1.6 * rr, cx, cy + 1.6 * rr], fill=ink, width=3 * ss)
    return shapes


def _target_shape(r: int, ink: int) -> Shapes:
    def shapes(d: ImageDraw, cx: float, cy: float, ss: int) -> None:
        rr = r * ss
        d.ellipse([cx - rr, cy - rr, cx + rr, cy + rr], outline=ink, width=6 * ss)
        d.ellipse([cx - 4 * ss, cy - 4 * ss, cx + 4 * ss, cy + 4 * ss], fill=ink)
    return shapes


def draw_scan(path: StrPath, fiducials_px: dict[str, Sequence[float]],
              points_px: dict[str, Sequence[float]], size: tuple[int, int] | None = None,
              label: str = "") -> None:
    """An 8-bit grey PNG of a scanned plate: the emulsion a mid grey, the plate's edge, a cross in
    a ring at every fiducial mark and a ring with a dot at every point target, each named, the
    marks and targets centred on their true sub-pixel positions.

    The background is smooth so the file stays small (PNG's row filters flatten it)."""
    from PIL import Image, ImageDraw, ImageFont

    w, h = size or scan_size()
    col = np.linspace(-1.0, 1.0, w)
    shade = (150 + 30 * np.cos(col * 1.2)).astype(np.uint8)  # a gentle vignette across
    arr = np.broadcast_to(shade, (h, w)).copy()
    for u, v in fiducials_px.values():
        _stamp(arr, u, v, 100, _fiducial_shape(60, 15), dark=True)
    for u, v in points_px.values():
        _stamp(arr, u, v, 36, _target_shape(28, 245), dark=False)
    img = Image.fromarray(arr, mode="L")
    d = ImageDraw.Draw(img)
    margin = round(3.0 / PITCH_MM)
    d.rectangle([margin, margin, w - 1 - margin, h - 1 - margin], outline=70, width=6)
    try:
        font = ImageFont.load_default(size=60)
    except TypeError:  # Pillow < 10.1: the bitmap font only
        font = ImageFont.load_default()
    for name, (u, v) in fiducials_px.items():
        d.text((u + 112, v + 112), name, fill=20, font=font)  # clear of the mark
    for name, (u, v) in points_px.items():
        d.text((u + 36, v - 88), str(name), fill=250, font=font)
    if label:
        d.text((margin + 40, margin + 30), label, fill=40, font=font)
    img.save(path, optimize=True)
