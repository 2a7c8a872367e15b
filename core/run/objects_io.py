"""The coordinate catalogue as files: CSV (point, kind, E, N, H, σ) and DXF (§10).

Both are written by the one atomic writer (core.base.atomic), so a full disk or a crash never leaves
half a catalogue and the previous file stays whole.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path
from typing import TYPE_CHECKING

from core.base import atomic
from core.base.errors import PhotoTheoError
from core.base.hints import StrPath
from core.base.limits import MAX_NAME
from core.base.messages import message_of, msg
from core.base.vocab import STATIONS
from core.book.csv_cells import csv_name

if TYPE_CHECKING:
    from ezdxf.document import Drawing

    from core.solve.objects import ObjectResult

CSV_COLUMNS = ("point", "kind", "E", "N", "H", "sigma_E", "sigma_N", "sigma_H")
LAYERS = {"control": 3, "new": 1, "base": 5}  # DXF colour numbers: green, red, blue


class ExportError(PhotoTheoError):
    """The catalogue could not be written; the message names the file."""

    def one_line(self) -> str:  # the command line's form: the message names the file already
        return str(self)


def _atomic_write(path: Path, data: bytes) -> None:
    """Through the one atomic writer (core.base.atomic); its error names the file."""
    try:
        atomic.write_bytes(path, data)
    except atomic.WriteError as exc:
        raise ExportError(message_of(exc)) from None


def _fmt(v: float | None, digits: int) -> str:
    return "" if v is None or not math.isfinite(float(v)) else f"{float(v):.{digits}f}"


def catalogue_csv(result: ObjectResult) -> str:
    """One row per point seen on both images; a point without coordinates keeps its row, empty."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for r in result.points.records():
        w.writerow([csv_name(str(r["point"])), r["kind"],
                    *(_fmt(r[c], 4) for c in CSV_COLUMNS[2:])])
    return buf.getvalue()


def write_csv(result: ObjectResult, path: StrPath) -> None:
    _atomic_write(Path(path), catalogue_csv(result).encode("utf-8"))


#: AutoCAD refuses a TEXT value over 2049 bytes (the DXF is UTF-8 from R2007)
DXF_TEXT_BYTES = 2049


def dxf_text(name: str) -> str:
    """``name`` as a DXF TEXT value that shows it as typed: every % written %%% (AutoCAD reads
    %%c, %%d, %%p, %%u as a diameter, degree or plus-minus sign or underlining, and %%% as a
    percent sign), and cut with "…" to fit DXF_TEXT_BYTES (names are at most MAX_NAME
    characters when read; a result built otherwise is still written)."""
    out = name.replace("%", "%%%")
    if len(out.encode("utf-8")) <= DXF_TEXT_BYTES:
        return out
    keep = name[:MAX_NAME]
    while len((keep.replace("%", "%%%") + "…").encode("utf-8")) > DXF_TEXT_BYTES:
        keep = keep[:-1]
    return keep.replace("%", "%%%") + "…"


def catalogue_dxf(result: ObjectResult) -> Drawing:
    """An ezdxf document: a 3-D POINT and a TEXT label per point on layers ``control`` and
    ``new``; the stations (points and labels) and the base (a line) on layer ``base``."""
    import ezdxf  # only when a DXF is asked for: it is not light to import

    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 6  # metres
    msp = doc.modelspace()
    for name, colour in LAYERS.items():
        doc.layers.add(name, color=colour)
    st = result.stations
    base = max(st.base, 1.0)
    height = base / 40.0  # labels readable at the scale of the base
    for s in STATIONS:
        e, n, h = (float(v) for v in st[s])
        msp.add_point((e, n, h), dxfattribs={"layer": "base"})
        msp.add_text(s, height=height, dxfattribs={"layer": "base", "insert": (e, n, h)})
    msp.add_line(tuple(map(float, st.L)), tuple(map(float, st.R)), dxfattribs={"layer": "base"})
    for r in result.points.records():
        if not all(math.isfinite(float(r[c])) for c in "ENH"):
            continue  # no coordinates (rays nearly parallel …): nothing to draw
        layer = "control" if r["kind"] == "control" else "new"
        where = (float(r["E"]), float(r["N"]), float(r["H"]))
        msp.add_point(where, dxfattribs={"layer": layer})
        msp.add_text(dxf_text(str(r["point"])), height=height,
                     dxfattribs={"layer": layer, "insert": (where[0] + height / 2, where[1],
                                                            where[2])})
    return doc


def write_dxf(result: ObjectResult, path: StrPath) -> None:
    doc = catalogue_dxf(result)
    buf = io.StringIO()
    doc.write(buf)
    _atomic_write(Path(path), buf.getvalue().encode("utf-8"))


def write_points(result: ObjectResult, path: StrPath) -> None:
    """By the suffix: .csv or .dxf."""
    suffix = Path(path).suffix.lower()
    if suffix == ".csv":
        write_csv(result, path)
    elif suffix == ".dxf":
        write_dxf(result, path)
    else:
        raise ExportError(msg("write.catalogue_suffix", path=path))
