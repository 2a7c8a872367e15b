"""Libraries' own chatter goes to ``logging``, not to the command line's stderr.

The command line promises one line on stderr for a problem and nothing else; Qt (``QPainter::
begin(): Returned false``, ``QStandardPaths: XDG_RUNTIME_DIR not set``, font notes) and matplotlib
(``Glyph 28857 missing from font(s) DejaVu Sans``) print their own. Here Qt's message handler and
Python's warnings are routed to the loggers ``phototheo.qt`` and ``py.warnings``; they are shown
only when ``PHOTOTHEO_LOG`` names a level (``PHOTOTHEO_LOG=debug phototheo solve …``).
"""

from __future__ import annotations

import logging
import os

QT_LOG = logging.getLogger("phototheo.qt")
_installed = False


def quiet_command_line() -> None:
    """Warnings into logging; logging to stderr only when PHOTOTHEO_LOG asks for it."""
    logging.captureWarnings(True)
    root = logging.getLogger()
    level = os.environ.get("PHOTOTHEO_LOG", "").strip().upper()
    if level and not root.handlers:
        logging.basicConfig(level=getattr(logging, level, logging.DEBUG),
                            format="phototheo log: %(name)s: %(message)s")
    elif not root.handlers:
        # Without a handler logging's "last resort" prints WARNING and above to stderr.
        root.addHandler(logging.NullHandler())


def route_qt_messages() -> None:
    """Qt's qDebug/qWarning/qCritical into ``phototheo.qt`` (call before the first Qt app)."""
    global _installed
    if _installed:
        return
    from PySide6.QtCore import QtMsgType, qInstallMessageHandler

    levels = {QtMsgType.QtDebugMsg: logging.DEBUG, QtMsgType.QtInfoMsg: logging.INFO,
              QtMsgType.QtWarningMsg: logging.WARNING, QtMsgType.QtCriticalMsg: logging.ERROR,
              QtMsgType.QtFatalMsg: logging.CRITICAL}

    def handler(kind, context, message):
        QT_LOG.log(levels.get(kind, logging.WARNING), "%s", message)

    qInstallMessageHandler(handler)
    _installed = True


#: what a platform plugin says of itself, not of the program: the offscreen plugin (a headless
#: run, a test machine) warns once per window that it cannot pass on size hints
PLATFORM_NOTES = ("This plugin does not support propagateSizeHints()",)


def drop_platform_notes() -> None:
    """Qt's messages to stderr as Qt prints them, less ``PLATFORM_NOTES`` (call before the
    first window). A command-line run routes them all to logging instead (route_qt_messages)."""
    global _installed
    if _installed:
        return
    import sys

    from PySide6.QtCore import qInstallMessageHandler

    def handler(kind, context, message):
        if message not in PLATFORM_NOTES:
            print(message, file=sys.stderr)

    qInstallMessageHandler(handler)
    _installed = True
