"""Seeded stereo pairs with stations, control points by coordinates and new points (§10).

The scene: two stations at the ends of a base in a local E, N, H frame, cameras looking across
the base (small skew, tilt and swing), object points at 1–3 km. Each image sees a point where the
earth's curvature and refraction put it, c(D) lower (the same model that turns coordinates into
λ, β), so a curvature-on book is consistent. Nothing here is used by the solver.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from core.base.angles import wrap360
from core.base.vocab import DEFAULT_FOCAL, PLATE_MM, RHO, STATIONS, Model
from core.book.fieldbook import FieldBook, Settings
from core.book.rows import BookRows
from core.book.stations import ObjectBook, Stations, directions_from
from core.photo import geometry as g
from tests.synthetic.synth import points_on_both

PLATE = PLATE_MM


def scene(seed: int = 0, n: int = 16, base: float = 250.0, base_azimuth: float = 63.0,
          distance: tuple[float, float] = (1000.0, 3000.0), f: float = DEFAULT_FOCAL,
          left: Sequence[float] = (5200.0, 7400.0, 312.0), dh: float = 4.5,
          angles: dict[str, tuple[float, float, float]] | None = None, curvature: bool = True,
          k: float = 0.13) -> tuple[np.ndarray, Stations, dict[str, tuple[float, float, float]],
                                    dict[str, np.ndarray]]:
    """True points (n, 3), the stations and the angles (degrees, object frame) of both images,
    and their rotations (3, 3) by station."""
    rng = np.random.default_rng(seed)
    t = math.radians(base_azimuth)
    sl = np.array(left, float)
    sr = sl + np.array([base * math.sin(t), base * math.cos(t), dh])
    st = Stations(sl, sr, curvature, k)
    normal = base_azimuth - 90.0
    table = angles or {"L": (4.0, 0.35, -0.12), "R": (-3.0, 0.20, 0.08)}
    ang = {s: (normal + a, w, kk) for s, (a, w, kk) in table.items()}
    m = {s: g.rotation(*np.radians(ang[s])) for s in STATIONS}

    def draw() -> np.ndarray | None:
        x = rng.uniform(-PLATE[0] / 2 * 0.85, PLATE[0] / 2 * 0.85)
        z = rng.uniform(-PLATE[1] / 2 * 0.6, PLATE[1] / 2 * 0.6)
        ray = np.array([x, f, z]) @ m["L"]
        d = rng.uniform(*distance)
        app = sl + ray / np.linalg.norm(ray[:2]) * d
        p = app + np.array([0.0, 0.0, float(st.c(d))])
        if (m["R"] @ (p - st["R"]))[1] <= 0:  # behind the right camera: no image of it
            return None
        xr, zr = image_of(p, "R", st, m["R"], f)
        on_plate = abs(xr) < PLATE[0] / 2 * 0.95 and abs(zr) < PLATE[1] / 2 * 0.95
        return p if on_plate else None

    return points_on_both(n, draw), st, ang, m


def image_of(p: np.ndarray, s: str, st: Stations, m: np.ndarray, f: float
             ) -> tuple[Any, Any]:
    """x, z (mm) of points p (n, 3) or (3,) as image s (rotation m (3, 3)) sees them (apparent,
    c(D) lower): two floats for one point, else two arrays (n,)."""
    p = np.atleast_2d(p)
    rel = p - st[s]
    rel = rel - np.column_stack([np.zeros((len(p), 2)), st.c(np.hypot(rel[:, 0], rel[:, 1]))])
    cam = rel @ m.T
    x, z = f * cam[:, 0] / cam[:, 1], f * cam[:, 2] / cam[:, 1]
    return (x[0], z[0]) if len(x) == 1 else (x, z)


def objects_pair(seed: int = 0, n_dir: int = 8, n_coord: int = 3, n_new: int = 5,
                 sigma_xz_um: float = 5.0, sigma_dir_arcsec: float = 3.0, by_base: bool = False,
                 curvature: bool = True, **kw: Any) -> tuple[FieldBook, dict[str, Any]]:
    """A field book: ``n_dir`` control points by λ, β on both stations, ``n_coord`` by coordinates
    only (E, N, H, λ, β computed), ``n_new`` new points (x, z only); and its truth."""
    n = n_dir + n_coord + n_new
    pts, st, ang, m = scene(seed, n, curvature=curvature, **kw)
    rng = np.random.default_rng(seed + 1000)
    f = DEFAULT_FOCAL
    names = [f"C{i + 1}" for i in range(n_dir)] + [f"K{i + 1}" for i in range(n_coord)] \
        + [f"P{i + 1}" for i in range(n_new)]
    tables = {}
    for s in STATIONS:
        lam, beta = directions_from(st[s], pts, st)
        x, z = image_of(pts, s, st, m[s], f)
        lam = wrap360(lam + rng.normal(0, sigma_dir_arcsec / 3600.0, n))
        beta = beta + rng.normal(0, sigma_dir_arcsec / 3600.0, n)
        x = x + rng.normal(0, sigma_xz_um / 1000.0, n)
        z = z + rng.normal(0, sigma_xz_um / 1000.0, n)
        lam_t = [f"{v:.7f}" if i < n_dir else "" for i, v in enumerate(lam)]
        beta_t = [f"{v:.7f}" if i < n_dir else "" for i, v in enumerate(beta)]
        tables[s] = BookRows({
            "point": list(names), "lam": lam_t, "beta": beta_t,
            "x": [f"{v:.4f}" for v in x], "z": [f"{v:.4f}" for v in z], "use": [True] * n})
    # With the base by length and azimuth, L stands at 0, 0, 0: so do the coordinates.
    coord = pts[n_dir:n_dir + n_coord] - (st.L if by_base else 0.0)
    ob = ObjectBook()
    ob.table = BookRows({"point": list(names[n_dir:n_dir + n_coord]),
                      **{c: [f"{v:.4f}" for v in coord[:, j]] for j, c in enumerate("ENH")}})
    theta_b = st.base_azimuth
    if by_base:
        d = st.R - st.L
        ob.keys = {"base_length": f"{math.hypot(d[0], d[1]):.4f}", "base_dh": f"{d[2]:.4f}"}
    else:
        ob.keys = {"station_L": " ".join(f"{v:.4f}" for v in st.L),
                   "station_R": " ".join(f"{v:.4f}" for v in st.R)}
    if not curvature:
        ob.keys["curvature"] = "off"
    # As tests.synthetic.synth does: the a-priori σ the unweighted adjustment sees is the
    # plate's noise and the theodolite's carried onto the plate (f·σ_dir); the intersection uses
    # the same σ.
    seen = math.hypot(sigma_xz_um, f * sigma_dir_arcsec / RHO * 1000)
    settings = Settings(model=Model.GENERAL, base_azimuth=round(theta_b, 10),
                        sigma_xz_um=round(max(seen, 0.1), 1), sigma_dir_arcsec=sigma_dir_arcsec)
    fb = FieldBook(tables, {"L": f, "R": f}, settings,
                   {"name": f"Synthetic survey (seed {seed})", "operator": "synthetic",
                    "camera": "Zeiss Photheo 19/1318"}, {"base_azimuth"}, objects=ob)
    truth = {"points": {nm: pts[i].tolist() for i, nm in enumerate(names)},
             "stations": {"L": st.L.tolist(), "R": st.R.tolist()},
             "images": {s: {"alpha_deg": float(wrap360(a)), "omega_deg": w, "kappa_deg": kk}
                        for s, (a, w, kk) in ang.items()},
             "kinds": {nm: ("new" if nm.startswith("P") else "control") for nm in names}}
    return fb, truth
