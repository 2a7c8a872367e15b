"""The plate view on a small synthetic scan: fitting, zoom about the cursor, clicks to (u, v),
dragging markers, predictions, the panel's loader and its messages."""

from __future__ import annotations

import time

import numpy as np
import pytest
import tifffile
from PIL import Image
from PySide6.QtCore import QEvent, QPoint, QPointF, Qt
from PySide6.QtGui import QMouseEvent, QWheelEvent
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication

from app.gui.plates.plate_panel import PlatePanel
from app.scan import pyramid as pyr
from app.scan.overlay import Mark, Prediction, Residual

W, H = 1200, 900
DOT = (437, 211)  # the one bright pixel of the scan


@pytest.fixture
def scan(tmp_path):
    a = np.full((H, W), 60, np.uint8)
    a[::100, :] = 90  # a faint grid, so the levels have something to show
    a[DOT[1], DOT[0]] = 255
    path = tmp_path / "plate.tif"
    tifffile.imwrite(path, a, compression="zlib", tile=(128, 128))
    return path


def _open_panel(qtbot, tmp_path, scan) -> PlatePanel:
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.resize(900, 700)
    p.show()
    qtbot.waitExposed(p)
    p.open(str(scan))
    with qtbot.waitSignal(p.loaded, timeout=20000):
        pass
    QApplication.processEvents()
    return p


@pytest.fixture
def panel(qtbot, tmp_path, scan):
    return _open_panel(qtbot, tmp_path, scan)


def _wheel(view, pos: QPoint, notches: float) -> None:
    ev = QWheelEvent(QPointF(pos), QPointF(view.viewport().mapToGlobal(pos)), QPoint(0, 0),
                     QPoint(0, int(120 * notches)), Qt.MouseButton.NoButton,
                     Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(view.viewport(), ev)


def _mouse(view, kind, pos: QPoint, buttons) -> None:
    ev = QMouseEvent(kind, QPointF(pos), QPointF(view.viewport().mapToGlobal(pos)),
                     Qt.MouseButton.LeftButton if kind != QEvent.Type.MouseMove
                     else Qt.MouseButton.NoButton, buttons, Qt.KeyboardModifier.NoModifier)
    QApplication.sendEvent(view.viewport(), ev)


def _drag(view, start: QPoint, end: QPoint) -> None:
    left = Qt.MouseButton.LeftButton
    _mouse(view, QEvent.Type.MouseButtonPress, start, left)
    for t in np.linspace(0, 1, 6)[1:]:
        p = start + (end - start) * float(t)
        _mouse(view, QEvent.Type.MouseMove, QPoint(int(p.x()), int(p.y())), left)
    _mouse(view, QEvent.Type.MouseButtonRelease, end, Qt.MouseButton.NoButton)


def test_the_scan_opens_fitted(panel):
    view = panel.view
    assert panel.message.isHidden()
    assert view.pyramid is not None and view.pyramid.width == W
    shown = view.mapFromScene(view.image_rect()).boundingRect()
    vp = view.viewport().rect()
    assert vp.contains(shown.adjusted(1, 1, -1, -1))
    # it fills the viewport in one direction (fitInView keeps a margin of a few pixels)
    assert max(shown.width() / vp.width(), shown.height() / vp.height()) > 0.97


def test_a_click_maps_to_the_pixel_drawn_under_it(panel, qtbot):
    """Find the bright pixel in the picture as drawn, click there with a real mouse event: the
    (u, v) reported is that pixel's (pixel centres are integers, §9)."""
    view = panel.view
    view.centre_on(DOT[0] + 0.3, DOT[1] - 0.2, scale=6.0)
    QApplication.processEvents()
    grab = view.viewport().grab().toImage()
    g = np.array([[grab.pixelColor(x, y).red() for x in range(grab.width())]
                  for y in range(0, grab.height())])
    ys, xs = np.nonzero(g > 200)
    assert 20 < len(xs) < 60  # one scan pixel drawn 6 × 6
    at = QPoint(int(round(xs.mean())), int(round(ys.mean())))
    with qtbot.waitSignal(view.clicked) as sig:
        QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                         at)
    u, v = sig.args
    assert abs(u - DOT[0]) < 0.5 and abs(v - DOT[1]) < 0.5
    # and a click three screen pixels to the right is half a scan pixel further
    with qtbot.waitSignal(view.clicked) as sig2:
        QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton,
                         Qt.KeyboardModifier.NoModifier, at + QPoint(3, 0))
    assert sig2.args[0] - u == pytest.approx(0.5, abs=1e-6)


def test_zoom_about_the_cursor_keeps_the_point_under_it(panel):
    view = panel.view
    pos = QPoint(200, 150)
    before = view.scene_point(QPointF(pos))
    s0 = view.scale_factor()
    for notches in (1, 1, 2, -1, 3):
        _wheel(view, pos, notches)
        after = view.scene_point(QPointF(pos))
        assert abs(after.x() - before.x()) <= 1.0 / view.scale_factor()
        assert abs(after.y() - before.y()) <= 1.0 / view.scale_factor()
    assert view.scale_factor() == pytest.approx(s0 * 2 ** (6 / 3), rel=1e-6)


def test_tiles_come_from_the_level_matching_the_scale(panel):
    view = panel.view
    assert view.level_for_scale(1.0) == 0 and view.level_for_scale(2.0) == 0
    assert view.level_for_scale(0.51) == 0 and view.level_for_scale(0.5) == 1
    assert view.level_for_scale(0.26) == 1 and view.level_for_scale(0.25) == 2
    view.centre_on(600, 450, scale=0.3)
    view._tiles.clear()
    view.viewport().repaint()
    assert view._tiles and {k for k, _x, _y in view._tiles} == {1}


def test_a_drag_pans_and_is_not_a_click(panel, qtbot):
    view = panel.view
    view.centre_on(600, 450, scale=1.0)
    centre = view.scene_point(QPointF(view.viewport().rect().center()))
    clicks = []
    view.clicked.connect(lambda u, v: clicks.append((u, v)))
    _drag(view, QPoint(400, 300), QPoint(300, 250))
    moved = view.scene_point(QPointF(view.viewport().rect().center()))
    assert clicks == []
    assert moved.x() - centre.x() == pytest.approx(100, abs=1.5)
    assert moved.y() - centre.y() == pytest.approx(50, abs=1.5)


def test_a_marker_drags_to_a_new_position(panel, qtbot):
    view = panel.view
    view.centre_on(500, 400, scale=2.0)
    view.set_marks([Mark("7", 500.0, 400.0), Mark("F1", 100, 100, "fiducial")])
    QApplication.processEvents()
    at = view.mapFromScene(QPointF(500, 400))
    clicks = []
    view.clicked.connect(lambda u, v: clicks.append((u, v)))
    with qtbot.waitSignal(view.moved) as sig:
        _drag(view, at, at + QPoint(20, -10))
    name, u, v = sig.args
    assert name == "7" and clicks == []  # a drag is no measurement
    with qtbot.waitSignal(view.clicked) as sig2:  # a click in place on a marker is one
        QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton,
                         Qt.KeyboardModifier.NoModifier, at + QPoint(20, -10))
    assert abs(sig2.args[0] - 510) < 0.6 and abs(sig2.args[1] - 395) < 0.6
    assert u == pytest.approx(510, abs=0.6) and v == pytest.approx(395, abs=0.6)


def test_next_unmeasured_centres_on_each_prediction_in_turn(panel):
    view = panel.view
    view.set_predictions([Prediction("A", 100, 700, 4, 1, 9), Prediction("B", 1000, 200)])
    panel.go_to_next()
    c = view.scene_point(QPointF(view.viewport().rect().center()))
    assert panel.selected == "A" and abs(c.x() - 100) < 2 and abs(c.y() - 700) < 2
    panel.go_to_next()
    c = view.scene_point(QPointF(view.viewport().rect().center()))
    assert panel.selected == "B" and abs(c.x() - 1000) < 2 and abs(c.y() - 200) < 2
    assert view.scale_factor() >= 1.0


def test_prediction_ellipse_has_the_1_sigma_axes():
    p = Prediction("A", 0, 0, cov_uu=9.0, cov_uv=0.0, cov_vv=4.0)
    assert p.ellipse() == pytest.approx((3.0, 2.0, 0.0))
    q = Prediction("B", 0, 0, cov_uu=5.0, cov_uv=4.0, cov_vv=5.0)  # axes along the diagonals
    a, b, angle = q.ellipse()
    assert (a, b, angle) == pytest.approx((3.0, 1.0, 45.0))


def test_overlays_and_the_loupe_draw(panel, qtbot):
    view = panel.view
    view.set_marks([Mark("1", DOT[0], DOT[1])])
    view.set_predictions([Prediction("2", 800, 600, 400, 100, 300)])
    view.set_residuals([Residual("1", DOT[0], DOT[1], 0.5, -0.25)], 200)
    panel.loupe_box.setChecked(True)
    view.centre_on(DOT[0], DOT[1], scale=3.0)
    spot = view.viewportTransform().map(QPointF(*DOT))  # the screen pixel holding DOT's centre
    at = QPoint(int(spot.x()), int(spot.y()))
    _mouse(view, QEvent.Type.MouseMove, at, Qt.MouseButton.NoButton)
    img = view.viewport().grab().toImage()
    # the loupe, top right, shows the bright pixel magnified 8× at its centre
    side = (2 * 12 + 1) * 8
    cx, cy = view.viewport().width() - 10 - side // 2, 10 + side // 2
    assert img.pixelColor(cx - 2, cy - 2).red() > 200
    assert "× 200" in view.tr("residual vectors × %1").replace("%1", "200")
    assert panel.where.text().startswith("u ")


def test_the_panel_names_a_bad_scan(qtbot, tmp_path):
    p = PlatePanel("R", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    (tmp_path / "broken.tif").write_bytes(b"II*\0" + b"\0" * 10)
    for name, words in (("gone.tif", "not there"), ("broken.tif", "truncated")):
        p.open(str(tmp_path / name))
        p.wait_loaded()
        assert words in p.message.text() and name in p.message.text()
        assert p.view.pyramid is None


def test_reopening_uses_the_cache(panel, scan, monkeypatch, qtbot):
    assert pyr.load_cached(scan, panel.cache_root) is not None

    def no(*_a, **_k):
        raise AssertionError("decoded again")

    monkeypatch.setattr(pyr, "build", no)
    panel.open(str(scan))
    with qtbot.waitSignal(panel.loaded, timeout=5000):
        pass
    assert panel.view.pyramid is not None and panel.message.isHidden()


def test_keys_zoom_and_fit(panel):
    view = panel.view
    s0 = view.scale_factor()
    QTest.keyClick(view, Qt.Key.Key_Plus)
    QTest.keyClick(view, Qt.Key.Key_Plus)
    assert view.scale_factor() == pytest.approx(2 * s0)
    QTest.keyClick(view, Qt.Key.Key_Minus)
    assert view.scale_factor() == pytest.approx(2 ** 0.5 * s0)
    QTest.keyClick(view, Qt.Key.Key_0)
    assert view.scale_factor() == pytest.approx(s0)


def test_a_replaced_scan_ignores_the_old_loaders_result(qtbot, tmp_path, scan):
    other = tmp_path / "other.tif"
    tifffile.imwrite(other, np.zeros((300, 200), np.uint8), compression="zlib")
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.open(str(scan))
    p.open(str(other))  # at once: the first one's signals, if any come, are not shown
    with qtbot.waitSignal(p.loaded, timeout=20000):
        pass
    qtbot.wait(50)
    assert p.view.pyramid is not None and p.view.pyramid.width == 200


def test_16_bit_is_stretched_and_the_contrast_control_clips(qtbot, tmp_path):
    a = np.tile(np.linspace(1000, 2000, 400).astype(np.uint16), (300, 1))
    path = tmp_path / "g16.tif"
    tifffile.imwrite(path, a)
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.open(str(path))
    p.wait_loaded()
    view = p.view
    lut = view._lut
    assert view.clip_percent == 0.5  # a 16-bit scan starts stretched between 0.5 and 99.5 %
    assert p.contrast.value() == 5
    assert lut[1000] == 0 and lut[2000] == 255 and 100 < lut[1500] < 155
    p.contrast.setValue(100)  # 10 % clipped at each end
    assert view.clip_percent == 10.0
    assert view._lut[1100] == 0 and view._lut[1900] == 255
    left, right = view._tile_image(0, 0, 0), view._tile_image(0, 1, 0)  # tiles are 256 wide
    assert left.pixelColor(0, 0).red() == 0 and right.pixelColor(399 - 256, 0).red() == 255


def test_an_rgb_scan_keeps_its_colours(qtbot, tmp_path):
    a = np.zeros((200, 300, 3), np.uint8)
    a[..., 0] = 200
    a[..., 2] = 50
    Image.fromarray(a).save(tmp_path / "c.png")
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.open(str(tmp_path / "c.png"))
    p.wait_loaded()
    c = p.view._tile_image(0, 0, 0).pixelColor(10, 10)
    assert (c.red(), c.green(), c.blue()) == (200, 0, 50)


def test_cancel_stops_the_build_and_says_so(qtbot, tmp_path, scan, monkeypatch):
    from app.scan.reader import Cancelled

    started = []

    def slow_build(source, root, progress=None, cancelled=None, preview=None):
        started.append(True)
        while not cancelled():
            time.sleep(0.005)
        raise Cancelled

    monkeypatch.setattr(pyr, "build", slow_build)
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    qtbot.addWidget(p)
    p.open(str(scan))
    qtbot.waitUntil(lambda: bool(started))
    assert p.cancel_button.isVisibleTo(p)
    p.cancel_button.click()
    qtbot.wait(20)
    assert p.message.text() == "Opening was cancelled."
    assert p.view.pyramid is None and p.loader is None
    assert not p.cancel_button.isVisibleTo(p)


def test_a_scan_truncated_while_shown_is_let_go_with_a_message(qtbot, tmp_path):
    a = np.full((H, W), 60, np.uint8)
    path = tmp_path / "raw.tif"
    tifffile.imwrite(path, a)  # uncompressed: shown straight from the mapped file
    p = _open_panel(qtbot, tmp_path, path)
    p.view.centre_on(600, 450, scale=2.0)  # level 0: the file's own pages
    p.view.viewport().repaint()
    assert p.message.isHidden()
    with open(path, "r+b") as f:
        f.truncate(4096)
    p.view._tiles.clear()  # tiles drawn before are kept as copies: make it read the file again
    with qtbot.waitSignal(p.view.source_lost, timeout=5000):
        p.view.viewport().repaint()
    assert p.view.pyramid is None
    qtbot.waitUntil(lambda: p.message.isVisible())
    assert "changed on disk" in p.message.text()


def test_the_cursor_read_out_is_the_point_a_click_there_measures(panel, qtbot):
    view = panel.view
    view.centre_on(DOT[0] + 0.3, DOT[1] - 0.2, scale=6.0)
    QApplication.processEvents()
    at = QPoint(41, 37)
    with qtbot.waitSignal(view.cursor_moved) as moved:
        QTest.mouseMove(view.viewport(), at)
    with qtbot.waitSignal(view.clicked) as clicked:
        QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton,
                         Qt.KeyboardModifier.NoModifier, at)
    assert moved.args == pytest.approx(clicked.args, abs=1e-9)


def test_names_of_marks_at_the_scan_s_edges_stay_in_view(panel):
    """A fitted scan fills the view's width: a name drawn right of a mark near the right edge
    ran out of the view; there it is drawn on the mark's left."""
    from app.gui.plates.plate_items import MarkerItem, label_rect

    view = panel.view
    view.fit()
    view.set_marks([Mark("F3", W - 8.0, 450.0, "fiducial"), Mark("F1", 8.0, 450.0, "fiducial"),
                    Mark("point 1107", W - 20.0, 100.0)])
    QApplication.processEvents()
    items = [i for i in view.scene().items() if isinstance(i, MarkerItem)]
    assert len(items) == 3
    shown = view.viewport().rect()
    for item in items:
        where = item.deviceTransform(view.viewportTransform()).mapRect(
            label_rect(item, item.name))
        assert shown.left() <= where.left() and where.right() <= shown.right(), item.name


def test_a_scans_late_signals_after_its_panel_is_deleted_are_dropped(qtbot, tmp_path, scan):
    """A window closed while its scan is read: the loader's queued signals find the panel
    deleted and are dropped, not an error dialog (pytest-qt fails on any exception in a slot)."""
    p = PlatePanel("L", cache_root=tmp_path / "cache")
    p.open(str(scan))
    loader = p.loader
    loader.wait()  # its signals are queued now, for a panel about to go
    p.deleteLater()
    QApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    QApplication.processEvents()  # the signals delivered: nothing raised
    assert loader.isFinished()
