"""The scan reader's refusals in the interface language (codes ``scan.*`` of the catalogues)."""

from __future__ import annotations

from app.i18n import current_language
from app.scan.reader import ScanError
from core.messages import render


def scan_error_text(exc: ScanError) -> str:
    return render(exc.msg, current_language())
