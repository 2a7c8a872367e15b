"""A small textured hillside seen from both ends of a 250 m base, and its truth, for the
surface's tests and benchmark: ``tests.synthetic.synth_match.Scene`` at the benchmark's
0.075 mm pixels (the same texture and relief a pixel), its true height at any E, N, and which
cells both plates really see (on the hill, not hidden, on both plates)."""

from __future__ import annotations

import functools

import numpy as np

from tests.synthetic.synth_match import H_FOOT, N_CREST, N_FOOT, SLOPE, Scene, _bumps, scene_book


def scene(width: int = 480, height: int = 348, seed: int = 3) -> Scene:
    sc = Scene(width=width, height=height, pitch_mm=0.075, seed=seed)
    sc.render()
    return sc


def book(sc: Scene, n_control: int = 12):
    fb, _ = scene_book(sc, n_control=n_control, n_match=0, seed=sc.seed)
    return fb


def true_height(sc: Scene, e: np.ndarray, n: np.ndarray) -> np.ndarray:
    """H of the hillside at E, N: N = N_FOOT + SLOPE·(H − H_FOOT) + bumps(E, H), by Newton."""
    h = (np.asarray(n, float) - N_FOOT) / SLOPE + H_FOOT
    for _ in range(30):
        b, _, bh = _bumps(e, h, sc.relief)
        h = h - (N_FOOT + SLOPE * (h - H_FOOT) + b - n) / (SLOPE + bh)
    return h


def seen_by_both(sc: Scene, e: np.ndarray, n: np.ndarray, margin: float = 8.0) -> np.ndarray:
    """Whether the hill's point at each E, N is on both plates (``margin`` px inside), in
    front of both cameras and hidden from neither."""
    shape = np.shape(e)
    e, n = np.ravel(e).astype(float), np.ravel(n).astype(float)
    h = true_height(sc, e, n)
    p = np.column_stack([e, n, h])
    ok = (n > N_FOOT) & (n < N_CREST) & (h > H_FOOT)
    for st in ("L", "R"):
        u, v, ahead = sc.project(st, p)
        inside = ahead & (u >= margin) & (v >= margin) & (u <= sc.width - 1 - margin) \
            & (v <= sc.height - 1 - margin)
        q, kind = sc.hit(st, sc.ray(st, np.where(inside, u, sc.u0), np.where(inside, v, sc.v0)))
        ok &= inside & (kind == 0) & (np.linalg.norm(q - p, axis=1) < 0.5)
    return ok.reshape(shape)


def nmad(x: np.ndarray) -> float:
    x = np.asarray(x, float)
    return float(1.4826 * np.median(np.abs(x - np.median(x))))


@functools.cache
def rendered() -> Scene:
    """The tests' hillside, rendered once a process."""
    return scene()


def apart_book(width: int = 480, height: int = 348, n_control: int = 8):
    """A book of two plates that look away from each other (L 30° left, R 30° right of the
    hill): each oriented from its own control points, with almost nothing in common."""
    from core.book.fieldbook import FieldBook, Settings
    from core.book.plate import PlateSetup
    from core.book.rows import BookRows
    from core.book.stations import ObjectBook
    from tests.synthetic.synth_match import hill_pixels

    sc = Scene(width=width, height=height, pitch_mm=0.075,
               angles_deg={"L": (-30.0, 4.0, 0.0), "R": (30.0, 4.0, 0.0)})
    rng = np.random.default_rng(5)
    tables = {}
    for st in ("L", "R"):
        u, v = hill_pixels(sc, st, n_control, rng, margin=30.0)
        p, _ = sc.hit(st, sc.ray(st, u, v))
        lam, beta = sc.directions(st, p)
        tables[st] = BookRows({"point": [f"{st}{k}" for k in range(n_control)],
                            "lam": [f"{x:.7f}" for x in lam], "beta": [f"{x:.7f}" for x in beta],
                            "x": [""] * n_control, "z": [""] * n_control,
                            "use": [True] * n_control, "u": [f"{x:.3f}" for x in u],
                            "v": [f"{x:.3f}" for x in v]})
    plates = {s: PlateSetup(None, "pitch", sc.pitch_mm, (sc.u0, sc.v0)) for s in ("L", "R")}
    ob = ObjectBook()
    ob.keys = {f"station_{s}": " ".join(f"{c:.4f}" for c in sc.stations[s]) for s in ("L", "R")}
    settings = Settings(base_azimuth=90.0, sigma_xz_um=7.5, sigma_dir_arcsec=2.0)
    return FieldBook(tables, {"L": sc.f, "R": sc.f}, settings, {"name": "apart"},
                     {"base_azimuth"}, plates=plates, objects=ob)
