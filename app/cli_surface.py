"""``phototheo surface BOOK --cell M [-o DEM.tif] [--cloud OUT.ply|OUT.las] [--contours
INTERVAL --contours-out OUT.dxf] [--crs EPSG:CODE] [--json]`` (§15).

The surface of the object from both oriented, scanned plates: a DEM with its σ_H band, the
point cloud, the contours. Exit 0 done, 2 bad input (one line on stderr, no file written),
never a traceback. Every option is checked before the scans are read.
"""

from __future__ import annotations

import math
from pathlib import Path

from app.cli_common import say as _say
from core.base.errors import PhotoTheoError, printable
from core.base.messages import msg

EXIT_OK, EXIT_BAD_INPUT = 0, 2


def _length(text: str) -> float:
    try:
        return float(text.replace(",", "."))
    except ValueError:
        return math.nan


def add_parser(sub) -> None:
    s = sub.add_parser("surface", help="the object's surface from the pair: DEM, cloud, "
                       "contours (§15)")
    s.add_argument("file", metavar="BOOK", help="field book or project with both scans")
    s.add_argument("--cell", required=True, metavar="M", help="the DEM's cell (m)")
    s.add_argument("-o", "--output", metavar="DEM.tif", help="write the DEM as GeoTIFF")
    s.add_argument("--cloud", metavar="OUT", help="write the points (.ply or .las)")
    s.add_argument("--contours", metavar="INTERVAL", help="contour interval (m)")
    s.add_argument("--contours-out", metavar="OUT.dxf", help="write the contours as DXF")
    s.add_argument("--crs", metavar="EPSG:CODE", help="the CRS of E, N (else a local frame)")
    s.add_argument("--json", action="store_true", help="print one JSON object")


def _check(args) -> tuple[float, float | None, object]:
    """The cell, the contour interval and the CRS, or ``SurfaceError`` before any work."""
    from core.base.atomic import WriteError
    from core.surface import MAX_CELL_M, SurfaceError

    cell = _length(args.cell)
    if not (0.0 < cell <= MAX_CELL_M):
        raise SurfaceError(msg("surface.cell", cell=args.cell, most=MAX_CELL_M))
    for path, suffixes, code in ((args.output, (".tif", ".tiff"), "surface.dem_suffix"),
                                 (args.cloud, (".ply", ".las"), "surface.cloud_suffix"),
                                 (args.contours_out, (".dxf",), "surface.dxf_suffix")):
        if path and Path(path).suffix.lower() not in suffixes:
            raise SurfaceError(msg(code, path=path))
        if path and not Path(path).resolve().parent.is_dir():  # said now, not after the work
            raise WriteError(path, msg("surface.no_folder"))
    if (args.contours is None) != (args.contours_out is None):
        raise SurfaceError(msg("surface.contours"))
    interval = None
    if args.contours is not None:
        interval = _length(args.contours)
        if not (interval > 0 and math.isfinite(interval)):
            raise SurfaceError(msg("surface.interval", interval=args.contours))
    crs = None
    if args.crs:
        from core.surface.write import check_crs
        crs = check_crs(args.crs)
    return cell, interval, crs


def _images(fb, book: Path) -> dict:
    from app.cli_match import plate_images
    from core.surface import SurfaceError

    return plate_images(fb, book, ("L", "R"), SurfaceError, "surface.no_scan")


def run(args) -> int:
    from app.cli_common import notes_on_failure, one_line, print_json, say_notices
    from core.run import io
    from core.surface import surface
    from core.surface.contours import contours
    from core.surface.write import write_cloud, write_contours, write_geotiff

    book = Path(args.file)
    files: dict[str, str] = {}
    try:
        cell, interval, crs = _check(args)
        fb = io.load(book)
        with notes_on_failure(fb):
            fb.checked_observations(str(book))
            res = surface(fb, _images(fb, book), cell, source=str(book))
            lines = contours(res.dem, interval) if interval is not None else []
            if args.output:
                write_geotiff(args.output, res, crs)
                files["dem"] = args.output
            if args.cloud:
                write_cloud(args.cloud, res, crs)
                files["cloud"] = args.cloud
            if args.contours_out:
                write_contours(args.contours_out, lines)
                files["contours"] = args.contours_out
    except PhotoTheoError as exc:
        _say(one_line(exc, book))
        return EXIT_BAD_INPUT
    say_notices(fb, book)
    doc = {"surface": {"points": len(res.enh), "cells": res.cells,
                       "coverage": round(res.coverage, 6),
                       "sigma_H_median_m": _num(res.sigma_h_median), "files": files}}
    if args.json:
        print_json(doc)
    else:
        print(f"{printable(book)}: " + msg("surface.summary", points=len(res.enh),
                                            cells=res.cells, cell=cell,
                                            coverage=res.coverage,
                                            sigma=res.sigma_h_median))
    return EXIT_OK


def _num(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None
