"""app.plots_plan on an Agg canvas: stations, rays, ellipses, pickable points, Russian, failures."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import io as _io  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from app import plots_plan  # noqa: E402
from core.run.pipeline import solve_fieldbook  # noqa: E402
from tests.synthetic.synth import synthetic_pair  # noqa: E402
from tests.synthetic.synth_objects import objects_pair  # noqa: E402


@pytest.fixture(scope="module")
def solution():
    fb, _ = objects_pair(1)
    return solve_fieldbook(fb)


def _figure():
    fig = Figure(figsize=(7, 6))
    FigureCanvasAgg(fig)
    return fig


def test_plan_draws_every_intersected_point_pickable_with_an_ellipse(solution):
    fig = _figure()
    (ax,) = plots_plan.draw_plan(fig, solution, selected=(None, "P2"))
    fig.canvas.draw()
    pick = [c for c in ax.collections if hasattr(c, "point_names")]
    names = sorted(n for c in pick for n in c.point_names)
    assert names == sorted(solution.objects.points.point)
    assert all(c.get_picker() == 5 and c.station is None for c in pick)
    (ell,) = [c for c in ax.collections if isinstance(c, EllipseCollection)]
    assert sorted(ell.point_names_drawn) == names
    factor = ax.plan_exaggeration
    assert f"×{factor:g}" in ax.get_title()
    pts = solution.objects.points.to_frame().set_index("point")
    # ellipse sizes are the semi-axes times the stated factor, turned to their azimuth
    i = ell.point_names_drawn.index("P2")
    assert ell._widths[i] == pytest.approx(pts.loc["P2", "ellipse_a"] * factor)  # half-widths
    assert np.degrees(ell._angles[i]) == pytest.approx(90 - pts.loc["P2", "ellipse_azimuth_deg"])
    assert tuple(ell.get_offsets()[i]) == pytest.approx(tuple(pts.loc["P2", ["E", "N"]]))
    # rays: one per control direction of each station (the 8 measured and 3 computed)
    rays = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert sum(len(c.get_segments()) for c in rays) == 2 * 11
    labels = {t.get_text() for t in ax.texts}
    assert set(names) <= labels and {"L", "R"} <= labels


def test_plan_in_russian_and_saves_as_svg(solution):
    fig = _figure()
    (ax,) = plots_plan.draw_plan(fig, solution, lang="ru")
    assert "План" in ax.get_title() and "эллипсы" in ax.get_title()
    buf = _io.StringIO()
    fig.savefig(buf, format="svg")
    assert "<svg" in buf.getvalue()


def test_plan_of_a_book_without_stations_says_what_to_give():
    fb, _ = synthetic_pair(2, 8)
    fig = _figure()
    plots_plan.draw_plan(fig, solve_fieldbook(fb))
    fig.canvas.draw()
    assert any("station_L" in t.get_text() for ax in fig.axes for t in ax.texts)


def test_plan_redraw_reuses_the_axes_and_a_click_names_the_point(solution):
    fig = _figure()
    (ax1,) = plots_plan.draw_plan(fig, solution)
    (ax2,) = plots_plan.draw_plan(fig, solution, selected="C3")
    assert ax1 is ax2
    fig.canvas.draw()
    picked = []
    fig.canvas.mpl_connect("pick_event", lambda ev: picked.append(
        ev.artist.point_names[ev.ind[0]]))
    pts = solution.objects.points.to_frame().set_index("point")
    x, y = ax2.transData.transform((pts.loc["C3", "E"], pts.loc["C3", "N"]))
    from matplotlib.backend_bases import MouseEvent

    fig.canvas.callbacks.process("button_press_event",
                                 MouseEvent("button_press_event", fig.canvas, x, y, 1))
    assert "C3" in picked


def test_the_plan_of_a_book_with_an_unoriented_image_says_so_in_the_language():
    from dataclasses import replace

    from core.solve.objects import object_points

    fb, _ = objects_pair(1)
    sol = solve_fieldbook(fb)
    sol.images.pop("R")  # as if R had not converged
    unoriented = replace(sol, objects=object_points(fb, sol))
    for lang, words in (("en", "image R is not oriented"), ("ru", "снимок R не ориентирован")):
        fig = _figure()
        plots_plan.draw_plan(fig, unoriented, lang=lang)
        texts = [t.get_text() for ax in fig.axes for t in ax.texts]
        assert any(words in t for t in texts), (lang, texts)
