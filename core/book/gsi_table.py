"""One direction per point from a GSI file's sightings (faces and repeated readings averaged),
and a station's table written as a field book reads it (§11). Re-exported by ``core.book.gsi``."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from core.base.angles import wrap180, wrap360
from core.base.messages import Msg, msg
from core.book.csv_cells import csv_name

if TYPE_CHECKING:
    from core.book.gsi import Reading, StationDirection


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


def reference_note(d: Direction) -> Msg:
    """How well the reference's own readings agree: a λ is only as good as its reference."""
    hz = [v for v in (d.spread_hz_arcsec, d.hz_faces_arcsec and 2 * abs(d.hz_faces_arcsec))
          if v is not None]
    zen = [v for v in (d.spread_v_arcsec, d.index_arcsec and 2 * abs(d.index_arcsec))
           if v is not None]
    if not hz:
        return msg("gsi.reference_single", ref=d.point, faces=d.faces)
    return msg("gsi.reference_spread", ref=d.point, faces=d.faces, hz=f"{max(hz):.1f}",
               v=f"{max(zen, default=0.0):.1f}")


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
        name = csv_name(r.point)
        name = name if not any(c in name for c in ',"') else '"' + name.replace('"', '""') + '"'
        lines.append(f"{name},{r.lam:.8f},{r.beta:.8f},,,{r.source.faces},"
                     f"{sec(r.source.spread_hz_arcsec)},{sec(r.source.spread_v_arcsec)}")
    return "\n".join(lines) + "\n"
