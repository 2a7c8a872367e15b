"""The command line (§8): ``phototheo solve`` and ``phototheo gui`` (``gsi``, ``fiducials``
in modules of their own).

Exit codes: 0 solved, 1 a solution did not converge, 2 bad input (one line on stderr naming the
file, point and column), 3 an unexpected internal error (one line, no traceback).
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path

from app import desktop, paths
from app.gui import STAGES
from core import __version__
from core.base.errors import PhotoTheoError
from core.base.vocab import FRAMES, MODELS, UNITS, VERTICALS, Adjustment, Frame, plain
from resources.messages import LANGUAGES

from .cli_common import (
    EXIT_BAD_INPUT,
    EXIT_INTERNAL,
    EXIT_NOT_CONVERGED,
    EXIT_OK,
    UsageError,
    direction_angle,
    notes_on_failure,
    one_line,
    positive,
    print_json,
    say_notices,
)
from .cli_common import say as _say


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not argparse's usage block
        raise UsageError(message)


def _non_negative(text: str) -> float:
    """A σ that may be 0 — however written (0, 0.00, 0e0): no weighting by it."""
    try:
        value = float(text.replace(",", "."))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value >= 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text!r} must be 0 (no weighting) or positive")
    return abs(value)  # -0 is 0


def _window_size(text: str) -> tuple[int, int]:
    m = re.fullmatch(r"\s*(\d{3,5})\s*[xX×]\s*(\d{3,5})\s*", text)
    if not m or not (320 <= int(m.group(1)) <= 10000 and 240 <= int(m.group(2)) <= 10000):
        raise argparse.ArgumentTypeError(f"{text!r} is not a window size WxH such as 1024x700")
    return int(m.group(1)), int(m.group(2))


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="phototheo", description="Angular exterior orientation of phototheodolite "
                "images from measured control directions.")
    p.add_argument("--version", action="store_true", help="print the version and exit")
    p.add_argument("--verbose", action="store_true",
                   help="with --version: the libraries' versions and the data folders too")
    sub = p.add_subparsers(dest="command")
    s = sub.add_parser("solve", help="solve field books and print the orientation")
    s.add_argument("files", nargs="+", metavar="FILE",
                   help="project file or field book (.csv, .xlsx)")
    s.add_argument("--model", choices=plain(MODELS))
    s.add_argument("--frame", choices=plain(FRAMES))
    s.add_argument("--base-azimuth", type=direction_angle, metavar="ANGLE",
                   help="direction angle of the base from L to R (for --frame base)")
    s.add_argument("--focal", type=positive, metavar="MM")
    s.add_argument("--focal-left", type=positive, metavar="MM")
    s.add_argument("--focal-right", type=positive, metavar="MM")
    s.add_argument("--angles", choices=plain(UNITS),
                   help="how bare numbers are read and angles shown")
    s.add_argument("--vertical", choices=plain(VERTICALS),
                   help="vertical angles as elevation or zenith")
    s.add_argument("--sigma-xz", type=positive, metavar="UM", help="a-priori σ of x, z (µm)")
    s.add_argument("--sigma-dir", type=_non_negative, metavar="ARCSEC",
                   help="a-priori σ of directions (″)")
    s.add_argument("--weighted", action="store_true",
                   help="weights from the a-priori σ (docs/method.md §7)")
    s.add_argument("--json", action="store_true", help="print one JSON object (array for several)")
    s.add_argument("--report", metavar="OUT", help="write an orientation report (.pdf or .html)")
    s.add_argument("--xlsx", metavar="OUT", help="write the tables to an .xlsx workbook")
    s.add_argument("--lang", choices=tuple(LANGUAGES), default="en",
                   help="language of the report")
    s.add_argument("--points", metavar="OUT", help="write the coordinate catalogue of the object "
                   "points (.csv or .dxf; needs both stations, docs/method.md §10)")
    g = sub.add_parser("gui", help="open the window")
    g.add_argument("file", nargs="?", metavar="FILE")
    g.add_argument("--screenshot", metavar="OUT.png", help="save the solved window and exit")
    g.add_argument("--lang", choices=tuple(LANGUAGES))
    g.add_argument("--view", choices=(*STAGES, "plate-L", "plate-R"),
                   help="with --screenshot: that stage in front (plate-L, plate-R: the plates "
                   "with that station's scan fitted)")
    g.add_argument("--size", type=_window_size, metavar="WxH",
                   help="with --screenshot: the window's size in pixels (default 1440x900)")
    from app import cli_gsi  # its own module: `phototheo gsi`, §11
    cli_gsi.add_parser(sub)
    from app import cli_match  # its own module: `phototheo match`, §13
    cli_match.add_parser(sub)
    from app import cli_fiducials  # `phototheo fiducials`, §12
    cli_fiducials.add_parser(sub)
    from app import cli_surface  # `phototheo surface`, §15
    cli_surface.add_parser(sub)
    desktop.add_parser(sub)
    return p


def _apply_options(fb, args) -> None:
    if args.frame == Frame.BASE and args.base_azimuth is None and "base_azimuth" not in fb.stated:
        raise UsageError("--frame base needs --base-azimuth ANGLE (the file does not give it)")
    st = fb.settings
    for opt, attr in (("model", "model"), ("frame", "frame"), ("angles", "angle_unit"),
                      ("vertical", "vertical"), ("base_azimuth", "base_azimuth"),
                      ("sigma_xz", "sigma_xz_um"), ("sigma_dir", "sigma_dir_arcsec")):
        value = getattr(args, opt)
        if value is not None:
            setattr(st, attr, value)
    if args.weighted:
        st.weighted = True
    if args.focal is not None and (args.focal_left or args.focal_right):
        raise UsageError("give either --focal or --focal-left/--focal-right, not both")
    for station, value in (("L", args.focal_left), ("R", args.focal_right)):
        if value is not None:
            fb.focal[station] = value
    if args.focal is not None:
        fb.focal = {s: args.focal for s in fb.stations}


def _out_path(template: str, src: Path, many: bool) -> Path:
    out = Path(template)
    return out.with_name(f"{out.stem}_{src.stem}{out.suffix}") if many else out


def _solve_one(path: Path, args, many: bool):
    from core.run import io

    fb = io.load(path)
    with notes_on_failure(fb):
        result = _solve_loaded(fb, path, args, many)
    say_notices(fb, path)
    return result


def _solve_loaded(fb, path: Path, args, many: bool):
    from core.base.errors import FieldBookError
    from core.solve.solver import BEHIND, CONVERGED, SINGULAR, solve

    _apply_options(fb, args)
    obs = _observations(fb, path)
    sol = solve(obs, fb.settings)
    for r in sol.images.values():
        if r.status < 0 or r.status in (BEHIND, SINGULAR):
            raise FieldBookError(f"image {r.station}: {r.message}", source=str(path))
    _object_points(fb, sol, obs, path, args, many)
    if fb.settings.adjustment == Adjustment.COMBINED:
        sol = _combined(fb, sol, obs, path, args, many)
    code = EXIT_OK if all(r.status == CONVERGED for r in sol.images.values()) \
        else EXIT_NOT_CONVERGED
    if args.report or args.xlsx:
        from app.report import export
        for out in (args.report, args.xlsx):
            if out:
                export(_out_path(out, path, many), fb, sol, lang=args.lang)
    return fb, sol, code


def _observations(fb, path: Path):
    """The book's observations, or exit 2 with its first problem. In the combined adjustment a
    point on one image only without directions is no error: it is listed as not adjusted."""
    if fb.settings.adjustment != Adjustment.COMBINED:
        return fb.checked_observations(str(path))
    from core.base.errors import FieldBookError
    from core.base.messages import msg

    obs, problems = fb.observations()
    problems = [p for p in problems if getattr(p.message, "code", "") != "objects.one_image"]
    if problems:
        raise FieldBookError(str(problems[0]), problems, str(path))
    if not obs:
        raise FieldBookError(msg("book.no_station"), [], str(path))
    return obs


def _combined(fb, sol, obs, path: Path, args, many: bool):
    """§14: the combined adjustment from the separate solution, and its --points catalogue."""
    from core.base.errors import FieldBookError
    from core.run.combined_result import solve_combined

    if not sol.success:  # the separate solution said why; nothing to start from
        return sol
    try:
        sol = solve_combined(fb, obs, sol)
    except FieldBookError as exc:
        raise FieldBookError(exc.args[0], exc.problems, source=str(path)) from None
    _write_points(sol, path, args, many)
    return sol


def _object_points(fb, sol, obs, path: Path, args, many: bool) -> None:
    """The intersection of the object points (§10) and the --points catalogue."""
    from core.solve.objects import object_points

    sol.objects = object_points(fb, sol, obs)
    if fb.settings.adjustment != Adjustment.COMBINED:
        _write_points(sol, path, args, many)


def _write_points(sol, path: Path, args, many: bool) -> None:
    from core.base.errors import FieldBookError

    if not args.points:
        return
    if sol.objects is None:
        raise FieldBookError("--points needs both stations: give station_L and station_R "
                             "(E N H), or base_length and base_azimuth", source=str(path))
    from core.run.objects_io import write_points

    write_points(sol.objects, _out_path(args.points, path, many))


def _cmd_solve(args) -> int:
    from app.textsummary import summary
    from core.run.serialize import solution_to_dict

    if args.report and Path(args.report).suffix.lower() not in (".pdf", ".html", ".htm"):
        raise UsageError(f"--report {args.report}: the report is .pdf or .html")
    if args.xlsx and Path(args.xlsx).suffix.lower() != ".xlsx":
        raise UsageError(f"--xlsx {args.xlsx}: the workbook must end in .xlsx")
    if args.points and Path(args.points).suffix.lower() not in (".csv", ".dxf"):
        raise UsageError(f"--points {args.points}: the catalogue is .csv or .dxf")
    many = len(args.files) > 1
    results, worst, texts, kept = [], EXIT_OK, [], []
    for name in args.files:
        path = Path(name)
        try:
            fb, sol, code = _solve_one(path, args, many)
        except PhotoTheoError as exc:
            _say(one_line(exc, path))
            worst = max(worst, EXIT_BAD_INPUT)
            continue
        if code == EXIT_NOT_CONVERGED:
            bad = [r for r in sol.images.values() if not r.success]
            _say(f"{path}: image {bad[0].station}: {bad[0].message}")
        worst = max(worst, code)
        results.append(solution_to_dict(sol, str(path)) if args.json else None)
        kept.append((fb, sol, code))
        if not args.json:
            texts.append(summary(fb, sol, str(path)))
    if args.json:
        data = results if many else (results[0] if results else None)
        if data is not None:
            print_json(data)
    elif texts:
        print("\n\n".join(texts))
    return worst


def _cmd_gui(args) -> int:
    from app.gui import run

    if args.screenshot:  # a command-line run: Qt's own notes (offscreen plugin) go to logging
        from app.quiet import quiet_command_line, route_qt_messages

        quiet_command_line()
        route_qt_messages()
    return run(args.file, args.screenshot, args.lang, args.view, args.size)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        note = paths.ensure_home()  # before Qt or matplotlib look for their folders
        if args.version:
            from app.about import verbose_text
            print(verbose_text(note) if args.verbose else f"phototheo {__version__}")
            return EXIT_OK
        if note and args.command != "solve":  # solve's output stays what a script expects
            print(f"phototheo: {note}", file=sys.stderr)
        if args.command == "install-desktop":
            return desktop.run(args)
        if args.command is None:
            args = parser.parse_args(["gui", *argv])
        if args.command == "solve":
            from app.quiet import quiet_command_line

            quiet_command_line()
            return _cmd_solve(args)
        if args.command == "gsi":
            from app import cli_gsi
            return cli_gsi.run(args)
        if args.command == "match":
            from app import cli_match
            from app.quiet import quiet_command_line

            quiet_command_line()
            return cli_match.run(args)
        if args.command == "fiducials":
            from app import cli_fiducials
            from app.quiet import quiet_command_line

            quiet_command_line()
            return cli_fiducials.run(args)
        if args.command == "surface":
            from app import cli_surface
            from app.quiet import quiet_command_line

            quiet_command_line()
            return cli_surface.run(args)
        return _cmd_gui(args)
    except UsageError as exc:
        _say(str(exc))
        return EXIT_BAD_INPUT
    except PhotoTheoError as exc:
        _say(str(exc))
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as exc:  # noqa: BLE001 — the promise is: never a traceback
        _say(f"internal error: {type(exc).__name__}: {exc}")
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
