"""What every subcommand of the command line shares (§8): its exit codes, its one line on
stderr, its JSON on stdout, and the notices of a book it read.

Exit codes: 0 done, 1 done in part (a solution did not converge, a mark or a point was not
found), 2 bad input (one line on stderr naming the file, point and column), 3 an unexpected
internal error (one line, no traceback).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from core.base.angles import parse_angle
from core.base.errors import AngleError, PhotoTheoError, printable

EXIT_OK, EXIT_NOT_CONVERGED, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


class UsageError(Exception):
    pass


def say(message: str) -> None:
    """One line on stderr: control characters, line breaks and terminal escapes in a file name
    or a cell are shown escaped, never sent to the terminal."""
    print(f"phototheo: {printable(message)}", file=sys.stderr)


def print_json(doc: object) -> None:
    """The document as §8's JSON on stdout (bytes straight to the stream)."""
    from core.base import jsonout

    sys.stdout.flush()
    jsonout.write(doc, sys.stdout.buffer)
    sys.stdout.buffer.flush()


def positive(text: str) -> float:
    """A positive, finite number argument (a decimal comma read as a point)."""
    try:
        value = float(text.replace(",", "."))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text!r} must be positive and finite")
    return value


def direction_angle(text: str) -> float:
    """A direction angle argument (degrees or DMS), brought into [0°, 360°)."""
    try:
        value = parse_angle(text, "deg")
    except AngleError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if not -360.0 <= value <= 720.0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a direction angle of 0 … 360°")
    return value % 360.0


@contextmanager
def notes_on_failure(fb) -> Iterator[None]:
    """A book that fails names, on its one line, the first thing reading it ignored (a typo in
    a key or a column is the likely cause); a book that is used says them after (say_notices)."""
    try:
        yield
    except PhotoTheoError as exc:
        if fb.ignored and not exc.notes:
            exc.notes = list(fb.ignored)
        raise


def say_notices(fb, path: Path) -> None:
    for notice in fb.ignored:  # said, not fatal: the rest of the book is read as typed
        say(f"{path}: {notice}")


def one_line(exc: BaseException, path: Path) -> str:
    """The one stderr line of a failed book, with the first of its reading's notices."""
    text = exc.one_line() if hasattr(exc, "one_line") else f"{path}: {exc}"
    notes = getattr(exc, "notes", None)
    if notes:
        more = f" (+{len(notes) - 1})" if len(notes) > 1 else ""
        text += f"; note: {notes[0]}{more}"
    return text
