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

import math
from dataclasses import dataclass, field

from .angles import wrap180, wrap360
from .errors import PhotoTheoError
from .messages import message_of, msg, render

#: unit digit (position 6) → (name, degrees per unit, implied decimals)
ANGLE_UNITS = {"2": ("gon", 0.9, 5), "3": ("deg", 1.0, 5), "4": ("dms", 1.0, 5),
               "5": ("mil", 360.0 / 6400.0, 4)}
WI_POINT, WI_HZ, WI_V = "11", "21", "22"
#: words that say a block is a station set-up or coordinates, not a sighting (WI 81–88)
COORDINATE_WORDS = {"81", "82", "83", "84", "85", "86", "87", "88"}
OTHER_STATION = {"L": "R", "R": "L"}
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
        return render(msg("problem.source", source=self.source, text=text), lang) \
            if self.source else text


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


def parse_gsi(text: str) -> GsiFile:
    """Read GSI text; never raises: what does not parse is in ``problems`` with its line."""
    out = GsiFile()
    blocks = [(n, line.strip()) for n, line in enumerate(text.splitlines(), start=1)]
    blocks = [(n, b) for n, b in blocks if b and b != "\x1a"]  # blank lines, DOS end of file
    if not blocks:
        out.problems.append(_problem(0, "", "empty", msg("gsi.empty")))
        return out
    first_line, first = blocks[0]
    out.format = "GSI-16" if first.startswith("*") else "GSI-8"
    width = 23 if out.format == "GSI-16" else 15
    unit_at = (0, "")
    for n, block in blocks:
        star = block.startswith("*")
        if star != (out.format == "GSI-16"):
            which = "GSI-16" if star else "GSI-8"
            out.problems.append(_problem(
                n, block.split()[0], "mixed_format",
                msg("gsi.mixed_format", which=which, format=out.format, first=first_line),
                which=which, format=out.format, first=first_line))
            continue
        words: dict[str, str] = {}
        bad = False
        for token in block.lstrip("*").split():
            if len(token) != width or not token[:2].isdigit() or token[6] not in "+-":
                out.problems.append(_problem(
                    n, token, "bad_word",
                    msg("gsi.bad_word", format=out.format, data=width - 7),
                    format=out.format, data=width - 7))
                bad = True
                continue
            wi = token[:2]
            if wi in words:
                out.problems.append(_problem(n, token, "twice", msg("gsi.twice", wi=wi), wi=wi))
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
                out.problems.append(_problem(n, "", kind, msg(f"gsi.{kind}")))
            continue
        values = {}
        for wi in (WI_HZ, WI_V):
            token = words[wi]
            unit = token[5]
            if unit not in ANGLE_UNITS:
                out.problems.append(_problem(
                    n, token, "unit", msg("gsi.unit", digit=unit), digit=unit))
                break
            name = ANGLE_UNITS[unit][0]
            if not unit_at[1]:
                unit_at = (n, name)
                out.unit = name
            elif name != unit_at[1]:
                out.problems.append(_problem(
                    n, token, "mixed_units",
                    msg("gsi.mixed_units", unit=msg(f"gsi.unit_name.{name}"), first=unit_at[0],
                        first_unit=msg(f"gsi.unit_name.{unit_at[1]}")),
                    unit=name, first_unit=unit_at[1], first=unit_at[0]))
                break
            try:
                value = _angle(token[7:], unit)
            except ValueError as exc:
                out.problems.append(_problem(n, token, "bad_angle",
                                             msg("gsi.bad_angle", reason=message_of(exc)),
                                             reason=str(exc)))
                break
            if token[6] == "-" or value > 360.0:  # the full circle in every unit
                out.problems.append(_problem(n, token, "range",
                                             msg("gsi.range_v" if wi == WI_V else "gsi.range")))
                break
            values[wi] = value % 360.0
        else:
            v = values[WI_V]
            if v == 0.0 or v == 180.0:
                out.problems.append(_problem(n, words[WI_V], "vertical", msg("gsi.vertical")))
                continue
            name = words[WI_POINT][7:].lstrip("0") or "0"
            out.readings.append(Reading(n, name, values[WI_HZ], v))
    if not out.problems and not out.readings:
        out.problems.append(_problem(0, "", "no_sightings", msg("gsi.no_sightings")))
    return out


def read_gsi(text: str, source: str = "") -> GsiFile:
    """``parse_gsi`` for the command line: the first problem raises ``GsiError``."""
    gsi = parse_gsi(text)
    if gsi.problems:
        raise GsiError(gsi.problems[0], source, len(gsi.problems))
    return gsi


def decode(data: bytes) -> str:
    """GSI is ASCII; a point name typed with an accent is read as Latin-1, never refused."""
    try:
        return data.decode("ascii")
    except UnicodeDecodeError:
        return data.decode("latin-1")


# -- one direction per point: faces and repeated readings averaged ---------------------------


def _circular_mean(values: list[float]) -> tuple[float, float]:
    """Mean of directions near each other across the 0/360 wrap, and their spread (max − min)."""
    ref = values[0]
    offsets = [wrap180(v - ref) for v in values]
    return wrap360(ref + sum(offsets) / len(offsets)), max(offsets) - min(offsets)


@dataclass(frozen=True)
class Direction:
    """One point's sightings reduced to face I and averaged (degrees; spreads in arc-seconds).

    Each face is averaged first and the two face means then with equal weight, so that the
    collimation and index errors cancel also when a face was read more often than the other.
    """

    point: str
    hz: float
    zenith: float
    n_face1: int
    n_face2: int
    spread_hz_arcsec: float | None  # largest max − min of the readings of one face; None: 1 each
    spread_v_arcsec: float | None
    hz_faces_arcsec: float | None  # (Hz_I − (Hz_II − 180°)) / 2: 2c / sin z halved, both faces
    index_arcsec: float | None  # (V_I + V_II − 360°) / 2: the index error, both faces
    lines: tuple[int, ...]

    @property
    def both_faces(self) -> bool:
        return self.n_face1 > 0 and self.n_face2 > 0

    @property
    def faces(self) -> str:
        """'I+II', 'I', 'II'; with a count where a face was read more than once: '2I+II'."""
        parts = []
        for n, name in ((self.n_face1, "I"), (self.n_face2, "II")):
            if n:
                parts.append(f"{n}{name}" if n > 1 else name)
        return "+".join(parts)


def average_faces(readings: list[Reading]) -> list[Direction]:
    """One ``Direction`` per point name, in the order of the first sighting."""
    by_point: dict[str, list[Reading]] = {}
    for r in readings:
        by_point.setdefault(r.point, []).append(r)
    out = []
    for point, rs in by_point.items():
        means, spreads_hz, spreads_v = {}, [], []
        for face in (1, 2):
            red = [r.reduced() for r in rs if r.face == face]
            if not red:
                continue
            hz, s_hz = _circular_mean([h for h, _ in red])
            vs = [v for _, v in red]
            means[face] = (hz, sum(vs) / len(vs))
            if len(red) > 1:
                spreads_hz.append(s_hz * 3600.0)
                spreads_v.append((max(vs) - min(vs)) * 3600.0)
        if len(means) == 2:
            (h1, v1), (h2, v2) = means[1], means[2]
            hz = wrap360(h2 + wrap180(h1 - h2) / 2.0)
            zenith = (v1 + v2) / 2.0
            d_hz: float | None = wrap180(h1 - h2) / 2.0 * 3600.0
            d_v: float | None = (v1 - v2) / 2.0 * 3600.0
        else:
            hz, zenith = next(iter(means.values()))
            d_hz = d_v = None
        n1 = sum(r.face == 1 for r in rs)
        out.append(Direction(point, hz, zenith, n1, len(rs) - n1,
                             max(spreads_hz) if spreads_hz else None,
                             max(spreads_v) if spreads_v else None, d_hz, d_v,
                             tuple(r.line for r in rs)))
    return out


# -- λ, β of one station ---------------------------------------------------------------------


@dataclass(frozen=True)
class StationDirection:
    """A row of a station's table from the file: λ (degrees, 0 … 360), β (elevation)."""

    point: str
    lam: float
    beta: float
    source: Direction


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
    hz_ref = by_name[ref].hz
    skip = {"L", "R"} | ({ref} if ref_azimuth is None else set())
    return [StationDirection(d.point, wrap360(d.hz - hz_ref + a_ref), 90.0 - d.zenith, d)
            for d in directions if d.point not in skip]


def table_csv(rows: list[StationDirection], station: str, comment: str = "",
              base_frame: bool = False) -> str:
    """The station's table as a field-book CSV: point, λ, β in decimal degrees, x and z left
    empty for the plate measurements, and the faces and spreads (ignored by the reader)."""
    s = station
    lines = [f"# gsi: {comment}"] if comment else []
    if base_frame:  # base-frame directions are azimuths with the base at 90°
        lines.append("# base_azimuth: 90.0")
    lines.append(f"point,lambda_{s},beta_{s},x_{s},z_{s},faces_{s},spread_hz_{s},spread_v_{s}")

    def sec(v: float | None) -> str:
        return "" if v is None else f"{v:.1f}"

    for r in rows:
        name = r.point if not any(c in r.point for c in ',"') else '"' + \
            r.point.replace('"', '""') + '"'
        lines.append(f"{name},{r.lam:.8f},{r.beta:.8f},,,{r.source.faces},"
                     f"{sec(r.source.spread_hz_arcsec)},{sec(r.source.spread_v_arcsec)}")
    return "\n".join(lines) + "\n"
