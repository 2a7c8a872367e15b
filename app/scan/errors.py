"""What opening or reading a scan can raise (every refusal a message code of the catalogues)."""

from __future__ import annotations

from core.base.errors import printable
from core.base.messages import msg


class ScanError(Exception):
    """A scan that cannot be shown; its message is the code ``scan.<kind>`` of the catalogues
    (resources/messages), ``params`` its values."""

    def __init__(self, kind: str, path, **params):
        self.kind = kind
        # a path from a book may hold anything: a message never carries a control character
        self.params = {"path": printable(path), **params}
        super().__init__(msg(f"scan.{kind}", **self.params))


class Cancelled(Exception):
    pass
