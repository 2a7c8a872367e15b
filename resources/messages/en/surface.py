"""English: the surface of the object from the pair (§15, core/surface/, app/cli_surface.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    "surface.no_stations": "the surface needs both stations: give station_L and station_R "
                           "(E N H), or base_length and base_azimuth",
    "surface.no_scan": "plate {station} has no scan (give scan_{station}): nothing to match",
    "surface.not_oriented": "image {station} is not oriented ({why}): no surface without it",
    "surface.cell": "--cell {cell}: the DEM's cell must be a length in metres above 0 and at "
                    "most {most:g}",
    "surface.cell_too_large": "--cell {cell:g}: the area seen on both plates is only "
                              "{width:.0f} × {height:.0f} m: give a smaller cell",
    "surface.cell_too_small": "--cell {cell:g}: the DEM would have {cells:,} cells (at most "
                              "{most:,}): give a larger cell",
    "surface.no_overlap": "plates L and R show almost nothing in common ({share:.0%} of the "
                          "left plate can be on the right one): no surface",
    "surface.featureless": "plate {station} is featureless (only {share:.1%} of it has "
                           "texture above the noise of {noise:.1f} grey values): nothing to "
                           "match",
    "surface.too_few": "only {n:,} points were matched on both plates ({share:.2%} of what "
                       "they have in common): no surface from so little",
    "surface.cancelled": "the surface was cancelled",
    "surface.crs": "--crs {crs}: {why}",
    "surface.crs_geographic": "{crs} is a geographic CRS (degrees): the surface is in metres "
                              "of E, N; give a projected CRS",
    "surface.contours": "--contours needs --contours-out OUT.dxf, and --contours-out needs "
                        "--contours INTERVAL",
    "surface.interval": "--contours {interval}: the contour interval must be a length in "
                        "metres above 0",
    "surface.cloud_suffix": "--cloud {path}: the point cloud is written as .ply or .las",
    "surface.dem_suffix": "-o {path}: the DEM is written as GeoTIFF (.tif or .tiff)",
    "surface.no_folder": "its folder does not exist",
    "surface.dxf_suffix": "--contours-out {path}: the contours are written as .dxf",
    "surface.summary": "{points:,} points, {cells:,} cells of {cell:g} m, {coverage:.0%} of "
                       "the area seen on both plates; median σ_H {sigma:.2f} m",
    "surface.local_frame": "PhotoTheo local frame: E, N, H in metres of the stations",
    # the picture and the report's page (app/plots_surface.py, app/report/surface.py)
    "plot.surface.title": "Surface: hillshade and contours, cells of {cell:g} m",
    "plot.surface.e": "E (m)",
    "plot.surface.n": "N (m)",
    "plot.surface.area": "area seen on both plates",
    "plot.surface.stations": "stations",
    "plot.surface.control": "control points",
    "report.surface.heading": "Surface of the object",
    "report.surface.points": "Points matched and intersected",
    "report.surface.cells": "DEM cells with a height",
    "report.surface.cell": "Cell (m)",
    "report.surface.coverage": "Share of the area seen on both plates",
    "report.surface.sigma_h": "Median σ_H of a cell (m)",
    "report.surface.sigma_d": "σ of a disparity (px of the matched level)",
    "report.surface.figure": "Hillshade, contours, stations and control points",
}
