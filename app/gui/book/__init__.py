"""The Book stage: the stations' field-book tables and their editing (typed cells, paste and
fill, undo commands), the solution's findings on the cells, the project's settings, the stations
and coordinates, GSI import."""
