"""Leica GSI import (§11): files written here from known readings read back to 1e-6°.

The files are written by this test's own word builder, in whole steps of each unit's last digit
(0.1 mgon, 0.00001°, 0.1″, 0.0001 mil), so that the readings are exact and any error is the
reader's. Collimation c and index error i are whole steps too: the faces must cancel them.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as hst

from app.cli import main
from core.base.angles import wrap180
from core.book.cells import parse_cell
from core.book.fieldbook import Settings
from core.book.gsi import (
    GsiError,
    Reading,
    average_faces,
    parse_gsi,
    read_gsi,
    station_directions,
)
from core.run import io
from tests.synthetic.gsi_write import angle_data, sample_text, synthetic_readings, write_gsi

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "resources" / "samples"
TOL = 1e-6  # degrees

# unit → (digit, degrees per step, steps in a full circle)
UNITS = {"gon": ("2", 0.9e-5, 400 * 10**5), "deg": ("3", 1e-5, 360 * 10**5),
         "dms": ("4", 1 / 36000, 360 * 36000), "mil": ("5", 360 / 6400 * 1e-4, 6400 * 10**4)}


def _data(steps: int, unit: str, width: int) -> str:
    steps %= UNITS[unit][2]
    if unit == "dms":  # ddd mm ss s
        d, rest = divmod(steps, 36000)
        m, s = divmod(rest, 600)
        return f"{d}{m:02d}{s:03d}".rjust(width, "0")
    return str(steps).rjust(width, "0")


def _block(n, point, hz_steps, v_steps, unit, gsi16, extra=""):
    w = 16 if gsi16 else 8
    digit = UNITS[unit][0]
    words = [f"11{n:04d}+{point.rjust(w, '0')}", f"21.10{digit}+{_data(hz_steps, unit, w)}",
             f"22.10{digit}+{_data(v_steps, unit, w)}"]
    return ("*" if gsi16 else "") + " ".join(words) + (" " + extra if extra else "") + " "


# point, Hz (°), zenith (°): near 0 and 360 so that the faces straddle the wrap
POINTS = [("R", 47.0, 90.3), ("1", 0.001, 88.0), ("2", 359.998, 95.5), ("3", 180.0005, 80.25),
          ("4", 179.999, 101.0), ("5", 300.5, 89.9)]
C_STEPS, I_STEPS = 37, -23  # collimation (its effect c / sin z on Hz) and index error


def _steps(unit, deg):
    return round(deg / UNITS[unit][1])


def _file(unit, gsi16, distance=False):
    """Face I on every point, then face II in reverse order, as a surveyor observes a set."""
    full = UNITS[unit][2]
    lines, n = [], 1
    for name, hz, z in POINTS:
        lines.append(_block(n, name, _steps(unit, hz) + C_STEPS, _steps(unit, z) + I_STEPS,
                            unit, gsi16, "31..00+" + "0" * (15 if gsi16 else 7) + "1"
                            if distance else ""))
        n += 1
    for name, hz, z in reversed(POINTS):
        lines.append(_block(n, name, _steps(unit, hz) + full // 2 - C_STEPS,
                            full - _steps(unit, z) + I_STEPS, unit, gsi16))
        n += 1
    return "\r\n".join(lines) + "\r\n"


def _expected(unit):
    step = UNITS[unit][1]
    ref = _steps(unit, POINTS[0][1]) * step
    return {name: ((_steps(unit, hz) * step - ref + 90.0) % 360.0, 90.0 - _steps(unit, z) * step)
            for name, hz, z in POINTS[1:]}


def _close(a, b):
    return abs(wrap180(a - b)) < TOL


@pytest.mark.parametrize("gsi16", [False, True], ids=["GSI-8", "GSI-16"])
@pytest.mark.parametrize("unit", list(UNITS))
def test_both_faces_across_the_wrap_cancel_collimation_and_index(unit, gsi16):
    gsi = read_gsi(_file(unit, gsi16, distance=True))
    assert gsi.format == ("GSI-16" if gsi16 else "GSI-8") and gsi.unit == unit
    assert [r.face for r in gsi.readings] == [1] * 6 + [2] * 6
    dirs = average_faces(gsi.readings)
    assert all(d.both_faces and d.faces == "I+II" for d in dirs)
    step = UNITS[unit][1] * 3600
    for d in dirs:
        assert d.index_arcsec == pytest.approx(I_STEPS * step, abs=1e-6)
        assert d.hz_faces_arcsec == pytest.approx(C_STEPS * step, abs=1e-6)
    rows = station_directions(dirs, "L")
    assert [r.point for r in rows] == ["1", "2", "3", "4", "5"]  # R: the reference, no row
    for r in rows:
        lam, beta = _expected(unit)[r.point]
        assert _close(r.lam, lam) and abs(r.beta - beta) < TOL, (r, lam, beta)
        assert 0.0 <= r.lam < 360.0


def test_literal_words_of_the_leica_manual():
    # 197.23700 gon; 100 gon; 123°45'56.0"; 123.45670°; 1234.5670 mil
    g = read_gsi("110002+00130021 21.102+19723700 22.102+10000000 31..00+00045179 "
                 "51....+0000+000\n")
    assert g.readings == [Reading(1, "130021", 197.237 * 0.9, 90.0)]
    dms = read_gsi("*110001+0000000000000007 21.104+0000000012345560 22.104+0000000009000000\n")
    assert dms.readings[0].hz == pytest.approx(123 + 45 / 60 + 56 / 3600, abs=1e-12)
    assert read_gsi("110001+00000007 21.103+12345670 22.103+09000000").readings[0].hz == \
        pytest.approx(123.4567, abs=1e-12)
    mil = read_gsi("110001+00000007 21.105+12345670 22.105+16000000").readings[0]
    assert mil.hz == pytest.approx(1234.567 * 360 / 6400, abs=1e-12) and mil.v == 90.0


def test_a_point_in_one_face_is_kept_and_marked_and_two_readings_give_their_spread():
    text = "\n".join([
        _block(1, "R", 0, _steps("gon", 90.0), "gon", False),
        _block(2, "7", 1_000_000, _steps("gon", 80.0), "gon", False),  # 9°, face I only
        _block(3, "8", 2_000_000, 4_000_000, "gon", False),  # 18°, 36° zenith
        _block(4, "8", 2_000_010, 3_999_980, "gon", False),  # again: 1 mgon and 2 mgon apart
        _block(5, "8", 22_000_004, 36_000_010, "gon", False),  # face II
        _block(6, "R", 20_000_000, 40_000_000 - _steps("gon", 90.0), "gon", False),
    ])
    dirs = {d.point: d for d in average_faces(read_gsi(text).readings)}
    one = dirs["7"]
    assert one.faces == "I" and not one.both_faces and one.hz_faces_arcsec is None
    assert one.hz == pytest.approx(9.0, abs=1e-12)
    two = dirs["8"]
    assert two.faces == "2I+II" and two.n_face1 == 2 and two.n_face2 == 1
    assert two.spread_hz_arcsec == pytest.approx(10 * 0.9e-5 * 3600, abs=1e-6)
    assert two.spread_v_arcsec == pytest.approx(20 * 0.9e-5 * 3600, abs=1e-6)
    # each face averaged first: face I 18.000045°, face II 18.0000036°, then their mean
    face1 = (2_000_000 + 2_000_010) / 2 * 0.9e-5
    face2 = (22_000_004 - 20_000_000) * 0.9e-5
    assert two.hz == pytest.approx((face1 + face2) / 2, abs=1e-9)
    rows = {r.point: r for r in station_directions(list(dirs.values()), "R", ref="R",
                                                   ref_azimuth=10.0)}
    assert rows["7"].lam == pytest.approx(19.0, abs=1e-9) and "R" not in rows


def test_reference_sight_any_point_with_an_azimuth_keeps_its_row():
    dirs = average_faces(read_gsi(_file("deg", False)).readings)
    rows = station_directions(dirs, "R", ref="3", ref_azimuth=200.0)
    by = {r.point: r for r in rows}
    assert set(by) == {"1", "2", "3", "4", "5"} and _close(by["3"].lam, 200.0)
    assert _close(by["1"].lam, 200.0 + (0.001 - 180.0005))
    base = {r.point: r for r in station_directions(dirs, "R", ref="R")}
    assert _close(base["1"].lam, 270.0 + 0.001 - 47.0)  # base frame at R: + 270°


BAD = [  # text, line, kind, the word named (or "")
    ("110001+0000000R 21.102+00000000 22.102+10000000\n110002+0000001 21.102+1 22.102+1\n",
     2, "bad_word", "110002+0000001"),
    ("110001+0000000R 21.107+00000000 22.102+10000000\n", 1, "unit", "21.107+00000000"),
    ("110001+0000000R 21.102+00000000 22.102+10000000\n110002+00000001 22.102+09500000\n",
     2, "no_hz", ""),
    ("110001+0000000R 21.102+00000000\n", 1, "no_v", ""),
    ("21.102+00000000 22.102+10000000\n", 1, "no_point", ""),
    ("110001+0000000R 21.102+00000000 22.102+10000000\n\n110002+00000001 21.103+00000000 "
     "22.103+09000000\n", 3, "mixed_units", "21.103+00000000"),
    ("110001+0000000R 21.102+00000000 22.102+10000000\n*110002+0000000000000001 "
     "21.102+0000000000000000 22.102+0000000010000000\n", 2, "mixed_format",
     "*110002+0000000000000001"),
    ("*110001+000000000000000R 21.102+00000000 22.102+10000000\n", 1, "bad_word",
     "21.102+00000000"),
    ("110001+0000000R 21.104+00061000 22.104+09000000\n", 1, "bad_angle", "21.104+00061000"),
    ("110001+0000000R 21.102+00000000 22.102-01000000\n", 1, "range", "22.102-01000000"),
    ("110001+0000000R 21.102+0000A000 22.102+10000000\n", 1, "bad_angle", "21.102+0000A000"),
    ("110001+0000000R 21.102+00000000 21.102+00000000 22.102+10000000\n", 1, "twice",
     "21.102+00000000"),
    ("", 0, "empty", ""),
    ("\r\n  \r\n", 0, "empty", ""),
    ("410001+00000013 42....+000TREES\n", 0, "no_sightings", ""),
]


@pytest.mark.parametrize("text, line, kind, word", BAD, ids=[b[2] for b in BAD])
def test_each_bad_input_names_its_line_and_word(text, line, kind, word):
    problems = parse_gsi(text).problems
    assert problems and (problems[0].line, problems[0].kind, problems[0].word) == \
        (line, kind, word)
    with pytest.raises(GsiError) as err:
        read_gsi(text, "f.gsi")
    one = err.value.one_line()
    assert one.startswith("f.gsi: ") and "\n" not in one
    assert (f"line {line}" in one) == bool(line) and word in one


def test_every_bad_line_is_listed_and_good_blocks_still_read():
    text = BAD[0][0] + "110003+00000002 21.102+01000000 22.102+10000000\n110004+0000003\n"
    g = parse_gsi(text)
    assert sorted({p.line for p in g.problems}) == [2, 4]  # each bad word of line 2
    assert [r.point for r in g.readings] == ["R", "2"]


def test_no_reference_sight_is_an_error_naming_the_point():
    dirs = average_faces(read_gsi(_file("gon", False)).readings)
    with pytest.raises(GsiError, match="'L'.*R, 1, 2"):
        station_directions(dirs, "R")
    with pytest.raises(GsiError, match="'X9'"):
        station_directions(dirs, "L", ref="X9", ref_azimuth=10.0)


def test_the_writer_rounds_to_the_last_digit_and_reads_back():
    assert angle_data(359.999999, "gon") == "00000000"  # rounds up to the full circle: zero
    assert angle_data(123 + 45 / 60 + 56.04 / 3600, "dms") == "12345560"
    sights = synthetic_readings(["1", "2"], [10.0, 350.0], [1.5, -2.0], "L", 73.5, 5.0)
    g = read_gsi(write_gsi(sights, "mil", True))
    rows = {r.point: r for r in station_directions(average_faces(g.readings), "L",
                                                   ref_azimuth=73.5)}
    res = 360 / 6400 * 1e-4  # the collimation c/sin z is rounded on each face: half a step
    assert _close(rows["1"].lam, 10.0) or abs(wrap180(rows["1"].lam - 10.0)) < res
    assert abs(rows["2"].beta + 2.0) < res


# -- the command line -----------------------------------------------------------------------


def _write(tmp_path, text, name="set.gsi"):
    path = tmp_path / name
    path.write_bytes(text.encode("ascii"))
    return path


@pytest.mark.parametrize("text, line, kind, word", BAD, ids=[b[2] for b in BAD])
def test_cli_bad_input_exit_2_and_one_line(tmp_path, capsys, text, line, kind, word):
    path = _write(tmp_path, text)
    assert main(["gsi", str(path), "--station", "L"]) == 2
    err = capsys.readouterr()
    assert err.out == ""
    lines = err.err.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0] and "Traceback" not in err.err
    assert (f"line {line}" in lines[0]) == bool(line)


def test_cli_usage_errors_are_one_line(tmp_path, capsys):
    path = _write(tmp_path, _file("gon", False))
    for argv in (["gsi", str(path)], ["gsi", str(path), "--station", "X"],
                 ["gsi", str(path), "--station", "L", "--ref-azimuth", "abc"],
                 ["gsi", str(tmp_path / "missing.gsi"), "--station", "L"],
                 ["gsi", str(path), "--station", "R"],  # no sighting of L
                 ["gsi", str(path), "--station", "L", "-o", str(tmp_path / "no" / "x.csv")]):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("phototheo: "), (argv, err)


@pytest.mark.parametrize("unit", ["gon", "dms"])
def test_cli_round_trip_gsi_csv_field_book(tmp_path, capsys, unit):
    path = _write(tmp_path, _file(unit, unit == "dms"))
    out = tmp_path / "left.csv"
    assert main(["gsi", str(path), "--station", "L", "-o", str(out)]) == 0
    assert capsys.readouterr().out == ""
    fb = io.load(out)
    assert list(fb.stations) == ["L"] and fb.settings.base_azimuth == 90.0
    t = fb.stations["L"]
    expected = _expected(unit)
    assert t.column("point") == list(expected)
    for p, lam, beta in zip(t.cells("point"), t.cells("lam"), t.cells("beta"), strict=True):
        assert _close(parse_cell("lam", lam, fb.settings), expected[p][0])
        assert abs(parse_cell("beta", beta, fb.settings) - expected[p][1]) < TOL
    # without -o the same table goes to stdout
    assert main(["gsi", str(path), "--station", "L"]) == 0
    assert capsys.readouterr().out == out.read_text(encoding="utf-8")


def test_cli_in_a_fresh_process_has_no_traceback(tmp_path):
    path = _write(tmp_path, BAD[1][0])
    run = subprocess.run([sys.executable, "-m", "app", "gsi", str(path), "--station", "L"],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and len(run.stderr.strip().splitlines()) == 1
    assert "line 1" in run.stderr and "21.107+00000000" in run.stderr


# -- the bundled samples: reproducible, and they give back the general pair's directions ------


SAMPLE_MAKING = {"L": ("gon", False, 17.25), "R": ("dms", True, 301.4)}


@pytest.mark.parametrize("station", ["L", "R"])
def test_samples_are_made_from_the_general_pair(station, tmp_path, capsys):
    fb = io.load(SAMPLES / "general_pair.csv")
    unit, gsi16, orientation = SAMPLE_MAKING[station]
    path = SAMPLES / f"general_pair_{station}.gsi"
    text = sample_text(fb.stations[station], station, fb.settings.base_azimuth, unit, gsi16,
                       orientation)
    assert path.read_bytes().decode("ascii") == text  # scripts/make_gsi_samples.py wrote it
    azimuth = fb.settings.base_azimuth + (0.0 if station == "L" else 180.0)
    out = tmp_path / "t.csv"
    assert main(["gsi", str(path), "--station", station, "--ref-azimuth", str(azimuth),
                 "-o", str(out)]) == 0
    got = io.load(out).stations[station].to_frame().set_index("point")
    book = fb.stations[station].to_frame().set_index("point")
    s = Settings()
    for p in book.index:
        d_lam = wrap180(parse_cell("lam", got.loc[p, "lam"], s)
                        - parse_cell("lam", book.loc[p, "lam"], s)) * 3600
        d_beta = (parse_cell("beta", got.loc[p, "beta"], s)
                  - parse_cell("beta", book.loc[p, "beta"], s)) * 3600
        # point 3: face I only, keeps c / sin z and i (12″, 8″); point 5: a second pointing 1″ off
        lam_limit, beta_limit = {"3": (12.5, 8.5), "5": (0.3, 0.3)}.get(p, (0.05, 0.05))
        assert abs(d_lam) < lam_limit and abs(d_beta) < beta_limit, (p, d_lam, d_beta)


def test_gsi_tables_with_the_plates_x_z_solve_like_the_book_in_the_base_frame(tmp_path, capsys):
    """Both samples in the base frame, the book's x, z beside them: `phototheo solve` reads the
    book and finds the same angles as the typed book solved with --frame base (§5)."""
    import json

    book = io.load(SAMPLES / "general_pair.csv")
    wide = io.wide_table(book).set_index("point")
    for st in ("L", "R"):
        out = tmp_path / f"{st}.csv"
        assert main(["gsi", str(SAMPLES / f"general_pair_{st}.gsi"), "--station", st,
                     "-o", str(out)]) == 0
        t = io.load(out).stations[st].to_frame().set_index("point")
        wide[f"lambda_{st}"] = t["lam"].reindex(wide.index)
        wide[f"beta_{st}"] = t["beta"].reindex(wide.index)
    focal = "".join(f"# focal_{s}: {f}\n" for s, f in book.focal.items())
    merged = tmp_path / "merged.csv"
    merged.write_text(focal + "# base_azimuth: 90\n" + wide.reset_index().to_csv(index=False))
    capsys.readouterr()
    assert main(["solve", str(merged), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)["images"]
    assert main(["solve", str(SAMPLES / "general_pair.csv"), "--json", "--frame", "base"]) == 0
    want = json.loads(capsys.readouterr().out)["images"]
    for st in ("L", "R"):
        for angle in ("alpha", "omega", "kappa"):
            d = wrap180(got[st][f"{angle}_deg"] - want[st][f"{angle}_deg"]) * 3600
            # point 3 (one face, c = 12″) moves the solution by a fraction of its σ
            assert abs(d) < 2 * want[st]["sigma_arcsec"][angle], (st, angle, d)


@settings(max_examples=200, deadline=None)
@given(hst.floats(0.0, 359.99999, allow_nan=False), hst.floats(0.01, 179.99, allow_nan=False),
       hst.sampled_from(list(UNITS)), hst.booleans())
def test_any_reading_written_reads_back_within_half_a_last_digit(hz, v, unit, gsi16):
    from tests.synthetic.gsi_write import Sighting

    face2 = v > 90.0  # half the cases as face II readings, V beyond 180°
    v_read = 360.0 - v if face2 else v
    g = read_gsi(write_gsi([Sighting("P1", hz, v_read)], unit, gsi16))
    (r,) = g.readings
    half = UNITS[unit][1] / 2 + 1e-12
    assert abs(wrap180(r.hz - hz)) <= half and abs(r.v - v_read) <= half
    assert r.face == (2 if face2 else 1)
