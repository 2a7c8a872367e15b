"""'Find marks' on the plate view (§12): every fiducial mark of the plate found on its scan with
the book's pitch and hints by the code ``phototheo fiducials`` runs, on a worker thread with a
cancellable progress dialog; the found marks placed as one undo step, the others listed in the
panel and left for a click (the mark to click is chosen in the panel's list)."""

from __future__ import annotations

from dataclasses import replace

from app.cli_fiducials import plate_pitch
from app.gui.background import Cancelled, run_long
from app.gui.plates.plate_commands import SetFiducial, plate_of
from app.i18n import current_language
from core.base.messages import message_of, msg, render, text
from core.book.marks import find_plate_marks
from core.photo.marks.find import MarksError, PlateMarks


def find_on_plate(tabs, st: str) -> PlateMarks | None:
    """Find the marks of station ``st``'s plate and place them; the result, or None when there
    was nothing to search (said in the panel) or the person cancelled."""
    window, panel = tabs.window, tabs.panels[st]
    lang = current_language()
    setup = plate_of(window.document.fieldbook, st)
    marks = list(getattr(setup, "fiducials", None) or [])
    pyramid = panel.view.pyramid
    if not marks:
        panel.note(render(msg("marks.no_layout"), lang))
        return None
    if pyramid is None:
        panel.note(render(msg("marks.no_scan", station=st), lang))
        return None
    try:  # the pitch and the book's hints as the command line takes them
        pitch = plate_pitch(setup, panel.path, st)
        result = run_long(window, find_plate_marks, pyramid.levels[0], setup.copy(), st, pitch,
                          label=text("marks.finding", lang, station=st))
    except Cancelled:
        return None
    except MarksError as exc:
        panel.note(render(message_of(exc), lang))
        return None
    by = {m.name: m for m in result.marks}
    commands = [SetFiducial(st, i, f, replace(f, u_px=by[f.name].u, v_px=by[f.name].v))
                for i, f in enumerate(marks) if by[f.name].found]
    window.push_group(lambda: text("marks.undo", current_language(), station=st), commands)
    missing = [m for m in result.marks if not m.found]
    if missing:
        listed = "; ".join(f"{m.name}: {render(m.message, lang)}" for m in missing)
        panel.note(text("marks.placed_some", lang, found=len(commands), n=len(marks),
                        missing=listed))
        panel.target.setCurrentIndex(max(panel.target.findData(missing[0].name), 0))
    else:
        panel.note(text("marks.placed_all", lang, n=len(marks)))
    return result
