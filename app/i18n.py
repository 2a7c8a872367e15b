"""Languages of the window: our Qt Linguist catalogue plus Qt's own (``qtbase_ru``).

Switching at run time removes the old translators and installs the new ones; Qt then sends a
LanguageChange event to every widget, and the window retranslates its texts.
"""

from __future__ import annotations

from importlib.resources import files

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QTranslator

from resources.messages import LANGUAGES


class _Languages:
    """The language in force and the translators installed for it: read through
    ``current_language()``, changed only by ``set_language()``."""

    def __init__(self) -> None:
        self.current = "en"
        self.installed: list[QTranslator] = []


_STATE = _Languages()


def current_language() -> str:
    """The language last set (for texts made outside Qt's catalogue: the core's messages)."""
    return _STATE.current


def translations_dir() -> str:
    return str(files("resources.translations"))


def system_language() -> str:
    name = QLocale.system().name()[:2]
    return name if name in LANGUAGES else "en"


def set_language(lang: str) -> str:
    """Install the translators of ``lang`` ('en' removes them); returns the language in force.
    Without a Qt application (the command line) only the language is remembered."""
    app = QCoreApplication.instance()
    lang = lang if lang in LANGUAGES else "en"
    _STATE.current = lang
    if app is None:
        return lang
    for tr in _STATE.installed:
        app.removeTranslator(tr)
    _STATE.installed.clear()
    if lang == "en":
        return lang
    ours = QTranslator(app)
    if ours.load(f"phototheo_{lang}", translations_dir()):
        app.installTranslator(ours)
        _STATE.installed.append(ours)
    qt = QTranslator(app)
    if qt.load(f"qtbase_{lang}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
        app.installTranslator(qt)
        _STATE.installed.append(qt)
    return lang
