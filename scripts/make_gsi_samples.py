"""Write the bundled GSI samples: the general pair's directions as a Leica theodolite records them.

Run: ``python scripts/make_gsi_samples.py`` (after ``make_samples.py``). The left station is a
GSI-8 file in gon, the right one GSI-16 in DMS; both faces with a collimation error of 12″ and an
index error of −8″, point 3 in face I only, point 5 pointed twice in face I, the circle's zero
turned to an arbitrary direction. ``tests/book/test_gsi.py`` checks that the files are what this
script writes and that ``phototheo gsi`` gives back the book's λ, β.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the synthetic truth: tests/

from core.run import io  # noqa: E402
from tests.synthetic.gsi_write import sample_text  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "resources" / "samples"
#: station → (unit, GSI-16, direction angle of the circle's zero)
MAKING = {"L": ("gon", False, 17.25), "R": ("dms", True, 301.4)}


def main() -> None:
    fb = io.load(OUT / "general_pair.csv")
    for station, (unit, gsi16, orientation) in MAKING.items():
        text = sample_text(fb.stations[station], station, fb.settings.base_azimuth, unit,
                           gsi16, orientation)
        (OUT / f"general_pair_{station}.gsi").write_bytes(text.encode("ascii"))
        print(f"wrote general_pair_{station}.gsi: {unit}, {'GSI-16' if gsi16 else 'GSI-8'}")


if __name__ == "__main__":
    main()
