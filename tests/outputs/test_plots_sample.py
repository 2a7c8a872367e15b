"""Large books: the plots show an even sample of the whole book and say so; outliers colour only
their flagged component; the legend never covers the data."""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from app import plots
from app.report import blocks
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import synthetic_pair


def _big(n=1000):
    fb, _ = synthetic_pair(5, n)
    return fb, solve_fieldbook(fb)


def test_the_sample_spreads_over_the_whole_book_and_says_so():
    _fb, sol = _big()
    shown = plots.plot_sample(sol)
    names = np.asarray(shown.images["L"].points.point).astype(int)
    assert len(names) <= plots.PLOT_LIMIT
    assert names.max() > 900 and names.min() < 100  # not only the first half of the book
    assert np.diff(np.sort(names)).max() < 10
    fig = Figure(figsize=(8, 5))
    plots.draw_residuals_per_point(fig, shown)
    assert "sample" in fig.axes[0].get_title() and "1000" in fig.axes[0].get_title()
    small = solve_fieldbook(synthetic_pair(5, 12)[0])
    assert plots.plot_sample(small) is small
    plots.draw_residuals_per_point(fig, small)
    assert "sample" not in fig.axes[0].get_title()


def test_an_outlier_in_x_colours_only_v_x():
    fb, _ = synthetic_pair(1, 12)
    t = fb.stations["L"]
    t.set(6, "x", f"{float(t.get(6, 'x')) + 0.2:.4f}")
    sol = solve_fieldbook(fb)
    row = sol.images["L"].points.to_frame().set_index("point").loc["7"]
    assert abs(row["w_x"]) > 3.29 > abs(row["w_z"])
    fig = Figure(figsize=(8, 5))
    ax = plots.draw_residuals_per_point(fig, sol)[0]
    red = {sc.get_label(): sc.point_names for sc in ax.collections
           if getattr(sc, "point_names", None) and "outlier" in sc.get_label()}
    p = sol.images["L"].points.to_frame().set_index("point")
    assert "7" in red["v_x (outlier)"] and "7" not in red.get("v_z (outlier)", [])
    for comp in ("x", "z"):
        flagged = set(p.index[p[f"w_{comp}"].abs() > 3.29])
        assert set(red.get(f"v_{comp} (outlier)", [])) == flagged


def _overlaps_data(fig):
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    for ax in fig.axes:
        legend = ax.get_legend()
        if legend is not None and legend.get_window_extent(renderer).overlaps(
                ax.get_window_extent(renderer)):
            return True
    return False


def test_the_legend_never_covers_the_data_in_window_or_report():
    _fb, sol = _big(60)
    fig = Figure(figsize=(6, 4), layout="constrained")
    plots.draw_residuals_per_point(fig, sol)
    assert not _overlaps_data(fig)
    report = Figure(figsize=blocks.FIG_SIZE)
    plots.draw_residuals_per_point(report, sol)
    report.subplots_adjust(**blocks.MARGINS["draw_residuals_per_point"])
    assert not _overlaps_data(report)
    assert all(ax.get_legend().get_window_extent().x1 <= report.bbox.x1 + 1 for ax in report.axes)
