"""The window's stages by name, in their order of work, without Qt: the command line offers
them as ``gui --view`` before any window exists."""

STAGES = ("book", "plates", "orientation", "objects", "report", "surface")
