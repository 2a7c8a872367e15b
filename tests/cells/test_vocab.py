"""One vocabulary: typed settings, every constant once, the synthetic scene and σ = 0."""

import json
import re
import subprocess
import sys
from dataclasses import fields
from pathlib import Path

import pytest

from core.base import vocab
from core.base.vocab import AngleUnit, Frame, Model, SolveStatus, Station, Vertical
from core.book.fieldbook import Settings
from core.run import io
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import ImpossibleScene, synthetic_pair
from tests.synthetic.synth_objects import scene

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "resources" / "samples" / "general_pair.csv"


def test_members_are_their_strings_and_settings_keep_members():
    assert Model.CONVERGENT == "convergent" and f"{Station.L}" == "L"
    s = Settings(model="uniform", frame="base", angle_unit="gon", vertical="zenith")
    assert s.model is Model.UNIFORM and s.frame is Frame.BASE
    assert s.angle_unit is AngleUnit.GON and s.vertical is Vertical.ZENITH
    s.model = "convergent"  # as the window and the readers set it
    assert s.model is Model.CONVERGENT
    assert json.loads(json.dumps({"model": s.model})) == {"model": "convergent"}


def test_a_value_naming_no_member_stays_as_typed_and_is_reported_plainly():
    s = Settings(model="oblique")
    assert s.model == "oblique"
    assert s.validate() == ["model must be one of ('general', 'convergent', 'uniform'), "
                            "not 'oblique'"]


def test_the_solution_status_is_the_enum():
    fb, _ = synthetic_pair(2, 8)
    r = solve_fieldbook(fb)
    assert r.images["L"].status is SolveStatus.CONVERGED and r.success


def test_the_command_line_offers_the_enums_values():
    from app.cli import build_parser

    solve = build_parser()._subparsers._group_actions[0].choices["solve"]
    choices = {a.dest: a.choices for a in solve._actions if a.choices}
    assert choices["model"] == ("general", "convergent", "uniform")
    assert choices["angles"] == tuple(AngleUnit) and choices["vertical"] == tuple(Vertical)
    assert all(type(c) is str for c in choices["frame"])  # argparse's message shows them plainly


_NON_DEFAULT = {"model": "convergent", "frame": "base", "base_azimuth": 37.5, "angle_unit": "gon",
                "vertical": "zenith", "sigma_xz_um": 7.5, "sigma_dir_arcsec": 2.0,
                "weighted": True, "plate": "18x24", "adjustment": "combined",
                "sigma_enh_m": 0.05, "variance_components": True}


def test_csv_round_trip_keeps_every_setting(tmp_path):
    assert set(_NON_DEFAULT) == {f.name for f in fields(Settings)}  # a new setting joins here
    fb, _ = synthetic_pair(3, 6)
    fb.settings = Settings(**_NON_DEFAULT)
    assert all(getattr(fb.settings, k) != getattr(Settings(), k) for k in _NON_DEFAULT)
    io.write_csv(fb, tmp_path / "a.csv")
    back = io.load(tmp_path / "a.csv")
    assert back.settings == fb.settings
    assert back.settings.model is Model.CONVERGENT


def test_plate_sizes_are_read_in_one_place():
    from app.plots import is_plate, plate_half

    assert vocab.plate_mm("18x24") == (240.0, 180.0) == vocab.plate_mm("24 × 18 см")
    assert vocab.plate_mm("huge") is None and vocab.plate_mm("0x18") is None
    assert plate_half("9x12") == (60.0, 45.0) and plate_half("?") == (90.0, 65.0)
    assert not is_plate("huge") and is_plate(vocab.DEFAULT_PLATE)


# Literals that must be written only in core/base/vocab.py.
_ONCE = [r"180\.0 / math\.pi \* 3600", r"206264\.8", r'"\.phototheo"', r'\{"lam": "lambda"\}',
         r'= \(?"13x18"', r"\(180\.0, 130\.0\)", r"PLATE_X, PLATE_Z = 90\.0", r"def _blank\(",
         r'MODELS = \("general"', r'UNITS = \("deg"']


_LATER: set[str] = set()  # files allowed to keep a literal for now (none)


@pytest.mark.parametrize("pattern", _ONCE)
def test_each_constant_is_written_once(pattern):
    where = [str(p.relative_to(ROOT)) for d in ("core", "app") for p in (ROOT / d).rglob("*.py")
             if re.search(pattern, p.read_text(encoding="utf-8"))
             and str(p.relative_to(ROOT)) not in _LATER]
    assert where in ([], ["core/base/vocab.py"]), where


def test_an_impossible_truth_raises_instead_of_looping():
    back_to_back = {"L": (0.0, 0.0, 0.0), "R": (180.0, 0.0, 0.0)}  # the cameras look apart
    with pytest.raises(ImpossibleScene, match="of 4 points fall on both plates"):
        synthetic_pair(0, 4, truth=back_to_back)
    with pytest.raises(ImpossibleScene):
        scene(0, 4, angles=back_to_back)
    fb, _ = synthetic_pair(0, 4)  # a possible one still draws its points
    assert len(fb.stations["L"]) == 4


def _solve(*args):
    out = subprocess.run([sys.executable, "-m", "app", "solve", str(SAMPLE), "--json", *args],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    return out


@pytest.mark.parametrize("zero", ["0", "0.00", "0e0", "-0"])
def test_sigma_dir_zero_is_no_weighting(zero):
    out = _solve("--weighted", "--sigma-dir", zero)
    assert out.returncode == 0, out.stderr
    plain = json.loads(_solve().stdout)
    assert json.loads(out.stdout)["images"] == plain["images"]


def test_a_negative_sigma_dir_is_one_line():
    out = _solve("--sigma-dir", "-1")
    assert out.returncode == 2 and out.stderr.count("\n") == 1
    assert "--sigma-dir" in out.stderr and "0 (no weighting) or positive" in out.stderr


def test_an_unknown_choice_is_named_plainly():
    out = _solve("--model", "oblique")
    assert out.returncode == 2 and out.stderr.count("\n") == 1
    assert "(choose from 'general', 'convergent', 'uniform')" in out.stderr, out.stderr


def test_predicting_on_an_unsolved_image_says_so():
    # Found by mypy: ImageResult.cov is None without a solution and predict() then failed with
    # "cov_theta must be 3×3 (α, ω, κ), not ()", a message about an argument nobody passed.
    from core.photo.predict import predict_image
    from core.solve.solver import solve_image

    r = solve_image([10.0], [1.0], [0.5], [3.0], 190.0)  # one point: the general model needs 2
    assert r.status is SolveStatus.TOO_FEW and r.cov is None
    with pytest.raises(ValueError, match="image L has no solution to predict from"):
        predict_image(r, [12.0], [1.0])


def test_the_quick_blank_checks_never_say_more_than_is_blank():
    """all_filled / all_empty decide at C speed for text and answer False when unsure, so the
    callers' cell-by-cell way (is_blank) still decides NaN, None and numbers."""
    import math

    from core.base.vocab import all_empty, all_filled

    assert all_filled(["a", " 1 ", "x"]) and not all_filled(["a", "  ", "x"])
    assert not all_filled(["a", None]) and not all_filled(["a", 1.5]) and all_filled([])
    assert all_empty(["", "  ", "\t"]) and not all_empty(["", "b"])
    assert not all_empty(["", math.nan]) and not all_empty([None])  # unsure: not claimed
    for cells in (["a", "  "], ["", ""], ["x", "y"], ["", "\xa0"]):
        if all_filled(cells):
            assert not any(vocab.is_blank(c) for c in cells)
        if all_empty(cells):
            assert all(vocab.is_blank(c) for c in cells)
