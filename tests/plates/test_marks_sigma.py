"""The σ reported for a found mark is its true error's size (§12): error / σ has an RMS near 1
on rendered plates of every shape, clean and noisy, and on the bundled scanned sample, whose
marks Pillow drew a few hundredths of a pixel off their points (no noise to tell)."""

import io
import json
import math
from importlib.resources import files

import numpy as np
import pytest
from PIL import Image

from core.photo.interior import Fiducial
from core.photo.marks.find import find_marks
from core.run import io as books
from tests.synthetic.marks_synth import as_uint8, as_uint16, render

LAYOUT = {"A": (-25.0, 0.0), "B": (25.0, 0.0), "C": (0.0, 18.0), "D": (0.0, -18.0),
          "E": (-24.0, 17.0), "F": (24.0, -17.0), "G": (-24.0, -17.0), "H": (24.0, 17.0)}


def _ratios(kind, noisy, seed):
    rng = np.random.default_rng(100 + seed)
    half = rng.uniform(0.5, 0.9)
    kw = dict(kind=kind, pitch=0.04, half_mm=half, size_mm=(60.0, 46.0), layout=LAYOUT,
              shift=tuple(rng.uniform(-60, 60, 2)), turn_deg=rng.uniform(-2.5, 2.5),
              dark=bool(seed % 2))
    if noisy:
        kw.update(blur=rng.uniform(1.0, 1.5), noise=4.0, grain=0.04, scratch=True)
    else:
        kw.update(blur=rng.uniform(0.8, 1.2), structure=False)
    plate = render(seed, **kw)
    if noisy:  # JPEG: block errors no pixel's noise shows
        buf = io.BytesIO()
        Image.fromarray(as_uint8(plate.image)).save(buf, "JPEG", quality=85)
        image = np.asarray(Image.open(buf)).astype(float)
    else:
        image = as_uint16(plate.image).astype(float)
    layout = [Fiducial(n, x, z) for n, (x, z) in LAYOUT.items()]
    res = find_marks(image, layout, 0.04, kind=kind, size_mm=2 * half, search_px=100)
    out = []
    assert sum(m.found for m in res.marks) >= 6  # a scratch may take a mark or two
    for m in (m for m in res.marks if m.found):
        tu, tv = plate.truth[m.name]
        out += [(m.u - tu) / m.sigma_u, (m.v - tv) / m.sigma_v]
    return out


@pytest.mark.parametrize("noisy", [False, True], ids=["clean", "noisy"])
@pytest.mark.parametrize("kind", ["cross", "dot", "ring", "corner"])
def test_error_over_sigma_has_an_rms_near_one_on_rendered_plates(kind, noisy):
    """Three seeded plates of eight marks each: up to 48 ratios. σ from the noise alone gave
    an RMS of 2.4 (rings) to 7 (crosses) on the clean plates, 14 on the sample."""
    r = np.array([x for seed in range(3) for x in _ratios(kind, noisy, seed)])
    rms = math.sqrt(float((r ** 2).mean()))
    assert 0.5 < rms < 2.0, rms


def test_error_over_sigma_has_an_rms_near_one_on_the_bundled_sample():
    samples = files("resources.samples")
    fb = books.load(str(samples / "scanned_pair.csv"))
    truth = json.loads((samples / "scanned_pair.truth.json").read_text())["plates"]["L"]
    plate = fb.plates["L"]
    image = np.asarray(Image.open(str(samples / "scanned_pair_L.png")))
    layout = [Fiducial(f.name, f.x_mm, f.z_mm) for f in plate.fiducials]
    res = find_marks(image, layout, plate.pixel_mm)
    r = []
    for m in res.marks:
        tu, tv = truth["fiducials_px"][m.name]
        r += [(m.u - tu) / m.sigma_u, (m.v - tv) / m.sigma_v]
    rms = math.sqrt(float(np.mean(np.square(r))))
    assert res.all_found and 0.5 < rms < 2.0, rms
