"""``phototheo gsi FILE --station L|R [--ref POINT] [--ref-azimuth ANGLE] [-o OUT.csv]`` (§11).

Writes one station's table (point, λ, β) as a field book reads it. Bad input is exit 2 with one
line on stderr naming the file and the line, never a traceback.
"""

from __future__ import annotations

import sys
from pathlib import Path

from app.cli_common import direction_angle
from core.base import atomic
from core.base.errors import FieldBookError, printable
from core.base.vocab import STATIONS, plain
from core.book.gsi import (
    OTHER_STATION,
    GsiError,
    average_faces,
    read_gsi_file,
    reference_note,
    station_directions,
    table_csv,
)

EXIT_OK, EXIT_BAD_INPUT = 0, 2


def add_parser(sub) -> None:
    g = sub.add_parser("gsi", help="directions of one station from a Leica GSI file")
    g.add_argument("file", metavar="FILE", help="GSI-8 or GSI-16 file of the theodolite")
    g.add_argument("--station", choices=plain(STATIONS), required=True,
                   help="the station the theodolite stood on")
    g.add_argument("--ref", metavar="POINT",
                   help="the reference sight (default: the other station, R for L, L for R)")
    g.add_argument("--ref-azimuth", type=direction_angle, metavar="ANGLE",
                   help="its direction angle (default: the base frame, 90° at L, 270° at R)")
    g.add_argument("-o", "--output", metavar="OUT.csv", help="write the table here, not stdout")


def run(args) -> int:
    path = Path(args.file)
    try:
        try:
            gsi = read_gsi_file(path)  # a regular file, bounded, streamed: never a FIFO's hang
        except FieldBookError as exc:
            print(f"phototheo: {printable(exc.one_line())}", file=sys.stderr)
            return EXIT_BAD_INPUT
        if gsi.problems:
            raise GsiError(gsi.problems[0], str(path), gsi.problem_count)
        directions = average_faces(gsi.readings)
        rows = station_directions(directions, args.station, args.ref, args.ref_azimuth,
                                  str(path))
    except GsiError as exc:
        print(f"phototheo: {exc.one_line()}", file=sys.stderr)
        return EXIT_BAD_INPUT
    ref = args.ref or OTHER_STATION[args.station]
    frame = "base frame" if args.ref_azimuth is None else f"azimuth of {ref} {args.ref_azimuth:g}°"
    note = next((reference_note(d) for d in directions if d.point == ref), ref)
    comment = f"{path.name}, {gsi.format} {gsi.unit}, station {args.station}, {note}, {frame}"
    out = table_csv(rows, args.station, comment, base_frame=args.ref_azimuth is None)
    if args.output:
        try:
            atomic.write_text(args.output, out)  # all or nothing, every byte checked
        except atomic.WriteError as exc:
            print(f"phototheo: {printable(exc)}", file=sys.stderr)
            return EXIT_BAD_INPUT
    else:
        sys.stdout.write(out)
    return EXIT_OK
