"""Scanned plates: reading big scans and their tiled multi-resolution pyramid (Qt-free).

``reader`` opens TIFF (``tiff``: tifffile + imagecodecs), JPEG and PNG (Pillow, libjpeg, and
``pngrows`` for a PNG's rows) behind the checks of ``source`` and one set of messages, in memory
bounded by a band of rows; ``pyramid`` builds the 2×2-averaged levels (``halve``) once and keeps
them in a disk cache of ``.npy`` files read with pread (``filearray``); ``centring`` refines a
mark to sub-pixel precision.
"""
