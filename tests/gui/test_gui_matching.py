"""Finding points on the other plate in the window (§13): the selected row and all, each one
undo step, the matched markers until moved or accepted, the epipolar line, asking before a
measured point is replaced, and both plates shown on the Plates stage."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PySide6.QtWidgets import QMessageBox

from core.run import io
from tests.synthetic.synth_match import Scene, scene_book, write_scene


@pytest.fixture(scope="module")
def terrain(tmp_path_factory):
    sc = Scene(seed=4)
    sc.render(2)
    fb, truth = scene_book(sc, 10, 3, seed=4)
    return write_scene(sc, fb, tmp_path_factory.mktemp("gui_match")), truth


@pytest.fixture
def w(make_window, terrain, tmp_path):
    path, _ = terrain
    win = make_window(io.load(path))
    win.document.source = str(path)
    for panel in win.plates.panels.values():
        panel.cache_root = tmp_path / "cache"
    win.show()
    win.stages.show_stage("plates")  # where a person matches: the plates' marks are drawn
    win.solve_now()
    win.plates.refresh()
    for panel in win.plates.panels.values():
        panel.wait_loaded()
    return win


def _select(win, st, name):
    model, view = win.table_models[st], win.table_views[st]
    view.setCurrentIndex(model.index(model.row_of_point(name), 0))
    win.gestures.last_station = st


def _uv(win, st, name):
    t = win.document.fieldbook.stations[st]
    names = [str(p).strip() for p in t.cells("point")]
    if name not in names:
        return None
    i = names.index(name)
    return float(t.get(i, "u")), float(t.get(i, "v"))


def _kinds(win, st):
    return {n: k for k, n in win.plates.panels[st].view.markers}


def test_find_the_selected_point_then_undo_and_redo(w, terrain):
    _, truth = terrain
    _select(w, "L", "P1")
    line = w.matching.lines.get("R")  # the epipolar line of the selection, on the right plate
    assert line is not None and line.scene() is w.plates.panels["R"].view.scene()
    tu, tv = truth["points"]["P1"]
    path = line.path()
    d = min(math.hypot(path.elementAt(i).x - tu, path.elementAt(i).y - tv)
            for i in range(path.elementCount()))
    assert d < 3.0
    before = w.undo_stack.count()
    w.matching.find_selected()
    w.matching.wait()
    assert w.undo_stack.count() == before + 1
    u, v = _uv(w, "R", "P1")
    assert math.hypot(u - tu, v - tv) < 0.5
    assert _uv(w, "R", "P2") is None  # only the selected point
    assert _kinds(w, "R")["P1"] == "matched"
    w.undo_stack.undo()
    assert _uv(w, "R", "P1") is None
    w.undo_stack.redo()
    assert _uv(w, "R", "P1") is not None
    w.plates.refresh()
    assert _kinds(w, "R")["P1"] == "matched"
    w.plates.move_point("R", "P1", u + 2.0, v)  # moved by a person: a measured point now
    w.plates.refresh()
    assert _kinds(w, "R")["P1"] == "point"


def test_find_all_is_one_step_and_accept_clears_the_marks(w, terrain):
    _, truth = terrain
    before = w.undo_stack.count()
    w.matching.find_all()
    w.matching.wait()
    assert w.undo_stack.count() == before + 1
    found = [p for p in truth["points"] if _uv(w, "R", p) is not None]
    assert len(found) >= 2
    for p in found:
        u, v = _uv(w, "R", p)
        assert math.hypot(u - truth["points"][p][0], v - truth["points"][p][1]) < 1.0
    assert {_kinds(w, "R")[p] for p in found} == {"matched"}
    w.matching.accept()
    assert {_kinds(w, "R")[p] for p in found} == {"point"}


def test_a_measured_point_is_replaced_only_when_the_person_says_so(w, monkeypatch, messages):
    w.matching.find_all()
    w.matching.wait()
    w.plates.move_point("R", "P1", 100.0, 150.0)
    _select(w, "L", "P1")
    count = w.undo_stack.count()
    w.matching.find_selected()  # the fixture's message box answers Ok: not Yes
    w.matching.wait()
    assert messages and "already measured" in messages[-1][1]
    assert w.undo_stack.count() == count and _uv(w, "R", "P1") == (100.0, 150.0)
    monkeypatch.setattr(QMessageBox, "exec", lambda box: QMessageBox.StandardButton.Yes)
    w.matching.find_selected()
    w.matching.wait()
    assert w.undo_stack.count() == count + 1 and _uv(w, "R", "P1") != (100.0, 150.0)


def test_a_book_without_a_scan_says_so(make_window, terrain):
    path, _ = terrain
    fb = io.load(path)
    fb.plates["R"].scan = None
    win = make_window(fb)
    win.document.source = str(path)
    win.matching.find_all()
    win.matching.wait()
    assert "plate R has no scan" in win.status.text()


def test_the_plates_stage_shows_both_scans_for_matching(w):
    assert w.stages.show_stage("plates")
    assert [w.plates_split.widget(i) for i in range(2)] == [w.plates.boxes["L"],
                                                           w.plates.boxes["R"]]
    assert all(w.plates.panels[s].isVisible() for s in ("L", "R"))
    assert np.all([w.plates.panels[s].view.pyramid is not None for s in ("L", "R")])
