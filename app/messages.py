"""The core's messages in the interface language — now only a forwarder to the catalogue.

The solve path (cells, settings, field book, solver, interior orientation, plates) and the angles
speak in codes (``core.messages.Msg``), rendered through ``resources/messages/<lang>.py`` by
``core.messages.render``; the table of English shapes parsed back by regular expressions that
stood here is gone. Nothing in app/ calls this any more: it is left for callers outside the
tree until it is deleted.
"""

from __future__ import annotations

from core.messages import render


def localize(text: str, lang: str = "en") -> str:
    """``text`` from the core in ``lang``: a coded message through its catalogue, anything else
    as it is (no guessing by shape)."""
    return render(text, lang) if text else text
