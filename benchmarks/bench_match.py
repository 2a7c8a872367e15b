"""Matching a point of one plate on the other (§13) against the truth of a rendered terrain.

    python benchmarks/bench_match.py [--seeds 5 6] [--points 200] [--mc 20] [--supersample 2]

Per seed: a hillside from 1 to 3 km (tests.synthetic.synth_match: base 250 m, f 190 mm, plates of
2400 × 1740 px at 0.075 mm, 4.2 Mpx; blur 0.7 px, white noise 1.5 grey values on a texture of
σ 30) is rendered through both cameras, oriented by 12 control points (λ, β with 2″, clicks
with 0.1 px), and ``--points`` new points measured on L — each seen by R, not hidden, at
least 40 px inside both plates — are matched on R by ``core.run.match_book.match_book``. For every
point the exact R pixel of its L click is known. Reported: the share matched, the RMS and the
share over 1 px of the matched against the truth, the time per point (orientation, search,
correlation and LSM; the scans are in memory), and in the same run correlation alone (integer
peak, a parabola through its neighbours, the click's offset mapped by the same affine start).
Then a Monte Carlo run: the same scene with ``--mc`` new noise realisations, the matched points
matched again, the scatter of their positions against LSM's σ_u, σ_v.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from core.photo.match_point import MATCHED  # noqa: E402
from core.run.match_book import match_book  # noqa: E402
from tests.synthetic.synth_match import Scene, scene_book  # noqa: E402

WIDTH, HEIGHT, PITCH = 2400, 1740, 0.075


def _errors(matches, truth, which):
    out = []
    for m in matches:
        tu, tv = truth["points"][m.point]
        u, v = which(m)
        out.append(math.hypot(u - tu, v - tv))
    return np.array(out)


def _restricted(fb, names):
    """The book with only the control points and ``names`` on L."""
    out = fb.copy()
    t = out.stations["L"]
    out.stations["L"] = t.take([i for i, p in enumerate(t["point"])
                                if p.startswith("C") or p in names])
    return out


def run_seed(seed: int, n: int, mc: int, supersample: int) -> dict:
    t0 = time.perf_counter()
    scene = Scene(width=WIDTH, height=HEIGHT, pitch_mm=PITCH, seed=seed)
    scene.render(supersample)
    render_s = time.perf_counter() - t0
    fb, truth = scene_book(scene, 12, n, seed=seed)
    t0 = time.perf_counter()
    matches = match_book(fb, scene.images)
    per_point_ms = (time.perf_counter() - t0) / len(matches) * 1000.0
    ok = [m for m in matches if m.status == MATCHED]
    err = _errors(ok, truth, lambda m: (m.u, m.v))
    with_ncc = [m for m in matches if m.detail is not None
                and np.isfinite(m.detail.ncc_uv[0])]
    ncc_all = _errors(with_ncc, truth, lambda m: m.detail.ncc_uv)
    ncc_ok = _errors(ok, truth, lambda m: m.detail.ncc_uv)
    statuses: dict[str, int] = {}
    for m in matches:
        statuses[m.status] = statuses.get(m.status, 0) + 1
    out = {"seed": seed, "points": len(matches), "render_s": round(render_s, 1),
           "statuses": statuses, "matched_share": len(ok) / len(matches),
           "rms_px": float(np.sqrt((err ** 2).mean())), "max_px": float(err.max()),
           "over_1px_share": float((err > 1.0).mean()), "ms_per_point": per_point_ms,
           "median_sigma_u_px": float(np.median([m.sigma_u for m in ok])),
           "median_sigma_v_px": float(np.median([m.sigma_v for m in ok])),
           "ncc_points": len(with_ncc),
           "ncc_rms_px_same_points": float(np.sqrt((ncc_ok ** 2).mean())),
           "ncc_over_1px_share": float((ncc_all > 1.0).mean()),
           "ncc_rms_px_within_1px": float(np.sqrt((ncc_all[ncc_all <= 1.0] ** 2).mean()))}
    if mc:
        out.update(_monte_carlo(scene, fb, [m.point for m in ok[:40]], mc, seed))
    return out


def _monte_carlo(scene: Scene, fb, names: list[str], runs: int, seed: int) -> dict:
    book = _restricted(fb, set(names))
    rng = np.random.default_rng(seed + 99)
    pos: dict[str, list[tuple[float, float]]] = {p: [] for p in names}
    sig: dict[str, list[tuple[float, float]]] = {p: [] for p in names}
    for _ in range(runs):
        images = scene.add_noise(rng)
        for m in match_book(book, images):
            if m.status == MATCHED:
                pos[m.point].append((m.u, m.v))
                sig[m.point].append((m.sigma_u, m.sigma_v))
    ratio_u, ratio_v, kept = [], [], 0
    for p in names:
        if len(pos[p]) >= max(5, runs // 2):
            a, s = np.array(pos[p]), np.array(sig[p])
            ratio_u.append(a[:, 0].std(ddof=1) / s[:, 0].mean())
            ratio_v.append(a[:, 1].std(ddof=1) / s[:, 1].mean())
            kept += 1
    return {"mc_runs": runs, "mc_points": kept,
            "mc_scatter_over_sigma_u": float(np.median(ratio_u)),
            "mc_scatter_over_sigma_v": float(np.median(ratio_v))}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, nargs="+", default=[5, 6])
    ap.add_argument("--points", type=int, default=200)
    ap.add_argument("--mc", type=int, default=20, help="Monte Carlo runs (0: none)")
    ap.add_argument("--supersample", type=int, default=2)
    ap.add_argument("--json", metavar="OUT", help="write the figures here too")
    args = ap.parse_args()
    rows = []
    for seed in args.seeds:
        r = run_seed(seed, args.points, args.mc, args.supersample)
        rows.append(r)
        print(f"seed {seed}: {r['points']} points visible on both plates, rendered in "
              f"{r['render_s']} s; {r['statuses']}")
        print(f"  LSM:         matched {r['matched_share']:.1%}, RMS {r['rms_px']:.3f} px, "
              f"max {r['max_px']:.3f} px, over 1 px {r['over_1px_share']:.1%} of the matched, "
              f"{r['ms_per_point']:.1f} ms a point")
        print(f"  correlation: RMS {r['ncc_rms_px_same_points']:.3f} px on the same points; "
              f"of all {r['ncc_points']} peaks {r['ncc_over_1px_share']:.1%} over 1 px, "
              f"RMS {r['ncc_rms_px_within_1px']:.3f} px of those within")
        print(f"  σ from LSM:  median σ_u {r['median_sigma_u_px']:.3f}, σ_v "
              f"{r['median_sigma_v_px']:.3f} px")
        if "mc_runs" in r:
            print(f"  Monte Carlo: {r['mc_runs']} noise runs, {r['mc_points']} points, "
                  f"scatter / σ median {r['mc_scatter_over_sigma_u']:.2f} (u), "
                  f"{r['mc_scatter_over_sigma_v']:.2f} (v)")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
