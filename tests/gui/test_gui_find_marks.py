"""'Find marks' on the plate view (§12): the bundled scanned sample's fiducials found without a
click, placed in one undo step; a covered mark listed and left for a click."""

from __future__ import annotations

import json
import math
from importlib.resources import files

import numpy as np
import pytest
import tifffile

from tests.synthetic.marks_synth import as_uint8, render

SAMPLES = files("resources.samples")
TRUTH = json.loads((SAMPLES / "scanned_pair.truth.json").read_text())


@pytest.fixture
def scanned(make_window, tmp_path):
    from core.run import io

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
    from core.book.fieldbook import FieldBook
    from core.book.plate import PlateSetup
    from core.photo.interior import Fiducial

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


def test_a_hinted_book_gives_the_window_the_marks_of_the_command_line(make_window, tmp_path,
                                                                      capsys):
    """The book's fiducial_mark_L / fiducial_size_L and pixel_mm_L reach the window's Find marks
    as they reach `phototheo fiducials`: the same statuses and positions, to 1e-9 px, on a plate
    where the hints change the answer (the size told, not guessed)."""
    from app.cli import main
    from core.photo.interior import Fiducial
    from core.photo.marks.find import find_marks
    from core.run import io

    layout = {"A": (-25.0, 0.0), "B": (25.0, 0.0), "C": (0.0, 18.0), "D": (0.0, -18.0),
              "E": (-24.0, 17.0), "F": (24.0, -17.0)}
    plate = render(5, pitch=0.04, half_mm=0.6, size_mm=(60.0, 46.0), layout=layout,
                   shift=(30.0, -20.0), noise=2.0, kinds={"F": "dot"})
    tifffile.imwrite(tmp_path / "s.tif", as_uint8(plate.image))
    lines = ["# scan_L: s.tif", "# interior_L: affine", "# pixel_mm_L: 0.04",
             "# fiducial_mark_L: cross", "# fiducial_size_L: 1.2"]
    lines += [f"# fiducial_L: {n} {x:g} {z:g}" for n, (x, z) in layout.items()]
    lines += ["point,lambda_L,beta_L,x_L,z_L", "1,10,1,2,3"]
    book = tmp_path / "book.csv"
    book.write_text("\n".join(lines) + "\n", encoding="utf-8")

    main(["fiducials", str(book), "--json"])
    cli = {m["name"]: m for m in json.loads(capsys.readouterr().out)["stations"]["L"]["marks"]}
    untold = find_marks(as_uint8(plate.image), [Fiducial(n, x, z) for n, (x, z) in
                                                 layout.items()], 0.04)
    assert [m.status for m in untold.marks] != [cli[n]["status"] for n in layout] or any(
        abs(m.u - cli[m.name]["u"]) > 1e-6 for m in untold.marks if m.found)  # hints matter

    w = make_window(io.load(str(book)))
    w.document.source = str(book)
    panel = w.plates.panels["L"]
    panel.cache_root = tmp_path / "cache"
    w.show()
    w.plates.refresh()
    panel.wait_loaded()
    result = w.plates.find_marks("L")
    assert result.config.kind == "cross"
    for m in result.marks:
        assert m.status == cli[m.name]["status"], m
        if m.found:
            assert (m.u, m.v) == pytest.approx((cli[m.name]["u"], cli[m.name]["v"]), abs=1e-9)
