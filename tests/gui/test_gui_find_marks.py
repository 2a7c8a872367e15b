"""'Find marks' on the plate view (§12): the bundled scanned sample's fiducials found without a
click, placed in one undo step; a covered mark listed and left for a click."""

from __future__ import annotations

import json
import math
from importlib.resources import files

import numpy as np
import pytest
import tifffile

from core.marks.synth import as_uint8, render

SAMPLES = files("resources.samples")
TRUTH = json.loads((SAMPLES / "scanned_pair.truth.json").read_text())


@pytest.fixture
def scanned(make_window, tmp_path):
    from core import io

    fb = io.load(str(SAMPLES / "scanned_pair.csv"))
    w = make_window(fb)
    w.document.source = str(SAMPLES / "scanned_pair.csv")
    for panel in w.plates.panels.values():
        panel.cache_root = tmp_path / "cache"
    w.show()
    w.plates.refresh()
    w.plates.panels["L"].wait_loaded()
    return w


def test_find_marks_places_every_mark_in_one_undo_step(scanned):
    fb = scanned.document.fieldbook
    before = list(fb.plates["L"].fiducials)
    count = scanned.undo_stack.count()
    result = scanned.plates.find_marks("L")
    assert result is not None and result.all_found
    assert scanned.undo_stack.count() == count + 1
    truth = TRUTH["plates"]["L"]["fiducials_px"]
    for f in fb.plates["L"].fiducials:
        assert math.hypot(f.u_px - truth[f.name][0], f.v_px - truth[f.name][1]) < 0.15
    assert "All 8 fiducial marks found" in scanned.plates.panels["L"].message.text()
    scanned.undo_stack.undo()
    assert fb.plates["L"].fiducials == before


def test_a_covered_mark_is_listed_and_chosen_for_the_next_click(make_window, tmp_path):
    from core.fieldbook import FieldBook
    from core.interior import Fiducial
    from core.plate import PlateSetup

    layout = {"A": (-25.0, 0.0), "B": (25.0, 0.0), "C": (0.0, 18.0), "D": (0.0, -18.0),
              "E": (-24.0, 17.0), "F": (24.0, -17.0)}
    plate = render(3, pitch=0.04, half_mm=0.6, size_mm=(60.0, 46.0), layout=layout,
                   shift=(30.0, -20.0), noise=2.0, covered=("D",))
    tifffile.imwrite(tmp_path / "s.tif", as_uint8(plate.image))
    w = make_window()
    fb: FieldBook = w.document.fieldbook
    fb.plates["L"] = PlateSetup("s.tif", "affine", 0.04, None,
                                [Fiducial(n, x, z) for n, (x, z) in layout.items()])
    w.document.source = str(tmp_path / "book.csv")
    panel = w.plates.panels["L"]
    panel.cache_root = tmp_path / "cache"
    w.show()
    w.plates.refresh()
    panel.wait_loaded()
    result = w.plates.find_marks("L")
    found = {f.name: f for f in fb.plates["L"].fiducials}
    assert not found["D"].measured and sum(f.measured for f in found.values()) == 5
    assert not result.all_found
    assert "5 of 6" in panel.message.text() and "D:" in panel.message.text()
    assert panel.fiducial_target() == "D"  # the next click measures the covered mark
    errs = [math.hypot(f.u_px - plate.truth[n][0], f.v_px - plate.truth[n][1])
            for n, f in found.items() if f.measured]
    assert max(errs) < 0.3 and np.isfinite(errs).all()
