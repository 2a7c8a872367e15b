"""The one bridge from the document's events (``app.events``) to Qt objects.

A view subscribes through ``subscribe(view, emitter, callback)``: the callback runs while the
view lives and is dropped when Qt destroys it, so a document that outlives its window (a test,
a reload) never calls into a deleted object.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QObject
from shiboken6 import isValid

from app.events import Event, EventEmitter


def subscribe(owner: QObject, emitter: EventEmitter, callback: Callable[[Event], object]) -> None:
    """``callback(event)`` for each event of ``emitter`` while ``owner`` lives."""
    def call(event: Event) -> None:
        if isValid(owner):
            callback(event)
        else:
            emitter.disconnect(call)

    emitter.connect(call)
    owner.destroyed.connect(lambda *_: emitter.disconnect(call))
