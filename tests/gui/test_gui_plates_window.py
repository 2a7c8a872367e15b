"""The plates in the main window: the tabs, a scan opened by hand, the --view screenshot."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import tifffile
from PySide6.QtCore import QPoint, Qt
from PySide6.QtTest import QTest

from app.cli import main
from app.gui import run
from app.gui.plates.plate_commands import SetFiducial
from app.gui.plates.stage import exaggeration_for, solution_overlays
from app.scan.overlay import Residual


def _scan(path, w=640, h=480):
    a = np.full((h, w), 100, np.uint8)
    a[h // 2, :] = 20
    tifffile.imwrite(path, a, compression="zlib")
    return path


def test_the_plates_stage_shows_both_plates_side_by_side(window, qtbot):
    boxes = window.plates.boxes
    assert [boxes[s].title() for s in "LR"] == ["Plate L", "Plate R"]
    assert [window.plates_split.widget(i) for i in range(2)] == [boxes["L"], boxes["R"]]
    window.resize(1024, 700)
    window.show()
    assert window.stages.show_stage("plates")
    qtbot.waitExposed(window)
    left, right = (boxes[s].geometry() for s in "LR")
    assert left.right() < right.left() and abs(left.width() - right.width()) < 40
    assert window.plates.panels["L"].message.text() == "No scan for station L."


def test_a_scan_opened_by_hand_shows_and_a_click_names_its_pixel(window, qtbot, tmp_path):
    panel = window.plates.panels["L"]
    panel.cache_root = tmp_path / "cache"
    window.show()
    window.stages.show_stage("plates")
    panel.open(str(_scan(tmp_path / "s.tif")))
    with qtbot.waitSignal(panel.loaded, timeout=20000):
        pass
    assert panel.view.pyramid is not None
    view = panel.view
    at = view.viewportTransform().map(view.image_rect().center())
    before = window.undo_stack.count()
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     QPoint(int(at.x()), int(at.y())))
    table = window.document.fieldbook.stations["L"]
    if "u" not in table.columns:  # a core without pixel columns: the click is only reported
        assert panel.message.text().startswith("u 3") and "px" in panel.message.text()
        assert window.undo_stack.count() == before


def test_screenshot_of_a_plate_without_a_scan_says_so(tmp_path, capsys):
    assert main(["gui", "--screenshot", str(tmp_path / "p.png"), "--view", "plate-R"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["phototheo: plate R: No scan for station R."]
    assert (tmp_path / "p.png").is_file()


def test_screenshot_view_is_a_choice(tmp_path, capsys):
    assert main(["gui", "--screenshot", str(tmp_path / "p.png"), "--view", "plate-X"]) == 2
    assert "plate-X" in capsys.readouterr().err


def test_exaggeration_is_a_round_number_that_fits():
    rs = [Residual("1", 0, 0, 0.3, 0.4), Residual("2", 0, 0, 0.1, 0.0)]  # longest 0.5 px
    e = exaggeration_for(rs, 3000, 4000)  # diagonal 5000: at most 250 px drawn
    assert e == 500 and e * 0.5 <= 250
    assert exaggeration_for([], 100, 100) == 1.0


def test_solution_overlays_without_pixel_predictions_is_empty(window):
    result = window.solution.images["L"]
    assert result.points.u0 is None  # the example's plates have no interior orientation
    assert solution_overlays(result) == ([], [])
    assert solution_overlays(None) == ([], [])


def test_set_fiducial_does_and_undoes():
    class Plate:
        fiducials = ["old"]

    class Book:
        plates = {"L": Plate()}

    fb = Book()
    cmd = SetFiducial("L", 0, "old", "new")
    cmd.do(fb)
    assert fb.plates["L"].fiducials == ["new"]
    cmd.undo(fb)
    assert fb.plates["L"].fiducials == ["old"]


def test_run_keeps_its_old_signature(tmp_path):
    assert run(None, str(tmp_path / "w.png")) == 0


def test_scan_texts_in_russian(window):
    from app.i18n import current_language
    from app.scan.reader import ScanError
    from core.base.messages import message_of, render

    window.set_language("ru")
    err = ScanError("too_big", "a.tif", width=50000, height=40000, mpx="2000", limit="1000")
    said = render(message_of(err), current_language())  # what the plate panel shows
    assert said == ("a.tif: 50000 × 40000 = 2000 Мпикс — больше 1000 Мпикс, "
                    "которые открывает программа")
    assert window.plates.boxes["R"].title() == "Снимок R"
    assert window.plates.panels["L"].message.text() == "Для станции L нет скана."
    assert window.plates.panels["L"].view.tr("residual vectors × %1") == "векторы поправок × %1"
    window.set_language("en")
    assert window.plates.boxes["R"].title() == "Plate R"


@pytest.mark.parametrize("attempt", [1, 2])
def test_a_screenshot_with_scans_still_loading_ends_cleanly(tmp_path, attempt):
    """A cold scan cache: the plates' loaders still read the scans when the picture is saved;
    the run waits for them rather than let Python end under running threads (an abort)."""
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    env = {k: v for k, v in os.environ.items() if k != "HOME"}
    env.update(HOME=str(tmp_path), XDG_CACHE_HOME=str(tmp_path / "cache"),
               QT_QPA_PLATFORM="offscreen")
    run = subprocess.run([sys.executable, "-m", "app", "gui",
                          str(root / "resources" / "samples" / "scanned_pair.csv"),
                          "--screenshot", str(tmp_path / "shot.png")],
                         cwd=root, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])  # -6: aborted
    assert (tmp_path / "shot.png").stat().st_size > 10_000


def test_a_screenshot_of_the_plates_stage_shows_both_scans_read(make_window, tmp_path,
                                                                monkeypatch):
    """--view plates waits for the scans, as --view plate-L does: never the loaders' bars."""
    import time

    from app.gui import save_screenshot
    from app.gui.plates import plate_panel

    real = plate_panel.pyr.build

    def slow(*args, **kw):  # a big scan: still read when the picture would be taken
        time.sleep(2.0)
        return real(*args, **kw)

    monkeypatch.setattr(plate_panel.pyr, "build", slow)
    root = Path(__file__).resolve().parents[2]
    window = make_window()
    for st in "LR":
        window.plates.panels[st].cache_root = tmp_path / "cache"  # cold: read now
    assert window.files.open_file(str(root / "resources" / "samples" / "scanned_pair.csv"))
    assert save_screenshot(window, str(tmp_path / "plates.png"), "plates", (1024, 700)) == 0
    for st in "LR":
        panel = window.plates.panels[st]
        assert panel.view.pyramid is not None and not panel.progress.isVisible()
