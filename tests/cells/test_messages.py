"""The solve path speaks in codes: every message it really makes is a ``Msg`` of the catalogue
and reads in Russian.

The cases below make the messages the way a person meets them (a cell typed, a book solved, a
plate fitted, a function called with a wrong argument); the list of codes they must cover is
section A of resources/messages/en/solve.py itself, read from the file, not a list kept here.
"""

import re
from pathlib import Path

import numpy as np
import pytest

from core.base.angles import parse_angle
from core.base.errors import AngleError, CellError, FieldBookError
from core.base.messages import Msg, message_of, render
from core.book.cells import parse_cell
from core.book.fieldbook import FieldBook, Settings, empty_table
from core.book.plate import PlateSetup, apply_plate_lines
from core.photo import geometry as g
from core.photo.interior import Fiducial, InteriorError, fit_interior
from core.photo.predict import predict, predict_image
from core.solve.solver import solve, solve_image
from resources.messages import ENGLISH
from tests.synthetic.synth import synthetic_image

ROOT = Path(__file__).resolve().parents[2]


def _raised(*calls, kinds=(ValueError,)):
    out = []
    for call in calls:
        with pytest.raises(kinds) as info:
            call()
        out.append(message_of(info.value))
    return out


def _cell_messages():
    cases = [
        ("lam", "12°60'", Settings()), ("lam", "12°30'75\"", Settings()),
        ("lam", "1.5°30'", Settings()), ("lam", "abc", Settings()), ("lam", "", Settings()),
        ("lam", "nan", Settings()), ("x", "abc", Settings()), ("x", "inf", Settings()),
        ("x", "", Settings()), ("x", "1e400", Settings()), ("use", "maybe", Settings()),
        ("point", "", Settings()),
        ("beta", "95", Settings()), ("beta", "-9", Settings(vertical="zenith")),
        ("point", "A\x1b[2JB", Settings()), ("x", True, Settings()),
    ]
    out = []
    for column, text, settings in cases:
        with pytest.raises((CellError, AngleError)) as info:  # both are ValueErrors
            parse_cell(column, text, settings)
        assert isinstance(info.value, ValueError)
        out.append(message_of(info.value))
    return out


def _table(rows, columns=("point", "lam", "beta", "x", "z")):
    t = empty_table(len(rows))
    for i, r in enumerate(rows):
        for c, v in zip(columns, r, strict=True):
            t.set(i, c, v)
    return t


def _book_messages():
    t = _table([("1", "10", "1", "484.637", "2"), ("2", "11", "1", "3", ""),
                ("2", "12", "1", "4", "2"), ("3", "13", "1", "5", "3"), ("", "", "", "6", "4"),
                ("4", "14", "1", "", "5")])
    fb = FieldBook({"L": t, "R": t.copy()}, {"L": 190.0, "R": -1.0}, Settings(), {})
    far = FieldBook({"L": t.copy()}, {"L": 1e308}, Settings(), {})
    free = FieldBook({"L": t.copy()}, {"L": 100.0}, Settings(plate="free"), {},
                     source_lines={"L": [4, 5, 6, 7, 8, 9]})
    bad = Settings()
    for key, value in (("model", "bogus"), ("frame", "north"), ("angle_unit", "rad"),
                       ("vertical", "up"), ("sigma_xz_um", 0.0), ("sigma_dir_arcsec", -1.0),
                       ("base_azimuth", 1000.0), ("weighted", "yes")):
        setattr(bad, key, value)
    wrong = FieldBook({"L": t.copy()}, {"L": 190.0}, bad, {})
    out = [p.message for book in (fb, far, free, wrong) for p in book.observations()[1]]
    out += _raised(lambda: FieldBook({"L": empty_table(0)}, {"L": 190.0}).checked_observations(),
                   kinds=FieldBookError)
    return out


def _solver_messages():
    (lam, beta, x, z), _ = synthetic_image(3, 8, sigma_xz_um=30.0)
    out = [solve_image(lam, beta, x, z, 190.0).message,
           solve_image(lam, beta, x, z, 190.0, max_iter=1).message,
           solve_image(lam[:1], beta[:1], x[:1], z[:1], 190.0).message]
    bad = lam.copy()
    bad[2] += 180.0
    out.append(solve_image(bad, beta, x, z, 190.0).message)
    zz = z.copy()
    zz[1] = np.nan
    out.append(solve_image(lam, beta, x, zz, 190.0).message)
    same = np.full(3, 10.0)
    xs, zs, _ = g.project(np.radians([10.0, 0, 0]), np.radians(same), np.radians(same / 10), 190)
    failed = solve_image(same, same / 10, xs, zs, 190.0)
    out.append(failed.message)
    obs, _ = FieldBook({"L": _table([("1", "10", "1", "3", "4")])}, {"L": 190.0}).observations()
    out += _raised(lambda: solve_image(lam, beta, x, z, 190.0, model="uniform"),
                   lambda: solve_image(lam, beta[:2], x, z, 190.0),
                   lambda: solve_image(lam, beta, x, z, -1.0),
                   lambda: solve_image(lam, beta, x, z, 190.0, use=[True]),
                   lambda: solve({"Q": obs["L"]}),
                   lambda: solve(obs, Settings(model="bogus")),
                   lambda: predict((0.0, 0.0, 0.0), [0.1], [0.0], 190.0, np.zeros((2, 2))),
                   lambda: predict_image(failed, [10.0], [1.0]))
    return out


def _interior_messages():
    marks = [Fiducial("1", -60, 60, 100, 100), Fiducial("2", 60, 60, 1100, 100),
             Fiducial("3", 60, -60, 1100, 1100), Fiducial("4", -60, -60, 100, 1100)]
    line = [Fiducial(str(i), i * 10.0, i * 10.0, 100 + i * 50.0, 100 + i * 50.0) for i in range(5)]
    out = _raised(lambda: fit_interior("bogus", marks),
                  lambda: fit_interior("affine", marks, pixel_mm=-1.0),
                  lambda: fit_interior("pitch"),
                  lambda: fit_interior("pitch", pixel_mm=0.01, principal_px=(np.nan, 1)),
                  lambda: fit_interior("affine", marks[:2]),
                  lambda: fit_interior("affine", [*marks, marks[0]]),
                  lambda: fit_interior("affine", [*marks[:3], Fiducial("4", np.nan, 0, 1, 1)]),
                  kinds=InteriorError)
    on_line = fit_interior("affine", line)
    out.append(on_line.message)
    out += _raised(lambda: on_line.to_mm(1.0, 1.0), kinds=InteriorError)
    square = [Fiducial(f.name, f.x_mm, f.z_mm, 100.0, 100.0) for f in marks]  # all in one pixel
    out.append(fit_interior("similarity", square).message)
    three = [Fiducial("1", 0, 0, 0, 0), Fiducial("2", 10, 0, 100, 0), Fiducial("3", 20, 0, 200, 0),
             Fiducial("4", 0, 10, 0, 100)]  # three on a line: no projective map
    out.append(fit_interior("projective", three).message)
    out += [fit_interior(model, marks).message for model in ("similarity", "affine", "projective")]
    out.append(fit_interior("pitch", marks, pixel_mm=0.1, principal_px=(600, 600)).message)
    return out


def _plate_messages():
    t = _table([("1", "10", "1", "3", "4", "10", "20"), ("2", "11", "1", "", "", "5", "6"),
                ("3", "12", "1", "", "", "", "6"), ("4", "13", "1", "", "", "5", "")],
               ("point", "lam", "beta", "x", "z", "u", "v"))
    fb = FieldBook({"L": t}, {"L": 190.0}, Settings(), {})
    out = [p.message for p in fb.observations()[1]]
    fb.plates["L"] = PlateSetup(None, "affine", None, None, [Fiducial("A", 0, 0, 1, 1)])
    out += [p.message for p in fb.observations()[1]]
    for key, value, line in (("interior_L", "helmert", 3), ("pixel_mm_L", "-1", 0),
                             ("pixel_mm_L", "inf", 0), ("principal_px_L", "inf", 4),
                             ("principal_px_L", "1 2 3", 0), ("fiducial_L", "A 1", 0)):
        out += _raised(lambda k=key, v=value, n=line: apply_plate_lines([(k, v, n)]),
                       kinds=FieldBookError)
    return out


def _angle_messages():
    return _raised(lambda: parse_angle("1e400", "deg"), lambda: parse_angle("1e400g", "gon"),
                   lambda: parse_angle("12", "rad"), kinds=(AngleError, ValueError))


MESSAGES = (_cell_messages() + _book_messages() + _solver_messages() + _interior_messages()
            + _plate_messages() + _angle_messages())
IDS = [getattr(m, "code", "?") + ":" + m[:30] for m in MESSAGES]


def _codes(m) -> set[str]:
    """The code of ``m`` and of every message or term inside it."""
    if not isinstance(m, Msg):
        return set()
    return {m.code}.union(*(_codes(a) for a in m.args.values()))


def _values(m) -> list[str]:
    """The arguments of ``m`` (and of the messages inside it) that are values, not words."""
    return [v for a in m.args.values()
            for v in (_values(a) if isinstance(a, Msg) else [str(a)])]


def _section_a() -> list[str]:
    text = (ROOT / "resources/messages/en/solve.py").read_text(encoding="utf-8")
    part = text.split("(section A) ---")[1].split("# --- end of section A ---")[0]
    return re.findall(r'^\s*"([a-z_]+\.[\w.]+)":', part, re.MULTILINE)


# Only a numerical accident on the way makes these (a step that overflows, a normal matrix or a
# projective map that turns singular after a regular start, a projective fit that needs more
# than 50 iterations), or the window alone (the base azimuth field); "use" is never empty (an
# empty cell is "used"), and the pitch model never fails nor counts marks.
UNREACHED = {"solve.diverged", "solve.singular", "interior.singular_projective",
             "interior.not_converged", "settings.direction", "term.column.use",
             "term.interior.pitch"}


@pytest.mark.parametrize("m", MESSAGES, ids=IDS)
def test_every_message_of_the_solve_path_is_a_code_of_the_catalogue(m):
    assert isinstance(m, Msg), m
    assert _codes(m) <= set(ENGLISH)
    assert render(m, "en") == str(m)  # the English text the CLI and the JSON print


# spelt as a file or a call spells them: true/false, solve_image's models, the Observations class
PROGRAM_NAMES = {"true", "false", "general", "convergent", "Observations"}


@pytest.mark.parametrize("m", MESSAGES, ids=IDS)
def test_every_message_of_the_solve_path_reads_in_russian(m):
    ru = render(m, "ru")
    assert ru != str(m)
    assert re.search("[а-яА-Я]", ru), ru
    # English words left are the values given (typed text, value lists) or the program's own
    # names
    given = set(re.findall(r"[a-zA-Z]+", " ".join(_values(m)))) | PROGRAM_NAMES
    words = re.findall(r"\b[a-zA-Z]{4,}\b", ru)
    assert not [w for w in words if w not in given], (str(m), ru)


def test_the_cases_make_every_code_of_the_solve_path():
    """A code of section A that no case makes is dead or untested; a new code needs a case."""
    made = set().union(*(_codes(m) for m in MESSAGES))
    section = _section_a()
    assert len(section) > 70
    assert sorted(set(section) - made - UNREACHED) == []
    assert UNREACHED <= set(section)  # a code removed must leave this list too


def test_a_nested_message_renders_in_the_same_language():
    with pytest.raises(InteriorError) as info:
        fit_interior("affine", [Fiducial(str(i), i * 10.0, i * 10.0, 100 + i * 50.0,
                                         100 + i * 50.0) for i in range(4)]).to_mm(1.0, 1.0)
    m = message_of(info.value)
    assert m.code == "interior.failed" and m.args["reason"].code == "interior.on_a_line"
    assert str(m) == ("the affine interior orientation failed: the fiducial marks lie nearly on "
                      "a line: they do not determine the map")
    assert render(m, "ru") == ("внутреннее ориентирование «аффинное» не получилось: координатные "
                               "метки лежат почти на одной прямой и не определяют преобразование")


def test_a_problem_built_from_an_exception_keeps_the_message_object():
    fb = FieldBook({"L": _table([("1", "12°60'", "1", "3", "4")])}, {"L": 190.0})
    (p,) = fb.observations()[1]
    assert isinstance(p.message, Msg) and p.message.code == "angle.minutes"
    assert str(p) == ("station L, row 1, point '1', column 'lam': minutes must be below 60 in "
                      "“12°60'”")


def test_the_model_in_a_message_is_named_in_the_language():
    (lam, beta, x, z), _ = synthetic_image(3, 8)
    m = solve_image(lam[:1], beta[:1], x[:1], z[:1], 190.0).message
    assert m == "the general model needs at least 2 used points, this image has 1"
    assert render(m, "ru") == "для модели «общий случай» нужно не меньше 2 используемых точек, " \
                              "на снимке 1"
