"""The sample's synthetic scans: the fiducial marks found on the picture give back the known
affine distortion, and the point targets lie where the interior orientation puts them."""

import json

import numpy as np
import pytest
from PIL import Image

from core.photo.interior import Fiducial, fit_interior
from core.run import io
from resources import samples
from tests.synthetic.synth_plate import FIDUCIALS_MM, PITCH_MM, scan_size, true_interior

SAMPLES = io.Path(samples.__file__).parent
TRUTH = json.loads((SAMPLES / "scanned_pair.truth.json").read_text())


def _centre(img: np.ndarray, u: float, v: float, half: int = 105):
    """Centroid of the dark mark (a cross in a ring, symmetric about its centre) near (u, v): the
    window holds the whole mark and stops short of its label."""
    u0, v0 = int(round(u)) - half, int(round(v)) - half
    win = img[v0:v0 + 2 * half + 1, u0:u0 + 2 * half + 1].astype(float)
    # Darkness below the emulsion, linear in how much of a pixel the ink covers (a threshold
    # would bias a mark drawn at a fractional position). The emulsion's shade varies along u, so
    # it is taken per column from the window's top and bottom rows, which the mark never reaches.
    bg = np.concatenate([win[:5], win[-5:]]).mean(axis=0)
    w = np.clip(bg[None, :] - win, 0.0, None)
    vv, uu = np.mgrid[0:win.shape[0], 0:win.shape[1]]
    return u0 + (w * uu).sum() / w.sum(), v0 + (w * vv).sum() / w.sum()


@pytest.mark.parametrize("st", ["L", "R"])
def test_marks_found_on_the_scan_recover_the_known_affine(st):
    img = np.asarray(Image.open(SAMPLES / f"scanned_pair_{st}.png"))
    assert img.dtype == np.uint8 and img.shape == (scan_size()[1], scan_size()[0])
    book = io.load(SAMPLES / "scanned_pair.csv").plates[st]
    found = []
    for f in book.fiducials:  # start from the book's measurement, as a person clicks near it
        u, v = _centre(img, f.u_px, f.v_px)
        found.append(Fiducial(f.name, *FIDUCIALS_MM[f.name], u, v))
        true = TRUTH["plates"][st]["fiducials_px"][f.name]
        assert np.hypot(u - true[0], v - true[1]) < 0.3  # px: drawn sub-pixel, found by centroid
    r = fit_interior("affine", found, pixel_mm=PITCH_MM)
    sx, sz, rot, shear = TRUTH["plates"][st]["distortion"]
    assert r.scale_x_ppm == pytest.approx(sx, abs=60) and r.scale_z_ppm == pytest.approx(sz, abs=60)
    assert r.rotation_deg == pytest.approx(rot, abs=0.002)
    assert r.non_orthogonality_deg == pytest.approx(shear, abs=0.003)
    assert r.sigma0_um < 3.0  # drawn marks, found without the book's 0.3 px noise
    h = true_interior(st)
    np.testing.assert_allclose(r.H[:2, :2], h[:2, :2], rtol=0, atol=1.5e-6)  # mm/px: 70 ppm
    np.testing.assert_allclose(r.H[:2, 2], h[:2, 2], rtol=0, atol=0.01)  # mm: half a px


def test_point_targets_are_drawn_at_their_true_pixels():
    img = np.asarray(Image.open(SAMPLES / "scanned_pair_L.png"))
    for name, (u, v) in TRUTH["plates"]["L"]["points_px"].items():
        ui, vi = int(round(u)), int(round(v))
        assert img[vi, ui] >= 240, name  # the white dot at the centre of the ring
        assert img[vi, ui + 60] < 200  # the grey emulsion beside it
