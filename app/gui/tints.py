"""The tints and text colours of the window's tables, shared by the field book, the
coordinates, the GSI import and the results: one meaning, one colour, whichever stage shows it."""

from PySide6.QtGui import QColor

INVALID = QColor(255, 205, 205)  # a cell that cannot be read
OUTLIER = QColor(255, 235, 160)  # a point the last solution flagged
SKIPPED = QColor(235, 235, 235)  # a row the last solution left out
COMPUTED = QColor(40, 90, 170)  # text of λ, β computed from coordinates
DERIVED = QColor(20, 120, 60)  # text of x, z derived from a scan's u, v
KIND = QColor(90, 90, 90)  # text of the point kind, which nobody types
