"""Fiducial marks found on a scan without a click (§12): shapes, the coarse search, sub-pixel
location, the verdicts, the synthetic truth. Pure numpy/scipy; the scan comes in as an array or
a memory map read by windows (app/scan reads the files)."""

from core.photo.marks.find import (
           FOUND,
           NOT_FOUND,
           REJECTED,
           MarkResult,
           MarksError,
           PlateMarks,
           find_marks,
)
from core.photo.marks.locate import Located, centre_on_click

__all__ = ["FOUND", "NOT_FOUND", "REJECTED", "MarkResult", "MarksError", "PlateMarks",
           "find_marks", "Located", "centre_on_click"]
