"""The surface's files (§15): a GeoTIFF of heights and σ_H, the cloud as PLY or LAS with σ as
extra fields, the contours as DXF 3-D polylines. Each is written to a hidden file beside its
target and renamed over it (``core.base.atomic``): a failure leaves no partial file.

The GeoTIFF carries its georeferencing as the GeoTIFF tags (ModelPixelScale 33550,
ModelTiepoint 33922, GeoKeyDirectory 34735, GeoAsciiParams 34737) and GDAL's no-data tag
(42113): with ``--crs EPSG:CODE`` a projected CRS by its code, otherwise a user-defined
(local engineering) frame in metres named in the citation.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

import numpy as np

from core.base.atomic import open_atomic, write_bytes, write_with
from core.base.hints import StrPath
from core.base.messages import msg
from core.surface import SurfaceError, SurfaceResult
from core.surface.contours import Contour

NODATA = -9999.0
USER_DEFINED = 32767
METRE = 9001
LAYERS = {"contour_index": 1, "contour_intermediate": 8}  # DXF colours: red, grey


def check_crs(text: str) -> Any:
    """The pyproj CRS of ``text`` (EPSG:CODE): projected, in metres; ``SurfaceError``
    otherwise."""
    from pyproj import CRS
    from pyproj.exceptions import CRSError

    try:
        crs = CRS.from_user_input(text)
    except CRSError as exc:
        raise SurfaceError(msg("surface.crs", crs=text, why=str(exc).splitlines()[0])) from None
    if not crs.is_projected:
        raise SurfaceError(msg("surface.crs_geographic", crs=text))
    if crs.to_epsg() is None:
        raise SurfaceError(msg("surface.crs", crs=text, why="no EPSG code"))
    return crs


def _geokeys(crs: Any) -> tuple[list[int], str]:
    """The GeoKeyDirectory (as 16-bit values) and the GeoAsciiParams text."""
    citation = (crs.name if crs is not None else str(msg("surface.local_frame"))) + "|"
    keys = [(1024, 0, 1, 1 if crs is not None else USER_DEFINED),  # GTModelType
            (1025, 0, 1, 1),  # GTRasterType: PixelIsArea
            (1026, 34737, len(citation), 0),  # GTCitation
            (3072, 0, 1, int(crs.to_epsg()) if crs is not None else USER_DEFINED),
            (3076, 0, 1, METRE),  # ProjLinearUnits
            (4099, 0, 1, METRE)]  # VerticalUnits
    out = [1, 1, 0, len(keys)]
    for k in keys:
        out += list(k)
    return out, citation


def write_geotiff(path: StrPath, result: SurfaceResult, crs: Any = None) -> None:
    """Band 1 the heights, band 2 σ_H (float32 m), no-data ``NODATA``."""
    import tifffile

    g = result.grid
    data = np.stack([result.dem.height, result.dem.sigma]).astype(np.float32)
    data[~np.isfinite(data)] = NODATA
    keys, citation = _geokeys(crs)
    tags = [(33550, 12, 3, (g.cell, g.cell, 0.0), False),
            (33922, 12, 6, (0.0, 0.0, 0.0, g.e0, g.n0, 0.0), False),
            (34735, 3, len(keys), tuple(keys), False),
            (34737, 2, 0, citation, False),
            (42113, 2, 0, f"{NODATA:g}", False)]
    write_with(path, lambda tmp: tifffile.imwrite(
        tmp, data, planarconfig="separate", photometric="minisblack", extratags=tags,
        metadata=None), ".tif")


def write_cloud(path: StrPath, result: SurfaceResult, crs: Any = None) -> None:
    """By the suffix: binary PLY (x, y, z double; sigma_E, sigma_N, sigma_H float) or LAS
    1.4 (σ as extra dimensions, the CRS when given)."""
    if Path(path).suffix.lower() == ".las":
        _write_las(path, result, crs)
    else:
        _write_ply(path, result)


def _write_ply(path: StrPath, result: SurfaceResult) -> None:
    n = len(result.enh)
    header = ("ply\nformat binary_little_endian 1.0\ncomment PhotoTheo surface: E, N, H (m)\n"
              f"element vertex {n}\nproperty double x\nproperty double y\nproperty double z\n"
              "property float sigma_E\nproperty float sigma_N\nproperty float sigma_H\n"
              "end_header\n")
    row = np.dtype([("x", "<f8"), ("y", "<f8"), ("z", "<f8"), ("sE", "<f4"), ("sN", "<f4"),
                    ("sH", "<f4")])
    with open_atomic(path) as f:
        f.write(header.encode("ascii"))
        for i in range(0, n, 500_000):
            part = np.empty(min(500_000, n - i), row)
            for j, c in enumerate(("x", "y", "z")):
                part[c] = result.enh[i:i + len(part), j]
            for j, c in enumerate(("sE", "sN", "sH")):
                part[c] = result.sigma_enh[i:i + len(part), j]
            f.write(part.tobytes())


def _write_las(path: StrPath, result: SurfaceResult, crs: Any) -> None:
    import laspy  # type: ignore[import-untyped]

    header = laspy.LasHeader(point_format=6, version="1.4")
    header.add_extra_dims([laspy.ExtraBytesParams(name=f"sigma_{c}", type=np.float32,
                                                  description=f"sigma of {c} (m)")
                           for c in "ENH"])
    header.offsets = np.floor(result.enh.min(axis=0)) if len(result.enh) else np.zeros(3)
    header.scales = np.array([0.001, 0.001, 0.001])
    if crs is not None:
        header.add_crs(crs)
    las = laspy.LasData(header)
    las.x, las.y, las.z = result.enh[:, 0], result.enh[:, 1], result.enh[:, 2]
    for j, c in enumerate("ENH"):
        setattr(las, f"sigma_{c}", result.sigma_enh[:, j])
    write_with(path, lambda tmp: las.write(os.fspath(tmp)), ".las")


def write_contours(path: StrPath, lines: list[Contour]) -> None:
    """A 3-D polyline per contour at its height, on layer ``contour_index`` or
    ``contour_intermediate``."""
    import ezdxf

    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 6  # metres
    for name, colour in LAYERS.items():
        doc.layers.add(name, color=colour)
    msp = doc.modelspace()
    for c in lines:
        layer = "contour_index" if c.index else "contour_intermediate"
        pts = [(float(e), float(n), c.height) for e, n in c.en]
        msp.add_polyline3d(pts, dxfattribs={"layer": layer})
    buf = io.StringIO()
    doc.write(buf)
    write_bytes(path, buf.getvalue().encode("utf-8"))

