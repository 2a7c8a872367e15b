"""After an edit the plot is repainted by blitting the data over the kept frame; what it paints
must be what a full draw paints, and a changed frame must get a full draw."""

from __future__ import annotations

import numpy as np
import pytest

from app.gui.plots.blit import data_artists
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import synthetic_pair


def _settled(window, qtbot):
    window.resize(1440, 900)
    window.stages.show_stage("orientation")  # the plots' stage
    window.show()
    qtbot.waitUntil(lambda: not any(getattr(p.canvas, "_draw_pending", False)
                                    for p in window.plots.pages.values()), timeout=20_000)
    qtbot.wait(20)


def _picture(page):
    return np.asarray(page.canvas.buffer_rgba()).astype(int).copy()


def _edit(window, row, text):
    model = window.table_models["L"]
    model.setData(model.index(row, 3), text)
    window.runner.timer.stop()
    solution = solve_fieldbook(window.document.fieldbook)
    window.show_solution(solution, 0.0)
    return solution


def test_a_blitted_update_paints_what_a_full_draw_paints(make_window, qtbot):
    fb, _ = synthetic_pair(5, 40)
    window = make_window(fb)
    _settled(window, qtbot)
    page = window.plots.pages["vectors"]
    before = page.blitter.blits
    x = float(window.document.fieldbook.stations["L"].get(3, "x"))
    _edit(window, 3, f"{x + 0.002:.4f}")  # 2 µm: the frame stays, the vectors move
    assert page.blitter.blits == before + 1
    blitted = _picture(page)
    with page.blitter.static():
        page.canvas.draw()
    full = _picture(page)
    differ = np.abs(blitted - full).max(axis=2) > 8
    assert differ.mean() < 0.001, f"{differ.mean():.3%} of the pixels differ"


def test_a_changed_frame_gets_a_full_draw_with_the_data(make_window, qtbot):
    fb, _ = synthetic_pair(5, 40)
    window = make_window(fb)
    _settled(window, qtbot)
    page = window.plots.pages["vectors"]
    with page.blitter.static():
        for _ax, group in data_artists(page.figure):
            for artist in group:
                artist.set_visible(False)
        page.canvas.draw()
        empty_frame = _picture(page)
    before = page.blitter.blits
    x = float(window.document.fieldbook.stations["L"].get(3, "x"))
    _edit(window, 3, f"{x + 0.9:.4f}")  # a blunder: the exaggeration, so the title, changes
    assert page.blitter.blits == before
    qtbot.waitUntil(lambda: not page.canvas._draw_pending, timeout=20_000)
    drawn = _picture(page)
    assert page.blitter.background is not None
    assert (np.abs(drawn - empty_frame).max(axis=2) > 8).mean() > 0.005  # the data are there


def test_saving_from_the_toolbar_keeps_the_data(make_window, qtbot, tmp_path, monkeypatch):
    import matplotlib.image as mpimg

    window = make_window()
    _settled(window, qtbot)
    page = window.plots.pages["vectors"]
    artists = [a for _ax, group in data_artists(page.figure) for a in group]
    assert artists and all(a.get_animated() for a in artists)
    saved = {}

    def fake_save(toolbar, *args):  # what NavigationToolbar2QT.save_figure does after its dialog
        path = tmp_path / "plot.png"
        toolbar.canvas.figure.savefig(path, dpi=50)
        saved["png"] = mpimg.imread(path)

    from matplotlib.backends.backend_qtagg import NavigationToolbar2QT
    monkeypatch.setattr(NavigationToolbar2QT, "save_figure", fake_save)
    page.toolbar.save_figure()
    with_data = saved["png"]
    page.figure.savefig(tmp_path / "bare.png", dpi=50)  # animated artists are left out
    bare = mpimg.imread(tmp_path / "bare.png")
    assert (np.abs(with_data - bare).max(axis=2) > 0.03).mean() > 0.005
    assert all(a.get_animated() for a in artists)


def test_labels_stay_on_the_canvas_after_an_image_failed_and_solved_again(make_window, qtbot):
    from PySide6.QtCore import Qt

    window = make_window()
    _settled(window, qtbot)
    page = window.plots.pages["vectors"]
    model = window.table_models["L"]
    use = model.table.columns.index("use")

    def set_use(row, on):
        state = Qt.CheckState.Checked if on else Qt.CheckState.Unchecked
        model.setData(model.index(row, use), state.value, Qt.ItemDataRole.CheckStateRole)

    for on in (False, True):
        for row in range(len(model.table)):
            set_use(row, on)
        window.runner.timer.stop()
        window.show_solution(solve_fieldbook(window.document.fieldbook), 0.0)
        qtbot.waitUntil(lambda: not page.canvas._draw_pending, timeout=20_000)
        page.canvas.draw()
    renderer = page.canvas.get_renderer()
    for ax in page.figure.axes:
        label = ax.yaxis.label.get_window_extent(renderer)
        assert ax.get_ylabel() and label.x0 >= 0, (ax.get_ylabel(), label)


@pytest.mark.parametrize("tab", ["angles", "parallax", "per_point"])
def test_results_written_in_tick_labels_are_never_left_stale(make_window, qtbot, tab):
    from core.base.angles import format_dms, parse_angle

    window = make_window(synthetic_pair(5, 10)[0])
    window.plots.setCurrentIndex(list(window.plots.pages).index(tab))
    _settled(window, qtbot)
    page = window.plots.pages[tab]
    lam = window.document.fieldbook.stations["R"].get(2, "lam")
    right, left = window.table_models["R"], window.table_models["L"]
    right.setData(right.index(2, 1), format_dms(parse_angle(lam) - 0.003, 2))  # α_R: 0.4″
    for model in (left, right):  # a point's name, under the axis of the per-point plots
        model.setData(model.index(4, 0), "renamed")
    window.runner.timer.stop()
    window.show_solution(solve_fieldbook(window.document.fieldbook), 0.0)
    qtbot.waitUntil(lambda: not page.canvas._draw_pending, timeout=20_000)
    shown = _picture(page)
    with page.blitter.static():
        page.canvas.draw()
    full = _picture(page)
    # Tick labels and titles live outside the axes; inside them a blit layers the data over
    # the frame, which a full draw interleaves (a few pixels differ there by design).
    outside = np.ones(shown.shape[:2], bool)
    height = shown.shape[0]
    for ax in page.figure.axes:
        b = ax.get_window_extent()
        outside[int(height - b.y1) - 2:int(height - b.y0) + 2, int(b.x0) - 2:int(b.x1) + 2] = False
    differ = (np.abs(shown - full).max(axis=2) > 8) & outside
    assert differ.sum() == 0, f"{differ.sum()} pixels of labels differ from a full draw"
