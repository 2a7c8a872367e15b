"""Seeded synthetic field books with a known truth, for samples, tests and benchmarks.

The scene is a real phototheodolite one: a camera at each end of a base, points of the object in
front, their directions measured by a theodolite (with its noise) and their images measured on the
plates (with theirs). Nothing here is used by the solver.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from core.base.angles import format_dms, wrap360
from core.base.errors import PhotoTheoError
from core.base.vocab import DEFAULT_FOCAL, PLATE_MM, RHO, Model, coerce
from core.book.fieldbook import FieldBook, Settings, table_from_values
from core.photo import geometry as g

PLATE = PLATE_MM  # the default plate, x by z, mm
MAX_TRIES = 1000  # draws per wanted point before a scene is called impossible


class ImpossibleScene(PhotoTheoError, ValueError):
    """The truth asked for puts (almost) no point on both plates: no scene can be drawn."""


def points_on_both(n: int, draw: Callable[[], np.ndarray | None]) -> np.ndarray:
    """(n, 3) points, each from ``draw()`` (None: that draw missed a plate), in at most
    ``MAX_TRIES · n`` draws — an impossible truth raises ``ImpossibleScene``, never loops."""
    pts: list[np.ndarray] = []
    tries = MAX_TRIES * max(n, 1)
    for _ in range(tries):
        if len(pts) >= n:
            break
        p = draw()
        if p is not None:
            pts.append(p)
    if len(pts) < n:
        raise ImpossibleScene(f"only {len(pts)} of {n} points fall on both plates in {tries} "
                              f"tries: the two images hardly overlap")
    return np.array(pts, dtype=float).reshape(n, 3)


def image_directions(rng: np.random.Generator, n: int, alpha: float, omega: float, kappa: float,
                     f: float = DEFAULT_FOCAL, plate: tuple[float, float] = PLATE,
                     margin: float = 0.9) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """λ, β (degrees) of ``n`` rays through random points of the plate, and their x, z (mm):
    four arrays of shape (n,); the angles α, ω, κ in radians."""
    x = rng.uniform(-plate[0] / 2 * margin, plate[0] / 2 * margin, n)
    z = rng.uniform(-plate[1] / 2 * margin, plate[1] / 2 * margin, n)
    m = g.rotation(alpha, omega, kappa)
    d = np.column_stack([x, np.full(n, f), z]) @ m  # camera ray back into the object frame
    lam = np.degrees(np.arctan2(d[:, 0], d[:, 1]))
    beta = np.degrees(np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])))
    return wrap360(lam), beta, x, z


def synthetic_image(seed: int, n: int = 12, alpha_deg: float | None = None,
                    omega_deg: float | None = None, kappa_deg: float | None = None,
                    f: float = DEFAULT_FOCAL, sigma_xz_um: float = 5.0,
                    sigma_dir_arcsec: float = 3.0
                    ) -> tuple[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], dict]:
    """One image's arrays (λ, β in degrees; x, z in mm; each (n,)) and its truth (degrees)."""
    rng = np.random.default_rng(seed)
    alpha = rng.uniform(0, 360) if alpha_deg is None else alpha_deg
    omega = rng.uniform(-2, 2) if omega_deg is None else omega_deg
    kappa = rng.uniform(-1, 1) if kappa_deg is None else kappa_deg
    lam, beta, x, z = image_directions(rng, n, math.radians(alpha), math.radians(omega),
                                       math.radians(kappa), f)
    lam = lam + rng.normal(0, sigma_dir_arcsec / 3600.0, n)
    beta = beta + rng.normal(0, sigma_dir_arcsec / 3600.0, n)
    x = x + rng.normal(0, sigma_xz_um / 1000.0, n)
    z = z + rng.normal(0, sigma_xz_um / 1000.0, n)
    return (lam, beta, x, z), {"alpha": alpha, "omega": omega, "kappa": kappa}


_TRUTH = {  # skew and tilt per model, degrees, relative to the normal to the base
    "general": {"L": (4.0, 0.35, -0.12), "R": (-3.0, 0.20, 0.08)},
    "convergent": {"L": (12.0, 0.0, 0.0), "R": (-11.0, 0.0, 0.0)},
    "uniform": {"L": (15.0, 0.0, 0.0), "R": (15.0, 0.0, 0.0)},
}


def synthetic_pair(seed: int = 0, n: int = 12, model: str = Model.GENERAL,
                   f: tuple[float, float] = (DEFAULT_FOCAL, DEFAULT_FOCAL), base: float = 60.0,
                   base_azimuth: float | None = None,
                   distance: tuple[float, float] = (150.0, 800.0), sigma_xz_um: float = 5.0,
                   sigma_dir_arcsec: float = 3.0,
                   truth: dict[str, tuple[float, float, float]] | None = None, dms: bool = True,
                   exact_out: dict | None = None) -> tuple[FieldBook, dict]:
    """A two-station field book from a scene with known truth, and that truth; ``exact_out``,
    if given, receives per station the exact (noise-free) x, z of the points.

    Points are picked on the left plate at random distances and kept only where they fall on the
    right plate too, so every point is on both images, as in a real stereo pair.
    """
    rng = np.random.default_rng(seed)
    theta_b = float(rng.uniform(0, 360) if base_azimuth is None else base_azimuth)
    normal = theta_b - 90.0
    table = truth or _TRUTH[model]
    angles = {s: (normal + a, w, k) for s, (a, w, k) in table.items()}
    fl = {"L": float(f[0]), "R": float(f[1])}
    ml = g.rotation(*np.radians(angles["L"]))
    mr = g.rotation(*np.radians(angles["R"]))
    b = np.radians(theta_b)
    sta = {"L": np.zeros(3), "R": base * np.array([math.sin(b), math.cos(b), 0.0])}

    def draw() -> np.ndarray | None:
        x = rng.uniform(-PLATE[0] / 2 * 0.85, PLATE[0] / 2 * 0.85)
        z = rng.uniform(-PLATE[1] / 2 * 0.8, PLATE[1] / 2 * 0.8)
        ray = np.array([x, fl["L"], z]) @ ml
        point = ray / np.linalg.norm(ray[:2]) * rng.uniform(*distance)
        cam = mr @ (point - sta["R"])
        if cam[1] <= 0:
            return None
        xr, zr = fl["R"] * cam[0] / cam[1], fl["R"] * cam[2] / cam[1]
        on_plate = abs(xr) < PLATE[0] / 2 * 0.95 and abs(zr) < PLATE[1] / 2 * 0.95
        return point if on_plate else None

    pts = points_on_both(n, draw)
    exact = {} if exact_out is None else exact_out
    names = [str(i + 1) for i in range(n)]
    stations = {}
    fmt = (lambda a: format_dms(a, 1, ascii=True)) if dms else (lambda a: f"{a:.6f}")
    for s, m in (("L", ml), ("R", mr)):
        rel = pts - sta[s]
        lam = np.degrees(np.arctan2(rel[:, 0], rel[:, 1]))
        beta = np.degrees(np.arctan2(rel[:, 2], np.hypot(rel[:, 0], rel[:, 1])))
        cam = rel @ m.T
        x, z = fl[s] * cam[:, 0] / cam[:, 1], fl[s] * cam[:, 2] / cam[:, 1]
        exact[s] = (x.copy(), z.copy())
        lam_n = wrap360(lam + rng.normal(0, sigma_dir_arcsec / 3600.0, n))
        beta_n = beta + rng.normal(0, sigma_dir_arcsec / 3600.0, n)
        x_n = x + rng.normal(0, sigma_xz_um / 1000.0, n)
        z_n = z + rng.normal(0, sigma_xz_um / 1000.0, n)
        stations[s] = table_from_values(names, lam_n, beta_n, x_n, z_n, angle_fmt=fmt)
    # The a-priori σ of an image coordinate, as the unweighted adjustment sees it: the plate's own
    # noise and the theodolite's, carried onto the plate by f (about f·σ_dir near the centre).
    seen = math.hypot(sigma_xz_um, np.mean(list(fl.values())) * sigma_dir_arcsec / RHO * 1000)
    settings = Settings(model=coerce(Model, model), base_azimuth=theta_b,
                        sigma_xz_um=round(max(seen, 1.0), 1), sigma_dir_arcsec=sigma_dir_arcsec)
    fb = FieldBook(stations, fl, settings,
                   {"name": f"Synthetic {model} pair (seed {seed})", "operator": "synthetic",
                    "date": "", "camera": "Zeiss Photheo 19/1318"})
    truth_out = {"seed": seed, "model": model, "base_azimuth_deg": theta_b, "base_m": base,
                 "sigma_xz_um": sigma_xz_um, "sigma_dir_arcsec": sigma_dir_arcsec,
                 "focal_mm": fl,
                 "images": {s: {"alpha_deg": float(wrap360(a)), "omega_deg": w, "kappa_deg": k}
                            for s, (a, w, k) in angles.items()},
                 "distances_m": np.linalg.norm(pts[:, :2], axis=1).round(1).tolist()}
    return fb, truth_out
