"""Books the program once refused or read silently wrong: coordinates without directions,
unknown header keys, a bad book under a run nobody watches."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import least_squares

from core.photo import geometry as g
from core.photo.intersect import project
from core.run import io
from core.run.pipeline import solve_fieldbook

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "resources" / "samples"
TRUTH = {"L": (12.0, 0.8, 0.4), "R": (-9.0, 0.3, -0.2)}  # α, ω, κ in degrees


def _run(*args, timeout=120):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    return subprocess.run([sys.executable, "-m", "app", *map(str, args)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=timeout)


def _coordinates_book(tmp_path, n=8, seed=3):
    """Control points by E, N, H with x, z on both plates, and no λ, β column at all: the
    classic case of §10 (curvature off, so the truth is exact)."""
    rng = np.random.default_rng(seed)
    sl, sr = np.zeros(3), np.array([250.0, 0.0, 0.0])
    ml, mr = (g.rotation(*map(math.radians, TRUTH[s])) for s in "LR")
    lines = ["# focal_L: 190.0", "# focal_R: 190.0", "# station_L: 0 0 0",
             "# station_R: 250 0 0", "# curvature: off", "point,E,N,H,x_L,z_L,x_R,z_R"]
    for i in range(n):
        p = np.array([[rng.uniform(-300, 500), rng.uniform(1000, 2000), rng.uniform(-50, 200)]])
        (xl,), (zl,), _ = project(ml, 190.0, sl, p)
        (xr,), (zr,), _ = project(mr, 190.0, sr, p)
        e, nn, h = p[0]
        lines.append(f"K{i + 1},{e:.4f},{nn:.4f},{h:.4f},{xl:.5f},{zl:.5f},{xr:.5f},{zr:.5f}")
    path = tmp_path / "coordinates_only.csv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_a_book_of_coordinates_without_directions_solves(tmp_path):
    path = _coordinates_book(tmp_path)
    sol = solve_fieldbook(io.load(path))
    for st, (alpha, omega, kappa) in TRUTH.items():
        r = sol.images[st]
        assert r.success
        assert math.remainder(r.alpha_deg - alpha, 360) == pytest.approx(0, abs=2e-5)
        assert r.omega_deg == pytest.approx(omega, abs=2e-5)
        assert r.kappa_deg == pytest.approx(kappa, abs=2e-5)  # x, z rounded to 10 nm
    assert list(sol.objects.points.kind) == ["control"] * 8


def test_coordinates_only_agrees_with_scipy_on_the_computed_directions(tmp_path):
    """The directions computed from E, N, H and the orientation from them, again by hand."""
    path = _coordinates_book(tmp_path, seed=5)
    fb = io.load(path)
    sol = solve_fieldbook(fb)
    t = fb.stations["L"]
    e, n, h = (np.array([float(v) for v in fb.objects.table.cells(c)]) for c in "ENH")
    lam, beta = np.arctan2(e, n), np.arctan2(h, np.hypot(e, n))
    x = np.array([float(v) for v in t.cells("x")])
    z = np.array([float(v) for v in t.cells("z")])

    def resid(theta):
        m = g.rotation(*theta)
        d = np.column_stack([np.sin(lam), np.cos(lam), np.tan(beta)]) @ m.T
        return np.concatenate([190.0 * d[:, 0] / d[:, 1] - x, 190.0 * d[:, 2] / d[:, 1] - z])

    ref = least_squares(resid, [0.1, 0.0, 0.0], xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    r = sol.images["L"]
    got = np.radians([r.alpha_deg, r.omega_deg, r.kappa_deg])
    assert np.degrees(np.abs(np.remainder(got - ref + np.pi, 2 * np.pi) - np.pi)).max() < 1e-8


def test_the_command_line_solves_a_coordinates_book(tmp_path):
    out = _run("solve", _coordinates_book(tmp_path), "--json")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    assert set(doc["images"]) == {"L", "R"} and len(doc["object_points"]) == 8


def _with_header(tmp_path, *lines):
    path = tmp_path / "book.csv"
    path.write_text("\n".join(lines) + "\n" + (SAMPLES / "general_pair.csv").read_text(
        encoding="utf-8"), encoding="utf-8")
    return path


def test_an_unknown_header_key_is_named_with_the_key_it_resembles(tmp_path):
    fb = io.load(_with_header(tmp_path, "# modle: convergent", "# Survey of 1987: plates"))
    assert [m.code for m in fb.ignored] == ["read.unknown_key_like"]  # a comment is no key
    assert "'modle'" in fb.ignored[0] and "'model'" in fb.ignored[0]
    assert fb.settings.model == "general"  # the sample's own line, not the misspelt one


def test_the_command_line_says_each_ignored_key_in_one_line_and_solves(tmp_path):
    out = _run("solve", _with_header(tmp_path, "# modle: convergent", "# colour: red"),
               "--json")
    assert out.returncode == 0
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 2 and all(line.startswith("phototheo: ") for line in lines)
    assert "'modle'" in lines[0] and "did you mean 'model'" in lines[0]
    assert "'colour'" in lines[1] and "ignored" in lines[1]
    json.loads(out.stdout)


@pytest.mark.parametrize("name", sorted(p.name for p in SAMPLES.glob("*.csv")))
def test_no_sample_has_a_key_the_program_ignores(name):
    assert io.load(SAMPLES / name).ignored == []


def test_a_screenshot_of_a_bad_book_says_why_and_never_waits(tmp_path):
    text = (SAMPLES / "general_pair.csv").read_text(encoding="utf-8")
    bad = tmp_path / "bad.csv"
    bad.write_text(text.replace("# model: general", "# model: foo"), encoding="utf-8")
    out = _run("gui", bad, "--screenshot", tmp_path / "shot.png", timeout=60)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "model" in lines[0] and "Traceback" not in out.stderr
    assert not (tmp_path / "shot.png").exists()


def test_a_misspelt_column_is_named_with_the_column_it_resembles(tmp_path):
    text = (SAMPLES / "general_pair.csv").read_text(encoding="utf-8")
    bad = tmp_path / "typo.csv"
    bad.write_text(text.replace("point,lambda_L,", "point,lamda_L,", 1), encoding="utf-8")
    out = _run("solve", bad)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1  # the error and the likely cause on one line
    assert "no column lambda_L" in lines[0] and "'lamda_L'" in lines[0]
    assert "did you mean 'lambda_L'" in lines[0]


def test_a_note_column_is_said_and_the_book_solved(tmp_path):
    text = (SAMPLES / "general_pair.csv").read_text(encoding="utf-8")
    lines = text.splitlines()
    head = next(i for i, line in enumerate(lines) if line.startswith("point,"))
    lines = [*lines[:head], lines[head] + ",remark",
             *(line + ",seen twice" for line in lines[head + 1:])]
    book = tmp_path / "remark.csv"
    book.write_text("\n".join(lines) + "\n", encoding="utf-8")
    out = _run("solve", book, "--json")
    assert out.returncode == 0
    said = out.stderr.strip().splitlines()
    assert len(said) == 1 and "'remark'" in said[0] and "ignored" in said[0]


@pytest.mark.parametrize("command", ["fiducials", "match"])
def test_the_plate_commands_say_an_unknown_key_too(tmp_path, command):
    import shutil

    for f in SAMPLES.glob("scanned_pair*"):
        shutil.copy(f, tmp_path / f.name)
    book = tmp_path / "scanned_pair.csv"
    book.write_text("# fiducal_note: typo\n" + book.read_text(encoding="utf-8"),
                    encoding="utf-8")
    out = _run(command, book, "--json", timeout=300)
    assert out.returncode in (0, 1), out.stderr
    assert "'fiducal_note'" in out.stderr and len(out.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("command", ["solve", "fiducials", "match"])
def test_a_folder_given_for_a_book_is_called_a_folder(command):
    out = _run(command, SAMPLES)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "folder" in out.stderr
