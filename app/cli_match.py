"""``phototheo match BOOK [--to L|R] [--json] [-o OUT]`` (§13).

Finds every point measured on one scanned plate and not on the other on the other plate.
Exit 0 when every such point is matched (or there is none), 1 when some are not (the others are
still written), 2 bad input (one line on stderr), never a traceback.
"""

from __future__ import annotations

from pathlib import Path
from typing import cast

import numpy as np

from app.cli_common import notes_on_failure, one_line, print_json, say_notices
from app.cli_common import say as _say
from core.base.errors import PhotoTheoError, printable
from core.base.messages import msg
from core.base.vocab import PROJECT_SUFFIX, STATIONS, other, plain

EXIT_OK, EXIT_SOME, EXIT_BAD_INPUT = 0, 1, 2
OUT_SUFFIXES = (".csv", PROJECT_SUFFIX, ".json")


def add_parser(sub) -> None:
    m = sub.add_parser("match", help="find points measured on one plate on the other (§13)")
    m.add_argument("file", metavar="BOOK", help="field book or project with both scans")
    m.add_argument("--to", choices=plain(STATIONS),
                   help="only the points still missing on this plate")
    m.add_argument("--json", action="store_true", help="print one JSON object")
    m.add_argument("-o", "--output", metavar="OUT",
                   help="write the book with the matched u, v filled (.csv or project)")


def scan_file(book: Path, scan: str) -> Path:
    """A scan named in the book, relative to the book's folder."""
    p = Path(scan)
    return p if p.is_absolute() else book.resolve().parent / p


class GreyScan:
    """A scan as the matcher reads it: each 2-D slice as float32 grey (RGB averaged) from the
    pixels decoded in their own type, or memory-mapped where the file allows — never a float
    copy of a whole plate (a 200-Mpx scan would be 800 MB of it). The matcher only slices."""

    def __init__(self, pixels) -> None:
        self._a = pixels
        self.shape: tuple[int, int] = (int(pixels.shape[0]), int(pixels.shape[1]))

    def __getitem__(self, key) -> np.ndarray:
        a = np.asarray(self._a[key])
        return a.mean(axis=-1, dtype=np.float32) if a.ndim == 3 else a.astype(np.float32)


def load_grey(path: Path) -> np.ndarray:
    """The scan at ``path`` for the matcher (a ``GreyScan``, typed as the array it stands for)."""
    from app.scan.reader import open_scan

    src = open_scan(path)
    if src.memmappable:
        return cast(np.ndarray, GreyScan(src.memmap()))
    pixels = np.empty(src.info.shape, dtype=src.info.dtype)
    src.decode_into(pixels)
    return cast(np.ndarray, GreyScan(pixels))


def plate_images(fb, book: Path, stations, error: type[PhotoTheoError],
                 no_scan: str) -> dict[str, np.ndarray]:
    """The grey scans of ``stations``' plates; ``error`` (with the code ``no_scan`` for a plate
    without a scan) for anything that keeps one from being read."""
    from app.scan.reader import ScanError

    images = {}
    for st in sorted(stations):
        setup = fb.plates.get(st)
        if setup is None or not setup.scan:
            raise error(msg(no_scan, station=st))
        path = scan_file(book, setup.scan)
        try:
            images[st] = load_grey(path)
        except ScanError as exc:
            raise error(str(exc)) from None
        except (OSError, ValueError) as exc:
            raise error(f"{path}: {exc}") from None
    return images


def _images(fb, book: Path, need: set[str]) -> dict[str, np.ndarray]:
    from core.run.match_book import MatchError

    return plate_images(fb, book, need, MatchError, "match.no_scan")


def run(args) -> int:
    from core.run import io
    from core.run.match_book import MATCHED, fill, match_book, pending, to_dict

    book = Path(args.file)
    out = Path(args.output) if args.output else None
    if out is not None and out.suffix.lower() not in OUT_SUFFIXES:
        _say(msg("match.output", path=str(out)))
        return EXIT_BAD_INPUT
    try:
        fb = io.load(book)
        with notes_on_failure(fb):
            obs = fb.checked_observations(str(book))
            todo = {s for s in STATIONS if (args.to is None or args.to != s) and pending(obs, s)}
            need = todo | {other(s) for s in todo}
            matches = match_book(fb, _images(fb, book, need), args.to, str(book)) if todo else []
            if out is not None:
                filled, _ = fill(fb, matches)
                if out.suffix.lower() == ".csv":
                    io.write_csv(filled, out)
                else:
                    io.save_project(filled, out)
    except PhotoTheoError as exc:
        _say(one_line(exc, book))
        return EXIT_BAD_INPUT
    say_notices(fb, book)
    found = sum(m.status == MATCHED for m in matches)
    if args.json:
        print_json({"file": str(book), "matches": [to_dict(m) for m in matches]})
    else:
        print(_text(matches, book) if matches else msg("match.nothing"))
    return EXIT_OK if found == len(matches) else EXIT_SOME


def _text(matches, book: Path) -> str:
    from core.run.match_book import MATCHED

    lines = [f"{printable(book)}: " + msg("match.summary", total=len(matches),
                                           matched=sum(m.status == MATCHED for m in matches)),
             f"  {'point':>8} {'from':>4} {'to':>3} {'u px':>10} {'v px':>10} {'σu':>6} "
             f"{'σv':>6} {'score':>6} {'epi px':>7}  status"]
    for m in matches:
        ok = m.status == MATCHED
        cells = (f"{m.u:10.2f} {m.v:10.2f} {m.sigma_u:6.3f} {m.sigma_v:6.3f}" if ok
                 else f"{'—':>10} {'—':>10} {'—':>6} {'—':>6}")
        score = f"{m.score:6.2f}" if np.isfinite(m.score) else f"{'—':>6}"
        epi = f"{m.epipolar_px:7.2f}" if ok and np.isfinite(m.epipolar_px) else f"{'—':>7}"
        lines.append(f"  {printable(m.point):>8} {m.src:>4} {m.dst:>3} {cells} {score} {epi}  "
                     f"{m.status}" + ("" if ok else f": {printable(m.message)}"))
    return "\n".join(lines)
