"""Hostile files in the window: a titled message naming the problem, never
"Unexpected error" with a traceback, never a hang; the book on screen is kept."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TEXT = (ROOT / "resources" / "samples" / "general_pair.csv").read_text(encoding="utf-8")


@pytest.mark.parametrize("line,new,says", [
    ("# model: general", "# model: foo", "model must be one of"),
    ("# sigma_xz_um: 5.7", "# sigma_xz_um: 0", "sigma of image coordinates"),
    ("# angle_unit: dms", "# angle_unit: rad", "angle unit must be one of"),
    ("# focal_L: 190.12", "# focal_L: 1e308", "at most 10000"),
])
def test_settings_out_of_their_sets_are_a_titled_message(window, tmp_path, messages,
                                                         line, new, says):
    path = tmp_path / "b.csv"
    path.write_text(TEXT.replace(line, new), encoding="utf-8")
    before = window.document.fieldbook
    seen = []
    hook = sys.excepthook
    sys.excepthook = lambda *a: seen.append(a)
    try:
        assert not window.files.open_file(str(path))
    finally:
        sys.excepthook = hook
    assert not seen
    title, text, _ = messages[-1]
    assert title == "Cannot open the file" and says in text and "b.csv" in text
    assert not any(m[0] == "Unexpected error" for m in messages)
    assert window.document.fieldbook is before


def test_a_fifo_does_not_hang_the_window(window, tmp_path, messages):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    assert not window.files.open_file(str(fifo))
    assert "not a regular file" in messages[-1][1]


def test_a_project_nested_too_deeply_is_refused(window, tmp_path, messages):
    deep = tmp_path / "deep.phototheo"
    deep.write_text('{"format": "phototheo-project", "meta": ' + "[" * 3000 + "]" * 3000 + "}",
                    encoding="utf-8")
    assert not window.files.open_file(str(deep))
    assert "nested too deeply" in messages[-1][1]


def test_a_grey_alpha_scan_opens_and_an_unforeseen_error_is_said(qtbot, tmp_path, monkeypatch):
    import numpy as np
    import tifffile

    from app.gui.plates.plate_panel import PlatePanel
    from app.scan import pyramid as pyr

    ga = np.random.default_rng(2).integers(0, 256, (600, 800, 2)).astype(np.uint8)
    path = tmp_path / "ga.tif"
    tifffile.imwrite(path, ga, photometric="minisblack", extrasamples=[1])
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.open(str(path))
    p.wait_loaded()
    assert p.view.pyramid is not None and p.message.isHidden()

    def broken(*_a, **_k):
        raise ValueError("a file nobody foresaw")

    monkeypatch.setattr(pyr, "build", broken)
    (tmp_path / "other.tif").write_bytes(path.read_bytes() + b"\0")  # not in the cache
    seen = []
    hook = sys.excepthook
    sys.excepthook = lambda *a: seen.append(a)
    try:
        p.open(str(tmp_path / "other.tif"))
        p.wait_loaded()
    finally:
        sys.excepthook = hook
    assert not seen and p.loader is None
    assert "could not be opened" in p.message.text() and "other.tif" in p.message.text()



def test_a_lone_surrogate_in_a_name_is_named_not_an_abort(tmp_path):
    import subprocess

    text = (ROOT / "resources" / "samples" / "example.phototheo").read_text(encoding="utf-8")
    path = tmp_path / "s.phototheo"
    path.write_text(text.replace('"point": "1"', '"point": "1\\ud800"', 1), encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "app", "gui", str(path), "--screenshot",
                          str(tmp_path / "s.png")], cwd=ROOT, capture_output=True, text=True,
                         timeout=120, env={**os.environ, "QT_QPA_PLATFORM": "offscreen"})
    assert run.returncode == 0 and "Traceback" not in run.stderr, run.stderr[-1500:]


def test_the_gsi_dialog_lists_the_first_problems_and_refuses_a_fifo(qtbot, window, tmp_path):
    from app.gui.book.gsi_import import GsiImportDialog
    from core.book.gsi import MAX_PROBLEMS

    path = tmp_path / "bad.gsi"
    path.write_text("x\n" * (MAX_PROBLEMS + 500), encoding="ascii")
    dialog = GsiImportDialog(window.document.fieldbook, "L", str(path), window)
    qtbot.addWidget(dialog)
    assert dialog.problems.count() == MAX_PROBLEMS + 1
    assert "500 more" in dialog.problems.item(MAX_PROBLEMS).text()
    fifo = tmp_path / "pipe.gsi"
    os.mkfifo(fifo)
    dialog.load(str(fifo))  # read_bytes() waited for a writer for ever
    assert "not a regular file" in dialog.error


def test_the_gsi_dialog_names_a_spread_reference_and_shows_a_good_ones_spread(qtbot, window,
                                                                             tmp_path):
    from app.gui.book.gsi_import import GsiImportDialog

    gsi = (ROOT / "resources" / "samples" / "general_pair_L.gsi").read_text(encoding="ascii")
    path = tmp_path / "good.gsi"
    path.write_text(gsi, encoding="ascii")
    dialog = GsiImportDialog(window.document.fieldbook, "L", str(path), window)
    qtbot.addWidget(dialog)
    assert dialog.directions and "reference R: faces I+II" in dialog.summary.text()
    lines = gsi.splitlines(keepends=True)
    again = "110002+0000000R 21.102+07583703 22.102+10021975 \n"
    path.write_text("".join(lines[:5] + [again] + lines[5:]), encoding="ascii")
    dialog.load(str(path))
    assert not dialog.directions and "12°00′00″" in dialog.summary.text()


def test_a_big_book_is_normalised_off_the_gui_thread_and_empty_pixels_not_parsed(
        window, tmp_path, monkeypatch):
    import threading

    import app.gui.files as files
    from app.gui.plates import stage as plates
    from core.run import io
    from tests.synthetic.synth import synthetic_pair

    fb, _ = synthetic_pair(5, 2000)
    path = tmp_path / "big.csv"
    io.write_csv(fb, path)
    threads = []
    real = files.normalised

    def spy(book):
        threads.append(threading.current_thread() is threading.main_thread())
        return real(book)

    monkeypatch.setattr(files, "normalised", spy)
    monkeypatch.setattr("app.model.normalised", spy)
    assert window.files.open_file(str(path))
    assert threads == [False]  # once, on the reading thread (1 000 000 rows: seconds)
    parsed = []
    monkeypatch.setattr(plates, "_number", lambda t: parsed.append(t) or float(t))
    table = window.document.fieldbook.stations["L"]
    assert plates.table_marks(table) == [] and parsed == []  # 2 × 2000 empty cells skipped


def test_a_cached_level_cut_short_while_shown_is_let_go_with_a_message(qtbot, tmp_path):
    import numpy as np
    import tifffile

    from app.gui.plates.plate_panel import PlatePanel
    from app.scan import pyramid as pyr

    a = np.random.default_rng(5).integers(0, 256, (1800, 2400)).astype(np.uint8)
    path = tmp_path / "z.tif"
    tifffile.imwrite(path, a, compression="zlib")  # every level is the cache's
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.resize(900, 700)
    p.show()
    qtbot.waitExposed(p)
    p.open(str(path))
    p.wait_loaded()
    p.view.centre_on(1200, 900, scale=0.5)  # level 1
    p.view.viewport().repaint()
    folder = tmp_path / "cache" / pyr.cache_key(path)
    os.truncate(folder / "level1.npy", 128)  # a clean-up of the cache, a full disk
    p.view._tiles.clear()
    p.view.pyramid.levels[1]._kept = None  # the rows read before are a copy: read again
    with qtbot.waitSignal(p.view.source_lost, timeout=5000):
        p.view.viewport().repaint()
    qtbot.waitUntil(lambda: p.message.isVisible())
    assert "cut short" in p.message.text() and "level1.npy" in p.message.text()
    p.open(str(path))  # the damaged entry is dropped and built again
    p.wait_loaded()
    assert p.view.pyramid is not None and p.message.isHidden()
