"""The project file (``.phototheo``): JSON that keeps every cell exactly as typed, with the
settings, plates and object-frame keys; versioned (an unknown version is refused)."""

from __future__ import annotations

import json
from dataclasses import asdict

from core.base import atomic
from core.base.errors import FieldBookError
from core.base.hints import StrPath
from core.base.limits import MAX_FIDUCIALS, read_limited
from core.base.messages import message_of, msg
from core.book import stations as objects_keys
from core.book.cells import parse_use
from core.book.fieldbook import (
    PIXEL_COLUMNS,
    STATIONS,
    TEXT_COLUMNS,
    FieldBook,
    Settings,
    empty_table,
)
from core.book.plate import plate_from_dict, plate_to_dict
from core.run.io_values import _SETTING_KEYS, _cell_text, _Invalid, _setting_value, focal_value

PROJECT_FORMAT = "phototheo-project"
PROJECT_VERSION = 2  # 2: u, v cells and the plates (§9); version 1 files still open
READABLE_VERSIONS = (1, 2)


def project_to_json(fb: FieldBook) -> str:
    stations = {}
    for st, t in fb.stations.items():
        stations[st] = [{c: (bool(r[c]) if c == "use" else _cell_text(r[c])) for c in t.columns
                         if c in (*TEXT_COLUMNS, "use", *PIXEL_COLUMNS)}
                        for r in t.records()]
    doc = {"format": PROJECT_FORMAT, "version": PROJECT_VERSION, "meta": dict(fb.meta),
           "settings": asdict(fb.settings), "focal": dict(fb.focal), "stations": stations,
           "plates": {st: plate_to_dict(p) for st, p in fb.plates.items() if not p.empty}}
    if fb.objects:
        doc["objects"] = fb.objects.to_dict()  # stations and coordinates (§10)
    return json.dumps(doc, ensure_ascii=False, indent=1)


def project_from_json(text: str, source: str = "") -> FieldBook:
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise FieldBookError(msg("project.not_json", reason=exc.msg, line=exc.lineno),
                             source=source) from None
    except RecursionError:
        raise FieldBookError(msg("project.too_deep"), source=source) from None
    except ValueError as exc:  # e.g. an integer of 5000 digits (Python refuses > 4300)
        raise FieldBookError(msg("project.not_json_value", reason=str(exc).split(";")[0]),
                             source=source) from None
    if not isinstance(doc, dict) or doc.get("format") != PROJECT_FORMAT:
        raise FieldBookError(msg("project.format", format=PROJECT_FORMAT), source=source)
    if doc.get("version") not in READABLE_VERSIONS:
        raise FieldBookError(msg("project.version", version=doc.get("version"),
                                 known=PROJECT_VERSION), source=source)
    part = "settings"
    try:
        known = {}
        for k, v in _mapping(doc, "settings").items():
            if k in _SETTING_KEYS:
                part = f"settings.{k}"
                known[k] = _setting_value(k, v)
        settings = Settings(**known)
        stations = {}
        for st, rows in _mapping(doc, "stations").items():
            part = f"stations.{st}"
            if st not in STATIONS or not isinstance(rows, list):
                raise ValueError(st)
            t = empty_table(len(rows))
            for c in (*TEXT_COLUMNS, *PIXEL_COLUMNS):
                t.set_column(c, [_cell_text(r.get(c, "")) for r in rows])
            t.set_column("use", [parse_use(r.get("use", True)) for r in rows])
            stations[st] = t
        plates = {}
        for st, d in _mapping(doc, "plates").items():
            part = f"plates.{st}"
            if st not in STATIONS:
                raise ValueError(st)
            marks = d.get("fiducials") if isinstance(d, dict) else None
            if isinstance(marks, list) and len(marks) > MAX_FIDUCIALS:
                raise _Invalid(msg("plate.too_many_marks", limit=MAX_FIDUCIALS))
            plates[st] = plate_from_dict(d)
        part = "focal"
        focal = {k: focal_value(v) for k, v in _mapping(doc, "focal").items() if k in STATIONS}
        part = "meta"
        meta = {k: str(v) for k, v in _mapping(doc, "meta").items()}
        part = "objects"
        objects = objects_keys.ObjectBook.from_dict(doc.get("objects", {}))
    except _Invalid as exc:
        raise FieldBookError(msg("project.invalid", part=part, reason=message_of(exc)),
                             source=source) from None
    except (TypeError, ValueError, AttributeError, KeyError, RecursionError, OverflowError):
        raise FieldBookError(msg("project.broken", part=part), source=source) from None
    return FieldBook(stations, focal, settings, meta, set(known), plates=plates, objects=objects)


def _mapping(doc: dict, key: str) -> dict:
    value = doc.get(key, {})
    if not isinstance(value, dict):
        raise TypeError(key)
    return value


def read_project(path: StrPath) -> FieldBook:
    try:
        text = read_limited(path).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise FieldBookError(msg("read.not_utf8", reason=exc.reason, start=exc.start),
                             source=str(path)) from None
    return project_from_json(text, str(path))


def save_project(fb: FieldBook, path: StrPath) -> None:
    """All or nothing (``core.base.atomic``): a failed save leaves the previous file whole."""
    atomic.write_text(path, project_to_json(fb))
