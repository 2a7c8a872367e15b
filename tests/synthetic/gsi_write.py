"""Writing GSI: what a Leica theodolite would record for given sightings (samples and tests).

Readings are rounded to the resolution of the unit's implied decimals (0.1 mgon, 0.00001°,
0.1″, 0.0001 mil). ``synthetic_readings`` makes the two-face set a surveyor would observe, with a
collimation error c and an index error i that the faces cancel.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from core.base.angles import wrap360
from core.base.messages import msg
from core.base.vocab import AngleUnit, Station
from core.book.cells import parse_cell
from core.book.fieldbook import Settings
from core.book.gsi import ANGLE_UNITS, OTHER_STATION, WI_HZ, WI_V
from core.book.rows import BookRows

_DIGIT = {name: digit for digit, (name, _, _) in ANGLE_UNITS.items()}


def angle_data(deg: float, unit: str, width: int = 8) -> str:
    """The digits of a circle reading in ``unit`` (gon, deg, dms, mil), zero-padded."""
    deg = wrap360(deg)
    if unit == AngleUnit.DMS:
        tenths = round(deg * 36000.0) % (360 * 36000)
        d, rest = divmod(tenths, 36000)
        m, s = divmod(rest, 600)
        digits = f"{d}{m:02d}{s:03d}"
    else:
        _, per_unit, decimals = ANGLE_UNITS[_DIGIT[unit]]
        full = round(360.0 / per_unit * 10**decimals)
        digits = str(round(deg / per_unit * 10**decimals) % full)
    return digits.rjust(width, "0")


def angle_word(wi: str, deg: float, unit: str, gsi16: bool = False) -> str:
    width = 16 if gsi16 else 8
    return f"{wi}.10{_DIGIT[unit]}+{angle_data(deg, unit, width)}"


def point_word(block: int, name: str, gsi16: bool = False) -> str:
    width = 16 if gsi16 else 8
    if len(name) > width:
        raise ValueError(msg("gsi.name_long", name=name, width=width))
    return f"11{block % 10000:04d}+{name.rjust(width, '0')}"


def block_text(block: int, point: str, hz: float, v: float, unit: str = "gon",
               gsi16: bool = False, extra: tuple[str, ...] = ()) -> str:
    words = [point_word(block, point, gsi16), angle_word(WI_HZ, hz, unit, gsi16),
             angle_word(WI_V, v, unit, gsi16), *extra]
    return ("*" if gsi16 else "") + " ".join(words) + " "


@dataclass(frozen=True)
class Sighting:
    """What the theodolite records for one pointing: Hz and V circle readings, degrees."""

    point: str
    hz: float
    v: float
    extra: tuple[str, ...] = ()


def write_gsi(sightings: list[Sighting], unit: str = "gon", gsi16: bool = False,
              header: tuple[str, ...] = ()) -> str:
    """GSI text, one block a line (``header``: blocks written as they are, e.g. a set-up)."""
    lines = list(header)
    for n, s in enumerate(sightings, start=len(header) + 1):
        lines.append(block_text(n, s.point, s.hz, s.v, unit, gsi16, s.extra))
    return "\r\n".join(lines) + "\r\n"


def two_faces(point: str, hz: float, zenith: float, c_arcsec: float = 0.0,
              i_arcsec: float = 0.0) -> tuple[Sighting, Sighting]:
    """Face I and face II readings of one direction with collimation c and index error i:
    Hz_I = Hz + c/sin z, Hz_II = Hz + 180° − c/sin z; V_I = z + i, V_II = 360° − z + i."""
    dc = c_arcsec / 3600.0 / math.sin(math.radians(zenith))
    di = i_arcsec / 3600.0
    return (Sighting(point, wrap360(hz + dc), zenith + di),
            Sighting(point, wrap360(hz + 180.0 - dc), 360.0 - zenith + di))


def synthetic_readings(points: Iterable[object], lam: Iterable[float | str],
                       beta: Iterable[float | str], station: str, ref_azimuth: float,
                       orientation: float, ref_zenith: float = 90.2, c_arcsec: float = 12.0,
                       i_arcsec: float = -8.0, one_face: tuple[str, ...] = (),
                       twice: tuple[str, ...] = ()) -> list[Sighting]:
    """A set as observed: the other station (the reference sight) first, the points in face I,
    then face II in reverse order. ``orientation`` is the direction angle of the circle's zero;
    points in ``one_face`` are read in face I only, points in ``twice`` pointed twice in face I
    (1″ apart, as a second pointing would be). points, lam, beta: (n,), λ and β in degrees."""
    sights = [(OTHER_STATION[station], ref_azimuth, ref_zenith)]
    sights += [(str(p), float(a), 90.0 - float(b)) for p, a, b in zip(points, lam, beta,
                                                                      strict=True)]
    face1, face2 = [], []
    for name, az, zenith in sights:
        first, second = two_faces(name, az - orientation, zenith, c_arcsec, i_arcsec)
        face1.append(first)
        if name in twice:
            face1.append(Sighting(name, wrap360(first.hz + 1 / 3600), first.v - 1 / 3600))
        if name not in one_face:
            face2.append(second)
    return face1 + face2[::-1]


def sample_text(table: BookRows, station: str, base_azimuth: float, unit: str, gsi16: bool,
                orientation: float) -> str:
    """A GSI file of one station of a field book (its typed λ, β): the bundled samples."""
    settings = Settings()
    names = [str(p) for p in table.cells("point")]
    lam = [parse_cell("lam", t, settings) for t in table.cells("lam")]
    beta = [parse_cell("beta", t, settings) for t in table.cells("beta")]
    ref_azimuth = base_azimuth if station == Station.L else base_azimuth + 180.0
    sights = synthetic_readings(names, lam, beta, station, ref_azimuth, orientation,
                                one_face=(names[2],), twice=(names[4],))
    w = 16 if gsi16 else 8
    # The station's set-up block (coordinates, instrument height) is not a sighting: ignored.
    setup = ("*" if gsi16 else "") + " ".join([
        point_word(1, station, gsi16), f"84..10+{'0' * w}", f"85..10+{'0' * w}",
        f"86..10+{'0' * w}", f"88..10+{'1520'.rjust(w, '0')}"]) + " "
    # A slope distance on one sighting: the reader ignores distances.
    s = sights[1]
    sights[1] = Sighting(s.point, s.hz, s.v, (f"31..00+{'00412305'.rjust(w, '0')}",))
    return write_gsi(sights, unit, gsi16, header=(setup,))
