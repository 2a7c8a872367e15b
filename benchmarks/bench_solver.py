"""Solver speed, as ratios against scipy.optimize.least_squares run in the same process.

    python benchmarks/bench_solver.py [--repeat N]

1. One image of 12 points (a real field book's size): PhotoTheo's whole ``solve_image`` (closed-
   form start, Gauss–Newton to 1e-10 rad, statistics, per-point table) and its kernel alone
   (start + iteration, what least_squares does) against ``least_squares`` on the same residuals
   started from the truth, once with its default finite-difference Jacobian and once with our
   analytic one. Both reach the same angles (printed).
2. 1 000 / 10 000 / 100 000 points in one image: time and time per point (linear is flat).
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

from core.photo import geometry as g  # noqa: E402
from core.photo.adjust import Block, adjust  # noqa: E402
from core.solve.solver import solve_image  # noqa: E402
from tests.synthetic.synth import synthetic_image  # noqa: E402


def best(fn, repeat, number):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t) / number)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    (lam, beta, x, z), truth = synthetic_image(1, 12, sigma_xz_um=5.0, sigma_dir_arcsec=3.0)
    lr, br, f = np.radians(lam), np.radians(beta), 190.0
    t0 = np.radians([truth["alpha"], truth["omega"], truth["kappa"]])

    def fun(th):
        xx, zz, _ = g.project(th, lr, br, f)
        return np.concatenate([xx - x, zz - z])

    def jac(th):
        xx, zz, y = g.project(th, lr, br, f)
        jx, jz = g.jacobian(th, lr, br, f, xx, zz, y)
        return np.vstack([jx, jz])

    ours = solve_image(lam, beta, x, z, f)
    ref = least_squares(fun, t0, method="lm", xtol=1e-15, ftol=1e-15).x
    agree = np.abs(np.degrees(ref) - [ours.alpha_deg, ours.omega_deg, ours.kappa_deg])
    agree = np.abs((agree + 180) % 360 - 180).max()
    n = 200
    t_ours = best(lambda: solve_image(lam, beta, x, z, f), args.repeat, n)
    block = Block("L", np.arange(12).astype(str).astype(object), lr, br, x, z, np.ones(12, bool), f)
    t_kernel = best(lambda: adjust([block], "general", 0.005), args.repeat, n)
    t_fd = best(lambda: least_squares(fun, t0), args.repeat, n)
    t_jac = best(lambda: least_squares(fun, t0, jac=jac), args.repeat, n)
    print("one image, 12 points")
    print(f"  phototheo solve_image                 {t_ours * 1e3:8.3f} ms")
    print(f"  phototheo kernel only (core.photo.adjust)   {t_kernel * 1e3:8.3f} ms")
    print(f"  least_squares, 2-point Jacobian       {t_fd * 1e3:8.3f} ms   "
          f"ratio {t_fd / t_ours:5.1f}x (kernel {t_fd / t_kernel:5.1f}x)")
    print(f"  least_squares, our analytic Jacobian  {t_jac * 1e3:8.3f} ms   "
          f"ratio {t_jac / t_ours:5.1f}x (kernel {t_jac / t_kernel:5.1f}x)")
    print(f"  angles agree with least_squares to    {agree:.1e} deg")
    print("one image, many points")
    per = []
    for m in (1_000, 10_000, 100_000):
        (lam, beta, x, z), _ = synthetic_image(2, m)
        t = best(lambda lam=lam, beta=beta, x=x, z=z: solve_image(lam, beta, x, z, f),
                 max(3, args.repeat // 2), 1)
        per.append(t / m)
        print(f"  {m:7d} points  {t * 1e3:9.2f} ms   {t / m * 1e6:6.3f} us/point")
    print(f"  per-point cost, 100 000 vs 1 000: {per[-1] / per[0]:.2f}x (1.0 = linear)")


if __name__ == "__main__":
    main()
