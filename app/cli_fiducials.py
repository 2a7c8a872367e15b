"""``phototheo fiducials BOOK... [--station L|R] [--json] [-o OUT] [--search-px N]`` (§12).

Finds every calibrated fiducial mark on the scan of each station, fits the interior orientation
to the found ones and says, per plate, one line: all found with σ0, or which marks to look at.
Exit 0 every mark found, 1 some not found or rejected (the found ones are still written), 2 bad
input (one line on stderr, never a traceback). ``-o`` writes only when a mark was found.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

from app.cli_common import notes_on_failure, one_line, positive, print_json, say_notices
from app.cli_common import say as _say
from core.base import atomic
from core.base.errors import PhotoTheoError, printable
from core.base.limits import read_limited
from core.base.messages import Msg, msg, term
from core.base.vocab import PROJECT_SUFFIX, STATIONS, plain

if TYPE_CHECKING:
    from core.photo.marks.find import PlateMarks

FOUND = "found"  # core.photo.marks.find.FOUND, which loads scipy: only a run of the command does

EXIT_OK, EXIT_SOME_MISSING, EXIT_BAD_INPUT = 0, 1, 2
MARK_MODELS = ("similarity", "affine", "projective")


def add_parser(sub) -> None:
    f = sub.add_parser("fiducials", help="find the fiducial marks on the scans (§12)")
    f.add_argument("books", nargs="+", metavar="BOOK", help="field book or project")
    f.add_argument("--station", choices=plain(STATIONS), help="only this station's plate")
    f.add_argument("--json", action="store_true", help="print one JSON object (array for several)")
    f.add_argument("-o", "--output", metavar="OUT",
                   help="write the book with U V of the found marks (several books: OUT_<book>)")
    f.add_argument("--search-px", type=positive, metavar="N",
                   help="how far (px) the plate may lie off the scan's centre, besides a 3° "
                        "turn (default 300)")


def _decode(data: bytes) -> tuple[str, str]:
    for enc in ("utf-8-sig", "cp1251"):
        try:
            return data.decode(enc), enc
        except UnicodeDecodeError:
            continue
    return data.decode("latin-1"), "latin-1"


def read_scan(path: Path):
    """The scan as an array-like (h, w[, 3]): memory-mapped in place where the file allows
    (only the windows around the marks are then read), else decoded once."""
    import numpy as np

    from app.scan.reader import open_scan

    src = open_scan(path)
    if src.memmappable:
        return src.memmap()
    out = np.empty(src.info.shape, src.info.dtype)
    src.decode_into(out)
    return out


def plate_pitch(plate, scan_path: Path | str | None, station: str) -> float:
    """The plate's nominal pitch (mm/px): ``pixel_mm_S``, else the scan's resolution tag; the
    window's Find marks takes it from here too. ``MarksError`` when neither is there."""
    from app.scan.resolution import tagged_pixel_mm
    from core.photo.marks.find import MarksError

    if plate.pixel_mm:
        return float(plate.pixel_mm)
    p = None if scan_path is None else tagged_pixel_mm(scan_path)
    if p is None:
        raise MarksError(msg("marks.no_pitch", station=station))
    return p


def _stations(fb, wanted: str | None) -> list[str]:
    from core.photo.marks.find import MarksError

    if wanted:
        plate = fb.plates.get(wanted)
        if plate is None or not plate.scan:
            raise MarksError(msg("marks.no_scan", station=wanted))
        if not plate.fiducials:
            raise MarksError(msg("marks.no_layout"))
        return [wanted]
    got = [st for st in sorted(fb.plates) if fb.plates[st].scan and fb.plates[st].fiducials]
    if not got:
        raise MarksError(msg("marks.no_station"))
    return got


def _interior(plate, marks: PlateMarks, pitch: float):
    from core.photo.interior import InteriorError, fit_interior

    model = plate.interior if plate.interior in MARK_MODELS else "affine"
    try:
        res = fit_interior(model, marks.fiducials, pitch)
    except InteriorError:
        return model, None
    return model, res if res.success else None


def _verdict(marks: PlateMarks, model: str, ior) -> Msg:
    n = len(marks.marks)
    found = sum(m.found for m in marks.marks)
    sigma0 = (f"{ior.sigma0_um:.2f}" if ior is not None and math.isfinite(ior.sigma0_um)
              else "–")
    name = term("interior", model)
    if found == 0:
        return msg("marks.none_found", why=marks.marks[0].message if marks.marks else "")
    if found == n:
        return msg("marks.all_found", n=n, sigma0=sigma0, model=name)
    missing = ", ".join(f"{m.name} ({m.status}: {m.message})" for m in marks.marks
                        if not m.found)
    return msg("marks.some_found", found=found, n=n, sigma0=sigma0, model=name,
               missing=missing)


def _mark_doc(m) -> dict:
    return {"name": m.name, "u": m.u, "v": m.v, "sigma_u_px": m.sigma_u,
            "sigma_v_px": m.sigma_v, "score": m.score, "status": m.status,
            "message": str(m.message)}


def _one(path: Path, args, many: bool) -> tuple[dict, int, list[str]]:
    from core.photo.marks.find import MarksError
    from core.run import io

    suffix = path.suffix.lower()
    if args.output and suffix not in (".csv", ".txt", ".tsv", PROJECT_SUFFIX, ".json"):
        raise MarksError(msg("marks.output_format", suffix=suffix or path.name))
    fb = io.load(path)
    with notes_on_failure(fb):
        result = _one_loaded(fb, path, suffix, args, many)
    say_notices(fb, path)
    return result


def _one_loaded(fb, path: Path, suffix: str, args, many: bool) -> tuple[dict, int, list[str]]:
    from core.book.marks import find_plate_marks
    from core.run.serialize import interior_to_dict

    text, enc = ("", "utf-8")
    if suffix in (".csv", ".txt", ".tsv"):
        text, enc = _decode(read_limited(path))
    doc: dict = {"book": str(path), "stations": {}}
    code, filled = EXIT_OK, {}
    lines: list[str] = []
    for st in _stations(fb, args.station):
        plate = fb.plates[st]
        scan_path = (path.parent / str(plate.scan)).resolve()
        pitch = plate_pitch(plate, scan_path, st)
        marks = find_plate_marks(read_scan(scan_path), plate, st, pitch, args.search_px)
        model, ior = _interior(plate, marks, pitch)
        doc["stations"][st] = {
            "scan": plate.scan, "pixel_mm": pitch,
            "shape": marks.config.kind if marks.config else None,
            "marks": [_mark_doc(m) for m in marks.marks],
            "interior": interior_to_dict(ior) if ior is not None else None}
        lines.append(str(msg("marks.line", book=str(path), station=st,
                         verdict=_verdict(marks, model, ior))))
        if not marks.all_found:
            code = EXIT_SOME_MISSING
        if any(m.status == FOUND for m in marks.marks):
            filled[st] = marks.fiducials
    if args.output and filled:
        _write(path, fb, text, enc, filled, _out(args.output, path, many))
    if not many and not args.json:
        lines = _table(doc) + lines
    return doc, code, lines


def _out(template: str, src: Path, many: bool) -> Path:
    out = Path(template)
    return out.with_name(f"{out.stem}_{src.stem}{out.suffix}") if many else out


def _write(path: Path, fb, text: str, enc: str, filled: dict, out: Path) -> None:
    from core.book.marks import fill_csv

    if text:
        for st, fids in filled.items():
            text = fill_csv(text, st, fids)
        atomic.write_text(out, text, "utf-8" if enc == "utf-8-sig" else enc)
        return
    from core.run.project_file import save_project

    for st, fids in filled.items():
        fb.plates[st].fiducials = fids
    save_project(fb, out)


def _table(doc: dict) -> list[str]:
    rows = []
    for st, s in doc["stations"].items():
        rows.append(f"{st}: {s['scan']} ({s['shape'] or '?'}, {s['pixel_mm']:g} mm/px)")
        for m in s["marks"]:
            if m["status"] == FOUND:
                rows.append(f"  {m['name']:<8} {m['u']:10.2f} {m['v']:10.2f}  "
                            f"σ {m['sigma_u_px']:.3f} {m['sigma_v_px']:.3f} px  "
                            f"{m['score']:.3f}")
            else:
                rows.append(f"  {m['name']:<8} {m['status']}: {m['message']}")
    return rows


def run(args) -> int:
    from app.scan.reader import ScanError

    many = len(args.books) > 1
    worst, docs, out_lines = EXIT_OK, [], []
    for name in args.books:
        path = Path(name)
        try:
            doc, code, lines = _one(path, args, many)
        except (PhotoTheoError, ScanError, atomic.WriteError) as exc:
            one = str(exc) if isinstance(exc, ScanError) else one_line(exc, path)
            _say(one)
            worst = max(worst, EXIT_BAD_INPUT)
            continue
        worst = max(worst, code)
        docs.append(doc)
        out_lines += lines
    if args.json:
        if docs:
            data = docs if many else docs[0]
            print_json(data)
    elif out_lines:
        print("\n".join(printable(str(s)) for s in out_lines))
    return worst
