"""Directions from the theodolite's memory: Leica GSI-8 and GSI-16 (§11).

A GSI file is a sequence of blocks, one a line; a block is words separated by blanks. A word is
positions 1–2 the word index (WI), 3–6 additional information, 7 the sign and then 8 (GSI-8) or
16 (GSI-16) characters of data, without a decimal point. GSI-16 blocks start with ``*``.
Position 6 of an angle word is its unit, which also fixes the implied decimals:

    2  400 gon           ddd.ddddd       3  360° decimal      ddd.ddddd
    4  360° sexagesimal  ddd.mmsss (the last digit is 0.1″)     5  6400 mil   dddd.dddd

This module reads WI 11 (point number), 21 (Hz, the horizontal circle reading) and 22 (V, the
vertical circle reading, a zenith angle); the other words (distances, codes, heights) are checked
for their shape and otherwise ignored. Faces are told by V (V > 180° is face II), averaged per
point, and turned into λ, β of one station (``station_directions``). Pure: no Qt, no files.
"""

from __future__ import annotations

import io as _io
import math
import os
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from core.base.angles import format_dms, wrap360
from core.base.errors import FieldBookError, PhotoTheoError, has_unprintable, printable
from core.base.limits import MAX_INPUT_BYTES, mib, open_limited
from core.base.messages import message_of, msg, render
from core.book.gsi_table import (  # noqa: F401 — part of gsi's face
    Direction,
    average_faces,
    reference_note,
    table_csv,
)

#: unit digit (position 6) → (name, degrees per unit, implied decimals)
ANGLE_UNITS = {"2": ("gon", 0.9, 5), "3": ("deg", 1.0, 5), "4": ("dms", 1.0, 5),
               "5": ("mil", 360.0 / 6400.0, 4)}
WI_POINT, WI_HZ, WI_V = "11", "21", "22"
#: words that say a block is a station set-up or coordinates, not a sighting (WI 81–88)
COORDINATE_WORDS = {"81", "82", "83", "84", "85", "86", "87", "88"}
OTHER_STATION = {"L": "R", "R": "L"}
#: problems kept with their text; more are only counted (a 48 MB line of bad words made 24
#: million of them, 3.6 GB)
MAX_PROBLEMS = 1000
MAX_WORDS = 64  # a block has a dozen words; beyond this many the line is not a block
_TOKEN = re.compile(r"\S+")
_FILLED = re.compile(r"[^\n]*?\S[^\n]*")  # a line with something on it (from its start)
CHUNK = 1 << 20  # characters read at a time


def _blocks(chunks: Iterable[str]) -> Iterator[tuple[int, str]]:
    """(line number, line) of every line with something on it, from text in chunks with
    ``\\n`` line ends; blank lines are skipped at C speed (60 MB of them took 13 s line by
    line)."""
    n, parts = 1, []
    for chunk in chunks:
        cut = chunk.rfind("\n") + 1
        if not cut:  # no line ends in this chunk: a long line goes on
            parts.append(chunk)
            continue
        buf = "".join(parts) + chunk if parts else chunk
        cut += len(buf) - len(chunk)
        pos = 0
        for m in _FILLED.finditer(buf, 0, cut):
            n += buf.count("\n", pos, m.start())
            pos = m.end()
            yield n, m.group()
        n += buf.count("\n", pos, cut)
        parts = [buf[cut:]] if cut < len(buf) else []
    last = "".join(parts)
    if last.strip():
        yield n, last
BASE_FRAME_REF = {"L": 90.0, "R": 270.0}  # direction of the other station in the base frame, §5


@dataclass(frozen=True)
class GsiProblem:
    """One thing wrong with a GSI file: its line (0: the whole file), the word, and what."""

    line: int
    word: str
    kind: str  # a key for translations: bad_word, unit, no_hz, no_v, no_point, ...
    message: str
    args: dict = field(default_factory=dict, compare=False)

    def __str__(self) -> str:
        return self.render("en")

    def render(self, lang: str = "en") -> str:
        """The problem with its line and word, in ``lang``."""
        where = [msg("problem.line", line=self.line)] if self.line else []
        if self.word:
            where.append(msg("problem.word", word=self.word))
        said = render(self.message, lang)
        if not where:
            return said
        return render(msg("problem.at", where=", ".join(render(w, lang) for w in where),
                          message=said), lang)


class GsiError(PhotoTheoError):
    """A GSI file that cannot be used; ``problem`` names the line and word."""

    def __init__(self, problem: GsiProblem, source: str = "", count: int = 1) -> None:
        self.problem = problem
        self.source = source
        self.count = count
        super().__init__(str(problem))

    @property
    def line(self) -> int:
        return self.problem.line

    @property
    def word(self) -> str:
        return self.problem.word

    def one_line(self, lang: str = "en") -> str:
        text = self.problem.render(lang)
        if self.count > 1:
            text = render(msg("problem.more", text=text, n=self.count - 1), lang)
        return printable(render(msg("problem.source", source=self.source, text=text), lang)
                         if self.source else text)


@dataclass(frozen=True)
class Reading:
    """One sighting as recorded: circle readings in degrees (V a zenith reading)."""

    line: int
    point: str
    hz: float
    v: float

    @property
    def face(self) -> int:
        return 2 if self.v > 180.0 else 1

    def reduced(self) -> tuple[float, float]:
        """(Hz, zenith angle) as face I would read them: Hz_II − 180°, 360° − V_II."""
        if self.face == 2:
            return wrap360(self.hz - 180.0), 360.0 - self.v
        return self.hz, self.v


@dataclass
class GsiFile:
    """What a GSI file holds: every sighting that parsed and every problem found."""

    format: str = ""  # "GSI-8" or "GSI-16"
    unit: str = ""  # gon, deg, dms, mil
    readings: list[Reading] = field(default_factory=list)
    problems: list[GsiProblem] = field(default_factory=list)
    ignored_lines: list[int] = field(default_factory=list)  # set-ups, codes: not sightings
    problem_count: int = 0  # all problems found; ``problems`` keeps the first MAX_PROBLEMS

    def add_problem(self, line: int, word: str, kind: str, code: str,
                    say: dict | None = None, **args: object) -> None:
        """Count a problem; keep it, its message made, while fewer than MAX_PROBLEMS are
        kept. ``say``: the message's arguments where they differ from the problem's."""
        self.problem_count += 1
        if len(self.problems) < MAX_PROBLEMS:
            self.problems.append(GsiProblem(line, word, kind,
                                            msg(code, **(args if say is None else say)), args))

    def points(self) -> list[str]:
        """Point names in the order of their first sighting."""
        return list(dict.fromkeys(r.point for r in self.readings))


def _problem(line: int, word: str, kind: str, message: str, **args: object) -> GsiProblem:
    return GsiProblem(line, word, kind, message, args)


def _angle(data: str, unit: str) -> float:
    """The digits of an angle word in degrees; ValueError says what is wrong."""
    if not data.isdigit() or not data.isascii():
        raise ValueError(msg("gsi.not_digits"))
    name, per_unit, decimals = ANGLE_UNITS[unit]
    n = int(data)
    if name == "dms":  # ddd mm ss s
        tenths, sec, mnt, deg = n % 10, n // 10 % 100, n // 1000 % 100, n // 100000
        if mnt >= 60 or sec >= 60:
            raise ValueError(msg("gsi.dms_60"))
        return deg + mnt / 60.0 + (sec + tenths / 10.0) / 3600.0
    return n / 10**decimals * per_unit


def parse_gsi(text: str | Iterable[str]) -> GsiFile:
    """Read GSI text or its lines, one pass; never raises: what does not parse is in
    ``problems`` with its line (the first MAX_PROBLEMS; ``problem_count`` counts them all)."""
    out = GsiFile()
    if isinstance(text, str):
        stream = _io.StringIO(text, newline=None)
        text = iter(lambda: stream.read(CHUNK), "")
    width, first_line = 0, 0
    unit_at = (0, "")
    add = out.add_problem
    for n, line in _blocks(text):
        block = line.strip()
        if block == "\x1a":  # DOS end of file
            continue
        if not out.format:
            first_line = n
            out.format = "GSI-16" if block.startswith("*") else "GSI-8"
            width = 23 if out.format == "GSI-16" else 15
        star = block.startswith("*")
        if star != (out.format == "GSI-16"):
            which = "GSI-16" if star else "GSI-8"
            first_word = _TOKEN.search(block)
            add(n, first_word.group() if first_word else "", "mixed_format",
                "gsi.mixed_format", which=which, format=out.format, first=first_line)
            continue
        words: dict[str, str] = {}
        bad = False
        start = len(block) - len(block.lstrip("*"))
        for k, match in enumerate(_TOKEN.finditer(block, start)):  # a line may be 60 MB
            if k == MAX_WORDS:
                add(n, "", "long_block", "gsi.long_block", n=MAX_WORDS)
                bad = True
                break
            token = match.group()
            if len(token) != width or not token[:2].isdigit() or token[6] not in "+-":
                add(n, token, "bad_word", "gsi.bad_word", format=out.format, data=width - 7)
                bad = True
                continue
            wi = token[:2]
            if wi in words:
                add(n, token, "twice", "gsi.twice", wi=wi)
                bad = True
                continue
            words[wi] = token
        if bad:
            continue
        if WI_HZ not in words and WI_V not in words:
            if WI_POINT not in words or COORDINATE_WORDS & words.keys():
                out.ignored_lines.append(n)  # a code block, a set-up or coordinates
                continue
        missing = [kind for wi, kind in ((WI_POINT, "no_point"), (WI_HZ, "no_hz"), (WI_V, "no_v"))
                   if wi not in words]
        if missing:
            for kind in missing:
                add(n, "", kind, f"gsi.{kind}")
            continue
        values = {}
        for wi in (WI_HZ, WI_V):
            token = words[wi]
            unit = token[5]
            if unit not in ANGLE_UNITS:
                add(n, token, "unit", "gsi.unit", digit=unit)
                break
            name = ANGLE_UNITS[unit][0]
            if not unit_at[1]:
                unit_at = (n, name)
                out.unit = name
            elif name != unit_at[1]:
                add(n, token, "mixed_units", "gsi.mixed_units",
                    say={"unit": msg(f"gsi.unit_name.{name}"), "first": unit_at[0],
                         "first_unit": msg(f"gsi.unit_name.{unit_at[1]}")},
                    unit=name, first_unit=unit_at[1], first=unit_at[0])
                break
            try:
                value = _angle(token[7:], unit)
            except ValueError as exc:
                add(n, token, "bad_angle", "gsi.bad_angle", say={"reason": message_of(exc)},
                    reason=str(exc))
                break
            if token[6] == "-" or value > 360.0:  # the full circle in every unit
                add(n, token, "range", "gsi.range_v" if wi == WI_V else "gsi.range")
                break
            values[wi] = value % 360.0
        else:
            v = values[WI_V]
            if v == 0.0 or v == 180.0:
                add(n, words[WI_V], "vertical", "gsi.vertical")
                continue
            name = words[WI_POINT][7:].lstrip("0") or "0"
            if has_unprintable(name):  # ESC, BEL, NUL: raw into a table, a terminal, a file
                add(n, words[WI_POINT], "name_control", "gsi.name_control")
                continue
            out.readings.append(Reading(n, name, values[WI_HZ], v))
    if not out.format:
        add(0, "", "empty", "gsi.empty")
    elif not out.problems and not out.readings:
        add(0, "", "no_sightings", "gsi.no_sightings")
    return out


def read_gsi(text: str, source: str = "") -> GsiFile:
    """``parse_gsi`` for the command line: the first problem raises ``GsiError``."""
    gsi = parse_gsi(text)
    if gsi.problems:
        raise GsiError(gsi.problems[0], source, gsi.problem_count)
    return gsi


def read_gsi_file(path: str | os.PathLike) -> GsiFile:
    """``parse_gsi`` of a file, streamed: a regular file of at most MAX_INPUT_BYTES (as a CSV),
    read a line at a time, so 60 MB of blank lines never become 60 million strings.
    ``FieldBookError`` for a file that is not one, or too big."""
    # GSI is ASCII; Latin-1 reads it as such, and a name typed with an accent is never refused
    with open_limited(path) as fh:
        text = _io.TextIOWrapper(fh, encoding="latin-1", newline=None)
        try:
            chunks = iter(lambda: text.read(CHUNK), "")
            return parse_gsi(_capped(chunks, MAX_INPUT_BYTES, str(path)))
        except OSError as exc:
            raise FieldBookError(msg("read.cannot", reason=str(exc.strerror or exc)),
                                 source=str(path)) from None


def _capped(chunks: Iterable[str], limit: int, source: str) -> Iterator[str]:
    """The text, until more than ``limit`` characters have come (a file still growing)."""
    total = 0
    for chunk in chunks:
        total += len(chunk)
        if total > limit:
            raise FieldBookError(msg("limit.file_more", limit=mib(limit)), source=source)
        yield chunk


# -- λ, β of one station ---------------------------------------------------------------------


@dataclass(frozen=True)
class StationDirection:
    """A row of a station's table from the file: λ (degrees, 0 … 360), β (elevation)."""

    point: str
    lam: float
    beta: float
    source: Direction


#: how far the readings of one point may differ (arc-seconds): repeated sightings in one face,
#: and face I against face II (twice the collimation or index error). A reference sighted a
#: second time 12° off was averaged in silently and shifted every λ by 6°.
SPREAD_LIMIT_ARCSEC = 60.0
FACES_LIMIT_ARCSEC = 600.0


def spread_problem(d: Direction) -> GsiProblem | None:
    """The problem of a point whose readings differ by more than an instrument's would."""
    for what, value, limit in (("hz", d.spread_hz_arcsec, SPREAD_LIMIT_ARCSEC),
                               ("v", d.spread_v_arcsec, SPREAD_LIMIT_ARCSEC),
                               ("faces_hz", _twice(d.hz_faces_arcsec), FACES_LIMIT_ARCSEC),
                               ("faces_v", _twice(d.index_arcsec), FACES_LIMIT_ARCSEC)):
        if value is not None and abs(value) > limit:
            lines = ", ".join(map(str, d.lines[:6])) + ("…" if len(d.lines) > 6 else "")
            args = {"point": d.point, "what": msg(f"gsi.spread_{what}"), "lines": lines,
                    "spread": format_dms(abs(value) / 3600.0, 0), "limit": f"{limit:g}"}
            return _problem(d.lines[-1], "", "spread", msg("gsi.spread", **args), **args)
    return None


def _twice(half: float | None) -> float | None:
    return None if half is None else 2.0 * half


def station_directions(directions: list[Direction], station: str, ref: str | None = None,
                       ref_azimuth: float | None = None,
                       source: str = "") -> list[StationDirection]:
    """λ = Hz − Hz_ref + A_ref, β = 90° − z for every point but the other station.

    ``ref`` defaults to the other station's name; without ``ref_azimuth`` the directions are in
    the base frame (A_ref = 90° at L, 270° at R), where the reference must be the other station,
    so it is not an object point and has no row. With an azimuth any point may be the reference
    and keeps its row — unless it is named as a station (L, R).
    """
    if station not in OTHER_STATION:
        raise ValueError(msg("gsi.station", station=station))
    ref = OTHER_STATION[station] if ref is None or not str(ref).strip() else str(ref).strip()
    by_name = {d.point: d for d in directions}
    if ref not in by_name:
        names = ", ".join(by_name) or "none"
        raise GsiError(_problem(0, "", "no_ref",
                                msg("gsi.no_ref", ref=ref,
                                    points=", ".join(by_name) or msg("gsi.no_points")),
                                ref=ref, points=names), source)
    a_ref = BASE_FRAME_REF[station] if ref_azimuth is None else float(ref_azimuth)
    if not math.isfinite(a_ref):
        raise ValueError(msg("gsi.ref_azimuth"))
    spread = [p for p in map(spread_problem, directions) if p is not None]
    if spread:  # the reference's first of all: a bad one shifts every λ
        spread.sort(key=lambda p: p.args["point"] != ref)
        raise GsiError(spread[0], source, len(spread))
    hz_ref = by_name[ref].hz
    skip = {"L", "R"} | ({ref} if ref_azimuth is None else set())
    return [StationDirection(d.point, wrap360(d.hz - hz_ref + a_ref), 90.0 - d.zenith, d)
            for d in directions if d.point not in skip]
