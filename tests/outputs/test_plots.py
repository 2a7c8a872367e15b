"""app.plots on an Agg canvas: axes, pickable points, outliers, failures, Russian labels."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # before anything imports pyplot by accident

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from app import plots
from core.base.messages import text
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import synthetic_pair

OUTLIER = ("L", "3")
EXCLUDED = ("R", "5")


def _book(n=12, seed=1, model="general"):
    fb, _ = synthetic_pair(seed, n=n, model=model)
    table = fb.stations[OUTLIER[0]]
    row = table.column("point").index(OUTLIER[1])
    table.set(row, "x", f"{float(table.get(row, 'x')) + 0.08:.4f}")  # an 80 µm blunder
    table = fb.stations[EXCLUDED[0]]
    table.set(table.column("point").index(EXCLUDED[1]), "use", False)
    return fb


@pytest.fixture(scope="module")
def solution():
    sol = solve_fieldbook(_book())
    assert sol.success
    assert OUTLIER[1] in sol.images[OUTLIER[0]].outliers
    return sol


def _figure():
    fig = Figure(figsize=(9, 5))
    FigureCanvasAgg(fig)
    return fig


def _pickables(fig):
    return [a for ax in fig.axes for a in ax.collections if hasattr(a, "point_names")]


def _names_by_station(fig):
    out: dict = {}
    for a in _pickables(fig):
        assert a.get_picker() == 5
        assert len(a.point_names) == len(a.get_offsets())
        out.setdefault(a.station, []).extend(a.point_names)
    return out


def _solution_names(sol, st):
    return sorted(sol.images[st].points.point.astype(str))


def test_residual_vectors_one_axes_per_image_with_every_point(solution, tmp_path):
    fig = _figure()
    axes = plots.draw_residual_vectors(fig, solution)
    assert len(axes) == 2 and len(fig.axes) == 2
    names = _names_by_station(fig)
    for st in ("L", "R"):
        assert sorted(names[st]) == _solution_names(solution, st)
    # The plate frame is in view, and the title says the exaggeration it used.
    x0, x1 = axes[0].get_xlim()
    assert x0 <= -90 and x1 >= 90
    factor = plots.auto_exaggeration(solution)
    assert f"×{factor:.0f}" in axes[0].get_title()
    assert any("µm" in t.get_text() for t in axes[0].texts)
    fig.canvas.draw()
    fig.savefig(tmp_path / "vectors.png")


def test_auto_exaggeration_puts_the_longest_vector_near_a_tenth_of_the_plate(solution):
    factor = plots.auto_exaggeration(solution)
    longest = max(float(np.hypot(r.points.v_x, r.points.v_z)[r.points.used].max())
                  for r in solution.images.values())
    assert 0.04 * 180 <= longest * factor <= 0.1 * 180 + 1e-9


def test_explicit_exaggeration_is_used(solution):
    fig = _figure()
    axes = plots.draw_residual_vectors(fig, solution, exaggeration=500)
    assert "×500" in axes[0].get_title()


def _artist_of(fig, station, point):
    for a in _pickables(fig):
        if a.station == station and point in a.point_names:
            return a
    raise AssertionError(f"{station} {point} not drawn")


@pytest.mark.parametrize("draw", [plots.draw_residual_vectors, plots.draw_residuals_per_point])
def test_outliers_are_red_and_bigger_excluded_hollow(solution, draw):
    fig = _figure()
    draw(fig, solution)
    out = _artist_of(fig, *OUTLIER)
    normal = _artist_of(fig, "L", "1")
    excluded = _artist_of(fig, *EXCLUDED)
    assert tuple(out.get_facecolor()[0][:3]) == pytest.approx(
        matplotlib.colors.to_rgb(plots.COLOR_OUTLIER))
    assert out.get_sizes()[0] > normal.get_sizes()[0]
    assert excluded.get_facecolor().size == 0 or excluded.get_facecolor()[0][3] == 0


def test_residuals_per_point_axes_and_band(solution):
    fig = _figure()
    axes = plots.draw_residuals_per_point(fig, solution)
    assert len(axes) == 2
    names = _names_by_station(fig)
    # v_x and v_z of each point: every point twice.
    for st in ("L", "R"):
        assert sorted(names[st]) == sorted(_solution_names(solution, st) * 2)
    band = 3 * solution.images["L"].sigma0_mm * 1000
    spans = [p for p in axes[0].patches if p.get_label() == "±3σ₀"]
    assert spans
    extent = spans[0].get_path().get_extents(spans[0].get_patch_transform())
    assert (extent.y0, extent.y1) == pytest.approx((-band, band))


def test_angles_show_dms_values_and_sigma(solution):
    fig = _figure()
    axes = plots.draw_angles(fig, solution)
    assert len(axes) == 2
    labels = [t.get_text() for t in axes[0].get_yticklabels()]
    r = solution.images["L"]
    assert any(plots.format_dms(r.alpha_deg) in lab for lab in labels)
    texts = " ".join(t.get_text() for t in axes[0].texts)
    assert f"{r.sigma_arcsec['alpha']:.2f}″" in texts


def test_angles_of_a_convergent_solution_mark_fixed_angles():
    sol = solve_fieldbook(synthetic_pair(2, model="convergent")[0])
    fig = _figure()
    axes = plots.draw_angles(fig, sol)
    assert any("fixed" in t.get_text() for t in axes[0].texts)


def test_parallax_points_are_those_on_both_images(solution):
    fig = _figure()
    axes = plots.draw_parallax(fig, solution, selected=("L", "2"))
    assert len(axes) == 1
    (names,) = _names_by_station(fig).values()
    assert sorted(names) == sorted(solution.parallax.point.astype(str))
    assert all(a.station is None for a in _pickables(fig))


def test_selected_point_gets_a_ring(solution):
    fig = _figure()
    plots.draw_residual_vectors(fig, solution)
    before = len(fig.axes[0].collections)
    plots.draw_residual_vectors(fig, solution, selected=("L", "2"))
    ring = [c for c in fig.axes[0].collections if not hasattr(c, "point_names")
            and c.get_sizes().size and c.get_sizes()[0] >= 200]
    assert len(fig.axes[0].collections) == before + 1 and len(ring) == 1
    x, z = solution.images["L"].points.to_frame().set_index("point").loc["2", ["x", "z"]]
    assert tuple(ring[0].get_offsets()[0]) == pytest.approx((x, z))


def test_failed_image_shows_its_message():
    fb = _book()
    table = fb.stations["R"]
    fb.stations["R"] = table.take([0])  # one point: too few for the general model
    sol = solve_fieldbook(fb)
    assert not sol.images["R"].success
    msg = sol.images["R"].message
    for draw in (plots.draw_residual_vectors, plots.draw_residuals_per_point, plots.draw_angles,
                 plots.draw_parallax):
        fig = _figure()
        axes = draw(fig, sol)
        fig.canvas.draw()
        shown = " ".join(t.get_text().replace("\n", " ") for ax in axes for t in ax.texts)
        assert msg in shown, draw.__name__
    fig = _figure()
    plots.draw_residual_vectors(fig, sol)
    assert "L" in _names_by_station(fig) and "R" not in _names_by_station(fig)


def test_russian_labels(solution):
    fig = _figure()
    axes = plots.draw_residual_vectors(fig, solution, lang="ru")
    assert "левый снимок" in axes[0].get_title()
    assert "правый снимок" in axes[1].get_title()
    axes = plots.draw_residuals_per_point(fig, solution, lang="ru")
    assert "Поправки" in axes[0].get_title()
    axes = plots.draw_angles(fig, solution, lang="ru")
    assert "внешнего ориентирования" in fig.get_suptitle()
    assert axes[0].get_title(loc="right") == "левый снимок"
    axes = plots.draw_parallax(fig, solution, lang="ru")
    assert "продольного параллакса" in axes[0].get_title()
    assert text("plot.image.L", "xx") == "left image"  # an unknown language: English


def test_empty_solution_draws_a_message():
    import pandas as pd

    from core.solve.solver import Solution

    sol = Solution("general", "azimuth", 90.0, {}, pd.DataFrame())
    for draw in (plots.draw_residual_vectors, plots.draw_residuals_per_point, plots.draw_angles,
                 plots.draw_parallax):
        fig = _figure()
        axes = draw(fig, sol)
        assert len(axes) == 1 and axes[0].texts


def test_point_labels_all_for_a_small_book_only_the_telling_ones_for_a_large_one():
    fb, _ = synthetic_pair(4, 45)
    fb.stations["L"].set(3, "x", str(float(fb.stations["L"].get(3, "x")) + 0.2))
    fb.stations["L"].set(5, "use", False)
    sol = solve_fieldbook(fb)
    fig = Figure()
    axes = plots.draw_residual_vectors(fig, sol, selected=("L", "20"))
    names = {t.get_text() for t in axes[0].texts}
    assert {"4", "6", "20"} <= names and "30" not in names
    small, _ = synthetic_pair(4, 12)
    axes = plots.draw_residual_vectors(fig, solve_fieldbook(small))
    assert {str(i) for i in range(1, 13)} <= {t.get_text() for t in axes[0].texts}


@pytest.mark.parametrize("draw", [plots.draw_residual_vectors, plots.draw_residuals_per_point,
                                  plots.draw_angles, plots.draw_parallax])
def test_redrawing_on_the_same_figure_looks_like_drawing_afresh(draw):
    first, _ = synthetic_pair(21, 12)
    second, _ = synthetic_pair(22, 15)
    broken = first.copy()
    broken.stations["L"] = broken.stations["L"].take([0])  # too few points: a failed image
    pictures = []
    reused = Figure(figsize=(6, 4), dpi=60)
    for sol in (solve_fieldbook(first), solve_fieldbook(broken), solve_fieldbook(second)):
        draw(reused, sol)
    fresh = Figure(figsize=(6, 4), dpi=60)
    draw(fresh, solve_fieldbook(second))
    for fig in (reused, fresh):
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        pictures.append(np.asarray(canvas.buffer_rgba()).astype(int))
    assert len(reused.axes) == len(fresh.axes)
    differ = np.abs(pictures[0] - pictures[1]).max(axis=2) > 0
    assert differ.mean() < 0.001, f"{differ.mean():.2%} of the pixels differ"


def test_a_failed_image_keeps_no_labels_of_the_solution_before():
    fb, _ = synthetic_pair(7, 10)
    fig = Figure()
    plots.draw_residual_vectors(fig, solve_fieldbook(fb), lang="en")
    broken = fb.copy()
    broken.stations["L"].set_column("use", [False] * len(broken.stations["L"]))
    axes = plots.draw_residual_vectors(fig, solve_fieldbook(broken), lang="ru")
    assert axes[0].get_xlabel() == "" and axes[0].get_ylabel() == ""
    assert "мм" in axes[1].get_xlabel()
