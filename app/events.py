"""Events a Qt-free object emits and its views subscribe to (napari's evented models, small).

``EmitterGroup(source, "book", "solution", …)`` has one ``EventEmitter`` per name:
``group.book.connect(callback)``, then ``group.book(station="L", rows=(3,))`` calls every
callback with an ``Event`` whose attributes are those keywords. The emitter knows nothing of Qt,
so the document and its tests run without a window; a Qt view connects a plain method.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

Callback = Callable[["Event"], object]


class Event:
    """What happened: ``type`` (the emitter's name), ``source`` and the keywords it was given."""

    def __init__(self, type: str, source: object, **what: Any) -> None:  # noqa: A002 - napari's name
        self.type, self.source = type, source
        self.__dict__.update(what)

    def __getattr__(self, name: str) -> Any:  # only for a keyword the emitter was not given
        raise AttributeError(f"event {self.type!r} has no {name!r}")

    def __repr__(self) -> str:
        what = ", ".join(f"{k}={v!r}" for k, v in vars(self).items() if k not in ("type", "source"))
        return f"Event({self.type!r}, {what})"


class EventEmitter:
    """Callbacks of one kind of event, called in the order they connected."""

    def __init__(self, source: object, type: str) -> None:  # noqa: A002 - napari's name
        self.source, self.type = source, type
        self.callbacks: list[Callback] = []

    def connect(self, callback: Callback) -> Callback:
        if callback not in self.callbacks:
            self.callbacks.append(callback)
        return callback

    def disconnect(self, callback: Callback | None = None) -> None:
        """That callback, or every one (None)."""
        if callback is None:
            self.callbacks.clear()
        elif callback in self.callbacks:
            self.callbacks.remove(callback)

    def __call__(self, **what: Any) -> Event:
        event = Event(self.type, self.source, **what)
        for callback in list(self.callbacks):  # one may disconnect itself meanwhile
            callback(event)
        return event


class EmitterGroup:
    """One ``EventEmitter`` per name, as attributes."""

    def __init__(self, source: object, *names: str) -> None:
        self.names = names
        for name in names:
            setattr(self, name, EventEmitter(source, name))

    def __getattr__(self, name: str) -> EventEmitter:  # the type checker's view of the names
        raise AttributeError(f"no event {name!r} among {', '.join(self.names)}")
