"""Hostile books on the plots: a sample bounds the outliers drawn and says how many
it leaves out."""

from __future__ import annotations

import time

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from app import plots
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import synthetic_pair


def test_a_third_of_the_book_outliers_draws_a_bounded_sample_and_says_so():
    fb, _ = synthetic_pair(5, 3000)
    t = fb.stations["L"]
    rng = np.random.default_rng(1)
    xs = t.column("x")
    for i in rng.choice(3000, 1000, replace=False):
        xs[i] = f"{float(xs[i]) + rng.choice([-1, 1]) * 0.3:.4f}"
    t.set_column("x", xs)
    sol = solve_fieldbook(fb)
    outliers = int(np.sum(sol.images["L"].points.outlier))
    assert outliers > 900
    shown = plots.plot_sample(sol)
    r = shown.images["L"]
    drawn = int(np.sum(r.points.outlier))
    # the worst third of the limit, and those the even sample meets (a third of it here)
    assert len(r.points.point) <= plots.PLOT_LIMIT and drawn <= plots.PLOT_LIMIT // 2 + 10
    assert r.outliers_hidden == outliers - drawn
    w = np.fmax(np.abs(sol.images["L"].points.w_x), np.abs(sol.images["L"].points.w_z))
    worst = set(np.asarray(sol.images["L"].points.point)[np.argsort(-w)[:20]].astype(str))
    assert worst <= set(np.asarray(r.points.point).astype(str))  # the worst are drawn
    fig = Figure(figsize=(8, 5))
    FigureCanvasAgg(fig)
    start = time.perf_counter()
    plots.draw_residual_vectors(fig, shown)
    fig.canvas.draw()
    assert time.perf_counter() - start < 5  # 1000 labelled outliers: 11 s at 6000
    title = fig.axes[0].get_title().replace("\n", " ")
    assert f"{outliers - drawn} outliers not drawn" in title


def test_the_parallax_pairs_match_the_names_as_a_dict_did_and_take_no_python_loop():
    from core.solve.solver import _pairs

    rng = np.random.default_rng(3)
    for _ in range(300):
        left = rng.integers(0, 40, rng.integers(0, 25)).astype(str)
        right = rng.integers(0, 40, rng.integers(0, 25)).astype(str)
        at = {str(p): i for i, p in enumerate(right)}
        want = [(i, at[str(p)]) for i, p in enumerate(left) if str(p) in at]
        li, ri = _pairs(left, right)
        assert list(zip(li.tolist(), ri.tolist(), strict=True)) == want
    names = np.arange(1_000_000).astype(str)
    start = time.perf_counter()
    li, ri = _pairs(names, names[::-1].copy())
    assert time.perf_counter() - start < 3 and (ri == 999_999 - li).all()  # a dict: ~2 s
