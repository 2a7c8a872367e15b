"""The plate setup of a station: its scan, interior orientation and fiducial marks (§9).

A ``PlateSetup`` is what the field book says about one plate: the scan's path (relative to the
field book; solving never opens it), the interior orientation model, the pixel pitch, the
principal point in px and the fiducial marks. It is read from and written back to the ``# key:
value`` lines of a field book (``scan_S``, ``interior_S``, ``pixel_mm_S``, ``principal_px_S``,
``fiducial_S: NAME X_MM Z_MM [U_PX V_PX]`` one line per mark) and kept in the project file.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass, field

from core.base.errors import FieldBookError, has_unprintable, printable
from core.base.limits import MAX_FIDUCIALS
from core.base.messages import message_of, msg, term
from core.photo.interior import MODELS, Fiducial, InteriorError, InteriorResult, fit_interior

__all__ = ["PlateSetup", "Fiducial", "plate_key", "apply_plate_lines", "plate_lines",
           "plate_to_dict", "plate_from_dict"]

#: the plate's header keys, each followed by _L or _R
PLATE_KEYS = ("scan", "interior", "pixel_mm", "principal_px", "fiducial")
#: optional hints for finding the marks (§12): kept as typed, judged by core.book.marks (a bad
#: one stops the search for marks, never the solution)
PLATE_HINTS = ("fiducial_mark", "fiducial_size")
# the hints first: "fiducial" alone would not match them, but the longer names must win
_KEY = re.compile(rf"^({'|'.join((*PLATE_HINTS, *PLATE_KEYS))})_?([LR])$", re.IGNORECASE)


@dataclass
class PlateSetup:
    """One station's plate. ``interior`` is None while no model is chosen (then pixel
    coordinates cannot become millimetres, and a row giving u, v is a problem)."""

    scan: str | None = None
    interior: str | None = None
    pixel_mm: float | None = None
    principal_px: tuple[float, float] | None = None
    fiducials: list[Fiducial] = field(default_factory=list)
    hints: dict[str, str] = field(default_factory=dict)  # PLATE_HINTS → the value as typed

    def copy(self) -> PlateSetup:
        pp = self.principal_px
        return PlateSetup(self.scan, self.interior, self.pixel_mm,
                          None if pp is None else (pp[0], pp[1]), list(self.fiducials),
                          dict(self.hints))

    @property
    def empty(self) -> bool:
        return (self.scan is None and self.interior is None and self.pixel_mm is None
                and self.principal_px is None and not self.fiducials and not self.hints)

    def fit(self) -> InteriorResult | None:
        """The interior orientation, or None when no model is chosen; raises ``InteriorError``
        (too few marks, a mark measured twice, a missing pitch) for one that cannot be made."""
        if self.interior is None:
            return None
        return fit_interior(self.interior, self.fiducials, self.pixel_mm, self.principal_px)


def plate_key(key: str) -> tuple[str, str] | None:
    """'fiducial_L' → ('fiducial', 'L'); None for a key that is not about a plate."""
    m = _KEY.match(key.strip())
    return (m.group(1).lower(), m.group(2).upper()) if m else None


def _number(text: str) -> float:
    value = float(text.strip().replace("\u2212", "-").replace(",", "."))
    if not math.isfinite(value):
        raise ValueError(text)
    return value


def _numbers(text: str) -> list[float]:
    # Decimal commas are allowed, so the numbers are separated by blanks or ';' only.
    return [_number(t) for t in re.split(r"[\s;]+", text.strip()) if t]


def apply_plate_line(plates: dict, key: str, value: str) -> None:
    """One ``# key: value`` line into ``plates`` (station → PlateSetup); ValueError if the value
    is not what the key takes."""
    kind, st = plate_key(key)  # type: ignore[misc]  # callers pass plate keys only
    setup = plates.setdefault(st, PlateSetup())
    value = value.strip()
    if kind in PLATE_HINTS:
        setup.hints[kind] = value
    elif kind == "scan":
        if has_unprintable(value):  # a NUL is no path; ESC would reach a terminal or a label
            raise ValueError(msg("plate.scan_control", path=printable(value)))
        setup.scan = value or None
    elif kind == "interior":
        model = value.lower()
        if model not in MODELS:
            raise ValueError(msg("plate.interior_model", choices=", ".join(MODELS)))
        setup.interior = model
    elif kind == "pixel_mm":
        p = _number(value)
        if not p > 0:
            raise ValueError(msg("plate.pitch"))
        setup.pixel_mm = p
    elif kind == "principal_px":
        nums = _numbers(value)
        if len(nums) != 2:
            raise ValueError(msg("plate.principal"))
        setup.principal_px = (nums[0], nums[1])
    else:
        if len(setup.fiducials) >= MAX_FIDUCIALS:
            raise ValueError(msg("plate.too_many_marks", limit=MAX_FIDUCIALS))
        parts = value.split()
        if len(parts) not in (3, 5):
            raise ValueError(msg("plate.fiducial"))
        nums = [_number(t) for t in parts[1:]]
        u, v = (nums[2], nums[3]) if len(nums) == 4 else (None, None)
        setup.fiducials.append(Fiducial(parts[0], nums[0], nums[1], u, v))


def apply_plate_lines(lines: Iterable[tuple[str, str, int]],
                      source: str = "") -> dict[str, PlateSetup]:
    """Plates from ``(key, value, line)`` triples; ``FieldBookError`` names the line and key."""
    plates: dict[str, PlateSetup] = {}
    for key, value, number in lines:
        try:
            apply_plate_line(plates, key, value)
        except ValueError as exc:
            why = message_of(exc) if str(exc) and str(exc) != value else ""
            code = "plate.header" + ("_line" if number else "") + ("_why" if why else "")
            raise FieldBookError(msg(code, line=number, key=key.strip(), value=value.strip(),
                                     reason=why), source=source) from None
    return plates


def _g(v: float) -> str:
    return repr(float(v)) if abs(v - round(v, 6)) > 1e-12 else f"{v:g}"


def plate_lines(plates: dict[str, PlateSetup]) -> list[tuple[str, str]]:
    """The ``# key: value`` lines that give ``plates`` back (the CSV writer's part)."""
    out = []
    for st in sorted(plates):
        p = plates[st]
        if p.scan is not None:
            out.append((f"scan_{st}", p.scan))
        if p.interior is not None:
            out.append((f"interior_{st}", p.interior))
        if p.pixel_mm is not None:
            out.append((f"pixel_mm_{st}", _g(p.pixel_mm)))
        if p.principal_px is not None:
            out.append((f"principal_px_{st}", " ".join(_g(c) for c in p.principal_px)))
        for f in p.fiducials:
            vals = [f.x_mm, f.z_mm]
            if f.measured and f.u_px is not None and f.v_px is not None:
                vals += [f.u_px, f.v_px]
            out.append((f"fiducial_{st}", " ".join([f.name] + [_g(c) for c in vals])))
        out += [(f"{h}_{st}", p.hints[h]) for h in PLATE_HINTS if h in p.hints]
    return out


def plate_to_dict(p: PlateSetup) -> dict:
    """A plate for the project file (JSON)."""
    return {"scan": p.scan, "interior": p.interior, "pixel_mm": p.pixel_mm,
            "principal_px": None if p.principal_px is None else list(p.principal_px),
            "fiducials": [{"name": f.name, "x_mm": f.x_mm, "z_mm": f.z_mm,
                           "u_px": f.u_px if f.measured else None,
                           "v_px": f.v_px if f.measured else None} for f in p.fiducials],
            **({"hints": dict(p.hints)} if p.hints else {})}


def _opt_float(v: object) -> float | None:
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ValueError(v)
    return float(v)


def plate_from_dict(d: dict) -> PlateSetup:
    """A plate from the project file; ValueError/TypeError for one that is not valid."""
    if not isinstance(d, dict):
        raise TypeError(d)
    interior = d.get("interior")
    if interior is not None and interior not in MODELS:
        raise ValueError(interior)
    scan = d.get("scan")
    if scan is not None and not isinstance(scan, str):
        raise TypeError(scan)
    if scan is not None and has_unprintable(scan):
        raise ValueError(scan)
    pp = d.get("principal_px")
    if pp is not None:
        if not isinstance(pp, list) or len(pp) != 2:
            raise ValueError(pp)
        pp = (_opt_float(pp[0]), _opt_float(pp[1]))
        if None in pp:
            raise ValueError(pp)
    fids = []
    for f in d.get("fiducials", []) or []:
        # a None x_mm or z_mm is refused just below (as a None in pp is above)
        fids.append(Fiducial(str(f["name"]), _opt_float(f["x_mm"]), _opt_float(f["z_mm"]),  # type: ignore[arg-type]
                             _opt_float(f.get("u_px")), _opt_float(f.get("v_px"))))
        if fids[-1].x_mm is None or fids[-1].z_mm is None:
            raise ValueError(f)
    hints = d.get("hints") or {}
    if not isinstance(hints, dict) or not all(
            k in PLATE_HINTS and isinstance(v, str) for k, v in hints.items()):
        raise ValueError(hints)
    return PlateSetup(scan, interior, _opt_float(d.get("pixel_mm")), pp, fids,  # type: ignore[arg-type]
                      dict(hints))


def fit_or_problem(setup: PlateSetup | None) -> tuple[InteriorResult | None, str]:
    """The interior orientation of ``setup`` and, when it cannot be made, why (else "")."""
    if setup is None:
        return None, ""
    try:
        res = setup.fit()
    except InteriorError as exc:
        return None, message_of(exc)
    if res is not None and not res.success:
        return None, msg("interior.failed", model=term("interior", res.model),
                         reason=res.message)
    return res, ""
