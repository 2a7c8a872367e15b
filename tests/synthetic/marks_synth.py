"""Synthetic scans of a plate's fiducial marks with a known sub-pixel truth (tests, benchmark).

The camera's calibrated layout (tests.synthetic.synth_plate's eight marks) is put on the scan by
a known affine map — the plate turned on the scanner bed, shifted, the film shrunk differently
in x and z — and every mark drawn anti-aliased (each pixel's inked share from 8×8 samples), then
blurred. Around it: the picture's own structure beside the marks (an edge, blobs), a scratch,
film grain (correlated, multiplicative), white noise, marks covered by a patch or cut off by the
scan's edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from core.photo.marks.shapes import WIDTH_RATIO, ink
from tests.synthetic.synth_plate import FIDUCIALS_MM

SCAN_MM = (186.0, 136.0)


@dataclass
class Plate:
    """What a synthetic scan was made with: per mark its true (u, v) px (covered ones too)."""

    image: np.ndarray  # float, 0 … 255
    pitch: float
    kind: str
    half_mm: float
    truth: dict[str, tuple[float, float]]
    layout: dict[str, tuple[float, float]]
    covered: list[str] = field(default_factory=list)
    matrix: np.ndarray = field(default_factory=lambda: np.eye(3))  # (x, z, 1) → (u, v, 1)


def layout_px(pitch: float, shape: tuple[int, int], turn_deg: float, shift: tuple[float, float],
              scale_ppm: tuple[float, float], shear_deg: float = 0.0) -> np.ndarray:
    """The affine map (x, z, 1) mm → (u, v, 1) px of a scan of ``shape`` (h, w)."""
    t, sh = math.radians(turn_deg), math.radians(shear_deg)
    sx, sz = (1 + scale_ppm[0] * 1e-6) / pitch, (1 + scale_ppm[1] * 1e-6) / pitch
    h, w = shape
    m = np.eye(3)
    # +x runs along u turned by t, +z along −v turned by t + shear
    m[:2, 0] = sx * np.array([math.cos(t), math.sin(t)])
    m[:2, 1] = sz * np.array([math.sin(t + sh), -math.cos(t + sh)])
    m[:2, 2] = [(w - 1) / 2 + shift[0], (h - 1) / 2 + shift[1]]
    return m


def render(seed: int = 0, *, kind: str = "cross", pitch: float = 0.05, half_mm: float = 0.8,
           width_mm: float | None = None, dark: bool = True, blur: float = 1.0,
           noise: float = 0.0, grain: float = 0.0, turn_deg: float = 1.5,
           shift: tuple[float, float] = (120.0, -80.0),
           scale_ppm: tuple[float, float] = (-300.0, 200.0),
           shear_deg: float = 0.01, structure: bool = True, scratch: bool = False,
           covered: tuple[str, ...] = (), size_mm: tuple[float, float] = SCAN_MM,
           layout: dict[str, tuple[float, float]] | None = None,
           kinds: dict[str, str] | None = None) -> Plate:
    """A synthetic scan (grey, 0 … 255 as float) and its truth. ``kinds`` gives some marks
    another shape (the test of a plate with marks of two shapes)."""
    rng = np.random.default_rng(seed)
    lay = dict(layout or FIDUCIALS_MM)
    w, h = round(size_mm[0] / pitch), round(size_mm[1] / pitch)
    m = layout_px(pitch, (h, w), turn_deg, shift, scale_ppm, shear_deg)
    paper, black = (200.0, 45.0) if dark else (50.0, 215.0)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    img = paper + 12.0 * np.cos(xx / w * 2.4 - 1.2).astype(np.float32) + 6.0 * yy / h
    half = half_mm / pitch
    wid = (width_mm / pitch) if width_mm else max(2.5, WIDTH_RATIO * 2 * half)
    if structure:  # the scene in the middle and things beside every mark
        scene = ndimage.gaussian_filter(rng.normal(0, 1, (h // 16 + 1, w // 16 + 1)), 2)
        img += 25.0 * np.kron(scene, np.ones((16, 16)))[:h, :w].astype(np.float32)
    truth, ink_layer = {}, np.zeros((h, w), np.float32)
    turn = math.radians(turn_deg)
    for name, (x, z) in lay.items():
        u, v = (m @ [x, z, 1.0])[:2]
        truth[name] = (float(u), float(v))
        shape = (kinds or {}).get(name, kind)
        r = int(math.ceil(1.6 * half + wid)) + 4
        iu, iv = int(u), int(v)
        a0, b0 = max(iu - r, 0), max(iv - r, 0)
        a1, b1 = min(iu + r + 1, w), min(iv + r + 1, h)
        if a1 <= a0 or b1 <= b0:
            continue
        quad = (0 if x <= 0 else 1) if z > 0 else (3 if x <= 0 else 2)  # arms inwards
        patch = ink(shape, u - a0, v - b0, (b1 - b0, a1 - a0), half, wid, turn, quad)
        ink_layer[b0:b1, a0:a1] = np.maximum(ink_layer[b0:b1, a0:a1], patch)
        if structure:  # an edge and a blob beside the mark, off its window's centre
            ang = rng.uniform(0, 2 * math.pi)
            bu, bv = u + 2.6 * half * math.cos(ang), v + 2.6 * half * math.sin(ang)
            blob = ((xx[b0:b1, a0:a1] - bu) ** 2 + (yy[b0:b1, a0:a1] - bv) ** 2
                    < (0.35 * half) ** 2)
            ink_layer[b0:b1, a0:a1] = np.maximum(ink_layer[b0:b1, a0:a1], 0.5 * blob)
    if structure:
        for name, (u, v) in truth.items():  # a plate holder's edge 2.2 half off each mark
            e0 = int(v + 2.2 * half)
            if 0 < e0 < h:
                img[e0:min(e0 + int(half), h), max(int(u - 3 * half), 0):int(u + 3 * half)] -= 30
            del name
    if scratch:  # a bright line across the plate, beside a mark
        u1, v1 = truth[next(iter(truth))]
        d = np.abs((xx - u1) * 0.3 - (yy - v1 - 1.8 * half)) / math.hypot(0.3, 1.0)
        img += 60.0 * np.clip(1.5 - d, 0, 1)
    img = img + (black - paper) * ink_layer
    img = ndimage.gaussian_filter(img, blur)
    for name in covered:  # paper over the mark (a label, a repair), off its centre, flat grey
        u, v = truth[name]
        du, dv = rng.uniform(-1.5, 1.5, 2) * half
        ru, rv = (rng.uniform(1.8, 3.0, 2) * half + np.abs([du, dv]) + wid).astype(int)
        cu, cv = int(u + du), int(v + dv)
        img[max(cv - rv, 0):cv + rv, max(cu - ru, 0):cu + ru] = paper - 20
    if grain:
        g = ndimage.gaussian_filter(rng.normal(0, 1, (h, w)).astype(np.float32), 0.8)
        img *= 1.0 + grain * g / float(g.std())
    if noise:
        img += rng.normal(0, noise, (h, w)).astype(np.float32)
    return Plate(np.clip(img, 0, 255), pitch, kind, half_mm, truth, lay, list(covered), m)


def as_uint8(image: np.ndarray) -> np.ndarray:
    return np.clip(np.round(image), 0, 255).astype(np.uint8)


def as_uint16(image: np.ndarray) -> np.ndarray:
    return np.clip(np.round(image * 257.0), 0, 65535).astype(np.uint16)
