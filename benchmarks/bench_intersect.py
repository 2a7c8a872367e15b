"""Forward intersection speed (§10), as a ratio against scipy's least_squares per point.

    python benchmarks/bench_intersect.py [--repeat N] [--points N]

PhotoTheo intersects all points in one vectorised batch (midpoint start, Gauss–Newton on the four
image coordinates, every 3×3 normal matrix solved at once), then the covariances Σ_image and
Σ_total and the plan ellipses. The peer is what one would write without it: scipy's
``least_squares`` point by point on the same residuals (from the same midpoint start), timed on
a subset and scaled to the same number of points. Both reach the same coordinates (printed).
Each figure is the best of several runs (the least disturbed by other work on the machine).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from core.photo import intersect as ix  # noqa: E402
from tests.synthetic.synth_objects import scene  # noqa: E402

F = 190.0


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--points", type=int, default=10_000)
    args = ap.parse_args()
    n = args.points
    pts, st, ang, m = scene(3, 200, curvature=False)
    rng = np.random.default_rng(4)
    pts = pts[rng.integers(0, len(pts), n)] + rng.normal(0, 20.0, (n, 3))
    obs = np.empty((n, 4))
    for j, s in enumerate(("L", "R")):
        x, z, _ = ix.project(m[s], F, st[s], pts)
        obs[:, 2 * j] = x + rng.normal(0, 0.005, n)
        obs[:, 2 * j + 1] = z + rng.normal(0, 0.005, n)
    theta = {s: np.radians(ang[s]) for s in ("L", "R")}
    cov6 = np.diag([5e-6 ** 2] * 6)

    def ours():
        res = ix.intersect(st.L, m["L"], F, st.R, m["R"], F, obs)
        return res

    def ours_all():
        res = ours()
        b = np.zeros((n, 4, 6))
        b[:, 0:2, 0:3] = ix.image_design(theta["L"], F, st.L, res.p)
        b[:, 2:4, 3:6] = ix.image_design(theta["R"], F, st.R, res.p)
        _, tot = ix.covariances(res.a, 0.005, b, cov6)
        ix.ellipse(tot)

    def peer_one(o):
        rl, rr = ix.rays(m["L"], F, o[:1], o[1:2]), ix.rays(m["R"], F, o[2:3], o[3:4])
        p0, _, _ = ix.midpoint(st.L, rl, st.R, rr)

        def fun(p):
            p = p[None]
            xl, zl, _ = ix.project(m["L"], F, st.L, p)
            xr, zr, _ = ix.project(m["R"], F, st.R, p)
            return np.concatenate([xl, zl, xr, zr]) - o

        return least_squares(fun, p0[0], method="lm", xtol=1e-12).x

    sub = min(n, 300)
    t_ours = best(ours, args.repeat)
    t_all = best(ours_all, args.repeat)
    t_peer = best(lambda: [peer_one(o) for o in obs[:sub]], max(2, args.repeat // 3)) * n / sub
    got = ours().p[:sub]
    ref = np.array([peer_one(o) for o in obs[:sub]])
    print(f"forward intersection, {n} points at 1–3 km (base {st.base:.0f} m)")
    print(f"  phototheo intersect (vectorised)        {t_ours * 1e3:8.2f} ms   "
          f"{t_ours / n * 1e6:6.2f} µs/point")
    print(f"  … with Σ_image, Σ_total and ellipses    {t_all * 1e3:8.2f} ms   "
          f"{t_all / n * 1e6:6.2f} µs/point")
    print(f"  least_squares per point (x{n // sub} of {sub})  {t_peer * 1e3:8.1f} ms   "
          f"{t_peer / n * 1e6:6.1f} µs/point   ratio {t_peer / t_ours:6.0f}x")
    print(f"  coordinates agree with least_squares to {np.abs(got - ref).max():.1e} m")
    print(f"  goal < 50 ms for 10 000 points: {'met' if t_ours < 0.05 else 'NOT met'}")


if __name__ == "__main__":
    main()
