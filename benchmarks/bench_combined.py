"""Combined adjustment speed (§14): the reduced normal equations against a dense solve.

    python benchmarks/bench_combined.py [--points 500,1000,2000,5000] [--dense-max 1000]
                                        [--repeat 3]

PhotoTheo's ``core.solve.combined.adjust`` reduces the 3×3 point blocks of the normal matrix onto
the six angles (a Schur complement), so an iteration — and the covariance of every unknown and the
redundancy number of every observation at the end — costs O(points). The peer is the same
Gauss–Newton on the same rows (``core.solve.combined.rows``) with the whole normal matrix built
(from a sparse design) and solved and inverted densely, as one would without the reduction. Both
reach the same angles (the largest difference is printed). Each time is the best of
``--repeat`` runs (the least disturbed by other work on the machine).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from core.run.combined_book import network  # noqa: E402
from core.run.pipeline import solve_fieldbook  # noqa: E402
from core.solve import combined as c  # noqa: E402
from tests.synthetic.synth_objects import objects_pair  # noqa: E402


def best(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def survey(n_new: int) -> c.Network:
    """Two images, 8 control points by directions, ``n_new`` new points, 1–3 km."""
    fb, _ = objects_pair(seed=7, n_dir=8, n_coord=0, n_new=n_new, sigma_xz_um=5.0,
                         sigma_dir_arcsec=3.0)
    fb.settings.sigma_xz_um = 5.0
    sep = solve_fieldbook(fb)
    obs, _ = fb.observations()
    return network(fb, obs, sep).net


def dense(net: c.Network) -> tuple[np.ndarray, np.ndarray]:
    """The peer: Gauss–Newton with the full normal matrix solved densely, then Q = N⁻¹ and
    the redundancy numbers 1 − diag(A Q Aᵀ). Object points only (no rays, none fixed)."""
    assert (net.kind == c.XYZ).all() and not net.fixed.any()
    theta, p = net.theta.copy(), net.p.copy()
    u, n = net.free.shape[1], len(net.names)
    size = u + 3 * n
    for _ in range(c.MAX_ITER):
        group, point, v, a_th, a_p, _ = c.rows(net, theta, p)
        s = net.sigma[group]
        m = len(v)
        cols = np.concatenate([np.tile(np.arange(u), (m, 1)), u + 3 * point[:, None]
                               + np.arange(3)], axis=1)
        vals = np.concatenate([(a_th @ net.free), a_p], axis=1) / s[:, None]
        a = sp.csr_matrix((vals.ravel(), (np.repeat(np.arange(m), u + 3), cols.ravel())),
                          shape=(m, size))
        r = v / s
        nrm = (a.T @ a).toarray()
        dx = np.linalg.solve(nrm, -(a.T @ r))
        theta = theta + net.free @ dx[:u]
        p = p + dx[u:].reshape(n, 3)
        if np.abs(dx[:u]).max() < c.TOL_ANGLE and np.abs(dx[u:]).max() < c.TOL_M:
            break
    q = np.linalg.inv(nrm)
    red = 1.0 - np.einsum("ij,ij->i", a @ q, a.toarray())
    return theta, red


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", default="500,1000,2000,5000")
    ap.add_argument("--dense-max", type=int, default=1000,
                    help="largest survey the dense peer runs (its N is (3n)², its time n³)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    sizes = [int(v) for v in args.points.split(",")]
    print(f"{'points':>7} {'rows':>7} {'combined s':>11} {'per point µs':>13} {'dense s':>9} "
          f"{'dense/combined':>15} {'max |Δθ|″':>10}")
    for n in sizes:
        net = survey(n)
        t_ours, fit = best(lambda net=net: c.adjust(net), args.repeat)
        assert fit.success
        rows = len(fit.v)
        line = (f"{n:7d} {rows:7d} {t_ours:11.4f} {t_ours / n * 1e6:13.1f}")
        if n <= args.dense_max:
            t_dense, (theta, red) = best(lambda net=net: dense(net), max(1, args.repeat - 1))
            diff = float(np.abs(theta - fit.theta).max()) * 180 / math.pi * 3600
            assert np.allclose(red, fit.red, atol=1e-6)
            line += f" {t_dense:9.3f} {t_dense / t_ours:15.1f} {diff:10.2e}"
        print(line, flush=True)


if __name__ == "__main__":
    main()
