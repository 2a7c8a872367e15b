"""The command line's JSON text (§8): UTF-8 as is, ``null`` for what is not a finite number.

orjson writes a 100 000-point solution ten times faster than ``json.dumps`` and reads numpy
arrays and scalars as they are; one format (indented by two) for every book, so a reader of a
small book and a program reading a big one see the same text.
"""

from __future__ import annotations

from typing import Any, BinaryIO

import orjson

OPTIONS = orjson.OPT_INDENT_2 | orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS


def dumps(doc: Any) -> str:
    """The JSON text of ``doc`` (dicts, lists, str, numbers, numpy arrays; NaN and ±inf as
    ``null``), without a final newline.

    Raises
    ------
    TypeError
        ``orjson.JSONEncodeError``, for an object JSON cannot hold or a str that is not valid
        UTF-8 (a lone surrogate).
    """
    return orjson.dumps(doc, option=OPTIONS).decode()


def write(doc: Any, out: BinaryIO) -> None:
    """``dumps(doc)`` and a newline into the binary stream ``out``, as bytes: a 100 000-point
    solution is 130 MB of text, and a str of it would be a second copy."""
    out.write(orjson.dumps(doc, option=OPTIONS | orjson.OPT_APPEND_NEWLINE))
