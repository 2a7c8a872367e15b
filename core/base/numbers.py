"""The grammar of a plain number cell, written once for every reader.

A plain number is what Python's ``float`` reads of an optional sign, digits with an optional
decimal point (or a point and digits) and an optional exponent: ``-56.83``, ``.5``, ``1e3``.
What a person types is brought to it first: spaces around it dropped, the typographic minus
``−`` and the decimal comma read as ``-`` and ``.``.
"""

from __future__ import annotations

import re

#: digits with an optional decimal point, or a point and digits (no sign, no exponent)
UNSIGNED = r"\d+(?:\.\d*)?|\.\d+"
#: a whole plain number (use ``fullmatch``); ASCII digits only, as ``float`` would not say
PLAIN_NUMBER = re.compile(rf"[+-]?(?:{UNSIGNED})(?:[eE][+-]?\d+)?", re.ASCII)


def typed(text: object) -> str:
    """``text`` as the number grammar reads it: stripped, ``−`` as ``-``, ``,`` as ``.``."""
    return str(text).strip().replace("\u2212", "-").replace(",", ".")


def is_plain(text: str) -> bool:
    """Whether ``text`` is a plain number as it stands (nothing brought to the grammar)."""
    return PLAIN_NUMBER.fullmatch(text) is not None
