"""A textured terrain seen from both ends of a base, with the truth of every correspondence
(§13's tests and benchmark).

The scene, in a local E, N, H frame with L at the origin and the base along E: a hillside facing
the base, its foot 1 km away and its crest 3 km (N = N_FOOT + SLOPE·(H − H_FOOT) + bumps), a
lake in front of its foot (a featureless plane) and the sky above the crest. The hill carries a
band-limited random texture in (E, H). Each plate's pixel is rendered by casting its apparent
ray (c(D) lower, as §10 sees a point) onto the hill by Newton's method, a few rays per pixel,
then blurred and given white noise. ``correspondence`` gives the exact target pixel of any source
pixel and whether the target sees that point at all (not hidden, on the plate).
Nothing here is used by the matcher.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from core.base.hints import StrPath
from core.base.vocab import DEFAULT_FOCAL, other
from core.book.fieldbook import FieldBook, Settings
from core.book.plate import PlateSetup
from core.book.rows import BookRows
from core.book.stations import ObjectBook, Stations
from core.photo.geometry import rotation

N_FOOT, H_FOOT, N_CREST = 1000.0, -50.0, 3000.0
SLOPE = 3.0  # metres of N per metre of H: a hillside rising 620 m over 2 km
SKY, LAKE = 215.0, 70.0  # grey values of the featureless parts


def _bumps(e: np.ndarray, h: np.ndarray, k: float = 1.0
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Relief of the hillside along N (m) and its derivatives by E and H; ``k`` scales its
    lengths and heights alike (the same slopes, k times wider)."""
    a1, a2 = 1 / (170.0 * k), 1 / (90.0 * k)
    b2 = 1 / (60.0 * k)
    f = k * (40.0 * np.sin(e * a1) + 25.0 * np.cos(e * a2 + h * b2))
    fe = k * (40.0 * a1 * np.cos(e * a1) - 25.0 * a2 * np.sin(e * a2 + h * b2))
    fh = k * (-25.0 * b2 * np.sin(e * a2 + h * b2))
    return f, fe, fh


@dataclass
class Scene:
    """Two cameras on a base and the hill; ``images`` after ``render``."""

    width: int = 480
    height: int = 348
    pitch_mm: float = 0.375
    f: float = DEFAULT_FOCAL
    base: float = 250.0
    dh: float = 3.0
    angles_deg: dict = field(default_factory=lambda: {"L": (4.0, 4.0, 0.15),
                                                      "R": (-3.0, 3.6, -0.10)})
    seed: int = 0
    blur_px: float = 0.7
    noise: float = 1.5  # grey values, white
    contrast: float = 30.0  # σ of the texture, grey values
    #: the relief's scale: 1 for plates of 0.075 mm pixels, coarser plates a wider relief, so
    #: that a matching window sees the same shapes on any plate
    relief: float = 0.0
    stations: Stations = field(init=False)
    images: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.stations = Stations(np.zeros(3), np.array([self.base, 0.0, self.dh]))
        self.relief = self.relief or self.pitch_mm / 0.075
        self.clean: dict[str, np.ndarray] = {}
        self.m = {s: rotation(*np.radians(a)) for s, a in self.angles_deg.items()}
        self.u0, self.v0 = (self.width - 1) / 2.0, (self.height - 1) / 2.0
        rng = np.random.default_rng(self.seed)
        # Texture cells about two pixel footprints at mid-distance: sharp, never aliased.
        self.cell = 2.0 * self.pitch_mm / self.f * 2000.0
        self.e_lo, self.h_lo = -1600.0, H_FOOT - 20.0
        ne = int(3600.0 / self.cell) + 2
        nh = int(720.0 / self.cell) + 2
        fine = ndimage.gaussian_filter(rng.normal(size=(nh, ne)), 1.0)
        coarse = ndimage.gaussian_filter(rng.normal(size=(nh, ne)), 6.0)
        tex = fine / fine.std() + 0.6 * coarse / coarse.std()
        self.texture = 128.0 + self.contrast * tex / tex.std()

    # -- geometry ---------------------------------------------------------------------------
    def to_mm(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return (u - self.u0) * self.pitch_mm, (self.v0 - v) * self.pitch_mm

    def to_px(self, x: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return x / self.pitch_mm + self.u0, self.v0 - z / self.pitch_mm

    def ray(self, st: str, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Apparent ray directions (n, 3) through pixels (u, v) of plate ``st``."""
        x, z = self.to_mm(np.asarray(u, float), np.asarray(v, float))
        cam = np.stack([x, np.full_like(x, self.f), z], axis=-1)
        return cam @ self.m[st]

    def hit(self, st: str, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """True points (n, 3) where apparent rays ``d`` of ``st`` meet the hill, and a kind per
        ray: 0 hill, 1 lake, 2 sky."""
        s = self.stations[st]
        r = np.hypot(d[:, 0], d[:, 1])
        t = (N_FOOT + 500.0 - s[1]) / np.maximum(d[:, 1], 1e-6)
        c = self.stations.c
        for _ in range(12):
            e, n = s[0] + t * d[:, 0], s[1] + t * d[:, 1]
            h = s[2] + t * d[:, 2] + c(t * r)
            b, be, bh = _bumps(e, h, self.relief)
            g = N_FOOT + SLOPE * (h - H_FOOT) + b
            dh_dt = d[:, 2] + 2.0 * c(t * r) / np.maximum(t, 1e-9)
            fp = d[:, 1] - be * d[:, 0] - (SLOPE + bh) * dh_dt
            with np.errstate(divide="ignore", invalid="ignore"):
                step = (n - g) / fp
            t = np.clip(t - np.nan_to_num(step), 1.0, 2.0e4)
        e, n = s[0] + t * d[:, 0], s[1] + t * d[:, 1]
        h = s[2] + t * d[:, 2] + c(t * r)
        b, _, _ = _bumps(e, h, self.relief)
        miss = np.abs(n - (N_FOOT + SLOPE * (h - H_FOOT) + b)) > 0.01
        kind = np.where(h < H_FOOT, 1, np.where(miss | (n > N_CREST), 2, 0))
        return np.column_stack([e, n, h]), kind

    def project(self, st: str, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pixels (u, v) of true points p (n, 3) on plate ``st`` (apparent, c(D) lower), and
        whether they are in front of the camera."""
        rel = p - self.stations[st]
        rel[:, 2] -= self.stations.c(np.hypot(rel[:, 0], rel[:, 1]))
        cam = rel @ self.m[st].T
        with np.errstate(divide="ignore", invalid="ignore"):
            u, v = self.to_px(self.f * cam[:, 0] / cam[:, 1], self.f * cam[:, 2] / cam[:, 1])
        return u, v, cam[:, 1] > 0

    def correspondence(self, src: str, u: np.ndarray, v: np.ndarray, margin: float = 0.0
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Target pixels of source pixels (u, v) (n,) and whether the target plate sees the same
        point: on the hill, in front, within ``margin`` px of the plate's edge and not hidden."""
        dst = other(src)
        p, kind = self.hit(src, self.ray(src, u, v))
        ut, vt, ahead = self.project(dst, p)
        inside = ((ut >= margin) & (vt >= margin) & (ut <= self.width - 1 - margin)
                  & (vt <= self.height - 1 - margin))
        q, kind_t = self.hit(dst, self.ray(dst, np.where(inside, ut, self.u0),
                                           np.where(inside, vt, self.v0)))
        seen = (kind == 0) & ahead & inside & (kind_t == 0) & (np.linalg.norm(q - p, axis=1)
                                                               < 0.5)
        return ut, vt, seen

    # -- pictures ---------------------------------------------------------------------------
    def render(self, supersample: int = 2) -> dict[str, np.ndarray]:
        """Both plates as float grey images (height, width); ``supersample``² rays a pixel."""
        rng = np.random.default_rng(self.seed + 1)
        k = supersample
        offs = (np.arange(k) + 0.5) / k - 0.5
        for st in ("L", "R"):
            acc = np.zeros((self.height, self.width))
            vv, uu = np.mgrid[0:self.height, 0:self.width].astype(float)
            for ov in offs:
                for ou in offs:
                    d = self.ray(st, (uu + ou).ravel(), (vv + ov).ravel())
                    p, kind = self.hit(st, d)
                    ci = (p[:, 2] - self.h_lo) / self.cell
                    cj = (p[:, 0] - self.e_lo) / self.cell
                    g = ndimage.map_coordinates(self.texture, [ci, cj], order=1, mode="reflect")
                    g = np.where(kind == 0, g, np.where(kind == 1, LAKE, SKY))
                    acc += g.reshape(self.height, self.width)
            self.clean[st] = ndimage.gaussian_filter(acc / (k * k), self.blur_px)
        return self.add_noise(rng)

    def add_noise(self, rng: np.random.Generator) -> dict[str, np.ndarray]:
        """New white noise on the rendered plates (a Monte Carlo run: the scene stays)."""
        self.images = {st: img + rng.normal(0.0, self.noise, img.shape)
                       for st, img in self.clean.items()}
        return self.images

    def directions(self, st: str, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """λ, β (degrees) of true points p (n, 3) from station ``st`` (§10: c(D) lower)."""
        rel = p - self.stations[st]
        dist = np.hypot(rel[:, 0], rel[:, 1])
        lam = np.degrees(np.arctan2(rel[:, 0], rel[:, 1])) % 360.0
        beta = np.degrees(np.arctan((rel[:, 2] - self.stations.c(dist)) / dist))
        return lam, beta


def hill_pixels(scene: Scene, st: str, n: int, rng: np.random.Generator, margin: float = 30.0
                ) -> tuple[np.ndarray, np.ndarray]:
    """``n`` random source pixels on the hill (uniform over the plate, at least ``margin`` px
    from its edges), with sub-pixel positions."""
    out_u: list[float] = []
    out_v: list[float] = []
    while len(out_u) < n:
        u = rng.uniform(margin, scene.width - 1 - margin, 4 * n)
        v = rng.uniform(margin, scene.height - 1 - margin, 4 * n)
        _, kind = scene.hit(st, scene.ray(st, u, v))
        keep = kind == 0
        out_u += u[keep].tolist()
        out_v += v[keep].tolist()
    return np.array(out_u[:n]), np.array(out_v[:n])


def scene_book(scene: Scene, n_control: int = 10, n_match: int = 20, seed: int = 0,
               click_px: float = 0.1, sigma_dir_arcsec: float = 2.0
               ) -> tuple[FieldBook, dict[str, Any]]:
    """A field book of ``scene``: stations, both plates by pitch, ``n_control`` control points
    (λ, β from both stations, u, v on both plates with ``click_px`` noise) and ``n_match`` new
    points measured on L only, which the right plate sees (``truth``: their exact R pixels).
    The plates' ``scan_S`` are left for the caller to set."""
    rng = np.random.default_rng(seed + 7)
    us, vs = hill_pixels(scene, "L", 6 * (n_control + n_match), rng, margin=40.0)
    ut, vt, seen = scene.correspondence("L", us, vs, margin=40.0)
    us, vs, ut, vt = us[seen], vs[seen], ut[seen], vt[seen]
    if len(us) < n_control + n_match:
        raise ValueError("the scene shows too few points on both plates")
    p, _ = scene.hit("L", scene.ray("L", us, vs))
    rows: dict[str, dict[str, list]] = {s: {c: [] for c in ("point", "lam", "beta", "u", "v")}
                                        for s in ("L", "R")}
    for k in range(n_control):
        name = f"C{k + 1}"
        for s, (u, v) in (("L", (us[k], vs[k])), ("R", (ut[k], vt[k]))):
            lam, beta = scene.directions(s, p[k:k + 1])
            noise = rng.normal(0.0, sigma_dir_arcsec / 3600.0, 2)
            rows[s]["point"].append(name)
            rows[s]["lam"].append(f"{(lam[0] + noise[0]) % 360.0:.7f}")
            rows[s]["beta"].append(f"{beta[0] + noise[1]:.7f}")
            rows[s]["u"].append(f"{u + rng.normal(0.0, click_px):.3f}")
            rows[s]["v"].append(f"{v + rng.normal(0.0, click_px):.3f}")
    truth = {}
    for k in range(n_control, n_control + n_match):
        name = f"P{k - n_control + 1}"
        rows["L"]["point"].append(name)
        rows["L"]["lam"].append("")
        rows["L"]["beta"].append("")
        rows["L"]["u"].append(f"{us[k]:.3f}")
        rows["L"]["v"].append(f"{vs[k]:.3f}")
        # the truth of the click as written (to a thousandth of a pixel)
        u3, v3 = round(float(us[k]), 3), round(float(vs[k]), 3)
        tu, tv, _ = scene.correspondence("L", np.array([u3]), np.array([v3]))
        truth[name] = (float(tu[0]), float(tv[0]))
    tables = {}
    for s in ("L", "R"):
        n = len(rows[s]["point"])
        tables[s] = BookRows({"point": rows[s]["point"], "lam": rows[s]["lam"],
                           "beta": rows[s]["beta"], "x": [""] * n, "z": [""] * n,
                           "use": [True] * n, "u": rows[s]["u"], "v": rows[s]["v"]})
    plates = {s: PlateSetup(None, "pitch", scene.pitch_mm, (scene.u0, scene.v0))
              for s in ("L", "R")}
    ob = ObjectBook()
    ob.keys = {f"station_{s}": " ".join(f"{c:.4f}" for c in scene.stations[s])
               for s in ("L", "R")}
    settings = Settings(base_azimuth=90.0, sigma_xz_um=round(max(click_px * scene.pitch_mm
                                                                 * 1000.0, 0.1), 1),
                        sigma_dir_arcsec=sigma_dir_arcsec)
    fb = FieldBook(tables, {"L": scene.f, "R": scene.f}, settings,
                   {"name": f"Synthetic terrain (seed {scene.seed})"}, {"base_azimuth"},
                   plates=plates, objects=ob)
    return fb, {"points": truth}


def write_scene(scene: Scene, fb: FieldBook, folder: StrPath, name: str = "terrain"
                ) -> Path:
    """The rendered plates as 8-bit PNG scans beside the book, named in it (relative), and the
    book as CSV; returns the book's path."""
    from PIL import Image

    from core.run import io

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for st, img in scene.images.items():
        file = f"{name}_{st}.png"
        Image.fromarray(np.clip(np.round(img), 0, 255).astype(np.uint8)).save(folder / file)
        fb.plates[st].scan = file
    path = folder / f"{name}.csv"
    io.write_csv(fb, path)
    return path
