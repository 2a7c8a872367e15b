"""Fiducial marks on a scan (§12): shapes, sub-pixel location. Pure numpy/scipy; the scan comes
in as an array or a memory map read by windows (app/scan reads the files)."""

from .locate import Located, centre_on_click

__all__ = ["Located", "centre_on_click"]
