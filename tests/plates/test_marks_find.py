"""Every fiducial mark of a synthetic plate found, judged, never invented
(core/photo/marks/find.py)."""

import math

import numpy as np
import pytest

from core.photo.interior import Fiducial
from core.photo.marks.find import FOUND, NOT_FOUND, REJECTED, MarksError, find_marks
from tests.synthetic.marks_synth import render

#: a small plate (60 × 46 mm at 0.04 mm/px: 1500 × 1150 px) so that a test takes a second
LAYOUT = {"A": (-25.0, 0.0), "B": (25.0, 0.0), "C": (0.0, 18.0), "D": (0.0, -18.0),
          "E": (-24.0, 17.0), "F": (24.0, -17.0)}
PITCH = 0.04


def _plate(seed=1, **kw):
    args = dict(pitch=PITCH, half_mm=0.6, size_mm=(60.0, 46.0), layout=LAYOUT,
                shift=(40.0, -25.0), turn_deg=2.5)
    args.update(kw)
    return render(seed, **args)


def _layout(plate, moved=None):
    lay = []
    for name, (x, z) in plate.layout.items():
        if name == moved:
            x += 0.06  # 1.5 px at 0.04 mm/px
        lay.append(Fiducial(name, x, z))
    return lay


def _errors(plate, res):
    return np.array([math.hypot(m.u - plate.truth[m.name][0], m.v - plate.truth[m.name][1])
                     for m in res.marks if m.status == FOUND])


@pytest.mark.parametrize("kind", ["cross", "dot", "ring", "corner"])
@pytest.mark.parametrize("dark", [True, False])
def test_every_shape_either_polarity_is_found_untold(kind, dark):
    plate = _plate(kind=kind, dark=dark, blur=1.2, noise=3.0, grain=0.03, scratch=True)
    res = find_marks(plate.image, _layout(plate), PITCH, search_px=160)
    assert res.config.kind == kind and res.config.polarity == (1 if dark else -1)
    assert res.all_found, [(m.name, m.message) for m in res.marks]
    err = _errors(plate, res)
    assert math.sqrt((err ** 2).mean()) <= 0.15 and err.max() < 1.0


@pytest.mark.parametrize("kind", ["cross", "dot", "ring", "corner"])
def test_a_clean_plate_is_found_to_five_hundredths_rms(kind):
    plate = _plate(seed=2, kind=kind, blur=0.8, structure=False)
    res = find_marks(plate.image, _layout(plate), PITCH, kind=kind, size_mm=1.2,
                     search_px=160)
    err = _errors(plate, res)
    assert len(err) == len(LAYOUT) and math.sqrt((err ** 2).mean()) <= 0.05


def test_a_covered_mark_is_not_found_and_gets_no_position():
    plate = _plate(covered=("C", "F"), noise=2.0)
    res = find_marks(plate.image, _layout(plate), PITCH, search_px=160)
    by = {m.name: m for m in res.marks}
    for name in ("C", "F"):
        assert by[name].status == NOT_FOUND and by[name].u is None and by[name].message
    assert sum(m.found for m in res.marks) == 4
    assert [f.measured for f in res.fiducials] == [m.found for m in res.marks]


def test_a_mark_off_its_calibrated_place_is_rejected():
    plate = _plate(noise=2.0)
    res = find_marks(plate.image, _layout(plate, moved="B"), PITCH, search_px=160)
    by = {m.name: m for m in res.marks}
    assert by["B"].status == REJECTED and "σ" in by["B"].message
    assert all(m.found for m in res.marks if m.name != "B")


@pytest.mark.parametrize("hint", [None, "cross"])
def test_marks_of_two_shapes_are_named(hint):
    """Told or not that the plate's marks are crosses, a dot among them is named, not found."""
    plate = _plate(kinds={"A": "dot", "E": "dot"}, noise=2.0)
    res = find_marks(plate.image, _layout(plate), PITCH, search_px=160, kind=hint)
    by = {m.name: m for m in res.marks}
    assert res.config.kind == "cross"
    for name in ("A", "E"):
        assert by[name].status == NOT_FOUND and "dot" in by[name].message


@pytest.mark.parametrize("how", ["all covered", "no marks"])
def test_a_plate_without_marks_finds_none(how):
    plate = _plate(covered=tuple(LAYOUT), noise=2.0)
    if how == "no marks":
        plate.image[:] = 150 + np.random.default_rng(0).normal(0, 3, plate.image.shape)
    res = find_marks(plate.image, _layout(plate), PITCH, search_px=160)
    assert not any(m.found for m in res.marks)
    assert all(m.u is None for m in res.marks)


@pytest.mark.parametrize("pitch", [2 * PITCH, PITCH / 2])
def test_a_pitch_off_by_two_is_a_named_error(pitch):
    plate = _plate()
    with pytest.raises(MarksError, match="pitch or the scan"):
        find_marks(plate.image, _layout(plate), pitch)


def test_a_mark_cut_off_by_the_scan_s_edge_is_not_found():
    plate = _plate(shift=(110.0, -25.0), turn_deg=0.5)  # B lies 15 px from the right edge
    res = find_marks(plate.image, _layout(plate), PITCH, search_px=160)
    by = {m.name: m for m in res.marks}
    assert by["B"].status == NOT_FOUND and "edge" in by["B"].message


@pytest.mark.parametrize("kind", ["cross", "dot", "ring"])
def test_a_partly_covered_mark_is_left_out_or_still_within_a_pixel(kind):
    """Labels over all but a sliver, half, and the edge of three marks: each is not found,
    rejected, or (what is left being symmetric enough) found within a pixel of the truth."""
    plate = _plate(kind=kind, noise=2.0)
    half = 0.6 / PITCH
    for name, frac in (("A", 0.0), ("B", 0.5), ("D", 0.8)):
        u, v = plate.truth[name]
        plate.image[int(v - 2 * half):int(v + 2 * half), int(u + frac * half):int(u + 2.5 * half)] \
            = 180
    res = find_marks(plate.image, _layout(plate), PITCH, search_px=160)
    err = _errors(plate, res)
    assert err.max() < 1.0
    assert sum(m.found for m in res.marks if m.name in "CEF") >= 2
