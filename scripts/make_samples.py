"""Write the bundled example field books from a known truth (kept beside them for the tests).

Run: ``python scripts/make_samples.py``. Seeds are fixed, so the files only change when this
script does. Zeiss Photheo 19/1318: f = 190 mm, 13×18 cm plates; image noise 5 µm, theodolite 3″.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the synthetic truth: tests/

from core.run import io  # noqa: E402
from tests.synthetic.synth import synthetic_pair  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "resources" / "samples"

SAMPLES = [
    # name, model, seed, points, base (m), base azimuth (°), focal lengths, description
    ("general_pair", "general", 11, 12, 64.0, 73.5, (190.12, 189.87),
     "Quarry face, base 1: general case, small tilt and swing"),
    ("convergent_pair", "convergent", 12, 10, 48.0, 118.25, (190.0, 190.0),
     "Dam wall, convergent axes, horizontal"),
    ("uniform_pair", "uniform", 13, 9, 85.0, 301.0, (190.0, 190.0),
     "Landslide slope, both axes deviated by one skew angle"),
]


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, model, seed, n, base, az, focal, title in SAMPLES:
        fb, truth = synthetic_pair(seed, n, model, f=focal, base=base, base_azimuth=az)
        fb.meta.update({"name": title, "operator": "I. I. Ivanov", "date": "2026-06-15"})
        io.write_csv(fb, OUT / f"{name}.csv")
        (OUT / f"{name}.truth.json").write_text(json.dumps(truth, indent=1) + "\n")
        if name == "general_pair":
            io.save_project(fb, OUT / f"example{io.PROJECT_SUFFIX}")
            write_russian_excel_csv(fb, OUT / "general_pair_ru.csv")
            write_blunder(fb, truth)
        print(f"wrote {name}: {n} points, model {model}")
    write_survey()
    write_scanned_pair()
    write_surface_pair()


def write_surface_pair() -> None:
    """A textured hillside at 1–3 km on two scanned plates (§15): 480 × 348 px at 0.075 mm,
    oriented by 12 control points, for ``phototheo surface``; the truth is the scene's."""
    from tests.synthetic.synth_match import Scene, scene_book, write_scene

    sc = Scene(width=480, height=348, pitch_mm=0.075, seed=3)
    sc.render()
    fb, _ = scene_book(sc, n_control=12, n_match=0, seed=3)
    fb.meta.update({"name": "Hillside at 1–3 km on scanned plates, for the surface",
                    "operator": "I. I. Ivanov", "date": "2026-06-15"})
    write_scene(sc, fb, OUT, "surface_pair")
    print("wrote surface_pair: 12 control points, scans of 480 x 348 px")


def write_survey() -> None:
    """Stations, control points by directions and by coordinates, new points (§10)."""
    from tests.synthetic.synth_objects import objects_pair

    fb, truth = objects_pair(21, n_dir=8, n_coord=3, n_new=6)
    fb.meta.update({"name": "Valley slope at 1–3 km: stations, control and new points",
                    "operator": "I. I. Ivanov", "date": "2026-06-15"})
    io.write_csv(fb, OUT / "survey_pair.csv")
    (OUT / "survey_pair.truth.json").write_text(json.dumps(truth, indent=1) + "\n")
    print("wrote survey_pair: 8 + 3 control points, 6 new points")


def write_scanned_pair() -> None:
    """The general pair on scanned plates (§9): 8 fiducial marks per plate, a 1200 dpi scan
    with an affine distortion of a few hundred ppm, u, v instead of x, z for most points and
    control points left unmeasured; a small picture of each scan beside it."""
    from tests.synthetic.synth_plate import draw_scan, scanned_pair

    _, _, seed, n, base, az, focal, _ = SAMPLES[0]
    fb, truth = scanned_pair(seed, n, f=focal, base=base, base_azimuth=az)
    fb.meta.update({"name": "Quarry face, base 1, scanned plates (synthetic)",
                    "operator": "I. I. Ivanov", "date": "2026-06-15"})
    io.write_csv(fb, OUT / "scanned_pair.csv")
    (OUT / "scanned_pair.truth.json").write_text(json.dumps(truth, indent=1) + "\n")
    for st, plate in truth["plates"].items():
        draw_scan(OUT / f"scanned_pair_{st}.png", plate["fiducials_px"], plate["points_px"],
                  label=f"PhotoTheo synthetic scan, plate {st}, 1200 dpi")
    print(f"wrote scanned_pair: {n} points, scans of {truth['plates']['L']['scan_px']} px")


def write_blunder(fb, truth) -> None:
    """The general pair with one misread plate coordinate, for finding blunders in the plots."""
    fb = fb.copy()
    t = fb.stations["L"]
    row = 6  # point 7: one digit misread on the comparator, 0.09 mm
    t.loc[row, "x"] = f"{float(t.loc[row, 'x']) + 0.090:.4f}"
    fb.meta["name"] = "Quarry face, base 1, with a misread x on point 7 of the left plate"
    io.write_csv(fb, OUT / "blunder_pair.csv")
    truth = dict(truth, blunder={"station": "L", "point": "7", "column": "x", "error_mm": 0.09})
    (OUT / "blunder_pair.truth.json").write_text(json.dumps(truth, indent=1) + "\n")


def write_russian_excel_csv(fb, path: Path) -> None:
    """The same book as Russian Excel saves it: cp1251, ';' separators, decimal commas."""
    table = io.wide_table(fb)
    for c in table.columns:
        if c[0] in "xz":
            table[c] = table[c].str.replace(".", ",", regex=False)
    lines = [f"# focal_{s}: {str(f).replace('.', ',')}" for s, f in fb.focal.items()]
    lines += [f"# model: {fb.settings.model}",
              f"# sigma_xz_um: {str(fb.settings.sigma_xz_um).replace('.', ',')}",
              f"# sigma_dir_arcsec: {str(fb.settings.sigma_dir_arcsec).replace('.', ',')}"]
    lines += [f"# name: {fb.meta['name']} (русская таблица)", "# operator: И. И. Иванов"]
    lines.append(";".join(table.columns))
    lines += [";".join(map(str, row)) for row in table.itertuples(index=False)]
    path.write_bytes(("\r\n".join(lines) + "\r\n").encode("cp1251"))


if __name__ == "__main__":
    main()
