"""The report's words are in the message catalogues (resources/messages, codes ``report.*``);
this names a value of a setting or a result the way the catalogue does, when it can."""

from __future__ import annotations

from core.base.messages import text
from resources.messages import ENGLISH


def named(family: str, value: object, lang: str) -> str:
    """The words for ``value`` in ``family`` (``named("report.model", "general", "ru")``; a space
    in the value is ``_`` in its code), or the value as given when the catalogue does not name it
    — a bad setting or a result the report has no words for is shown as it is."""
    code = f"{family}.{str(value).replace(' ', '_')}"
    return text(code, lang) if code in ENGLISH else str(value)
