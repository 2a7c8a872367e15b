"""Headless Qt for every test: without a display Qt aborts unless the offscreen platform is set."""

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ.setdefault("MPLBACKEND", "Agg")
