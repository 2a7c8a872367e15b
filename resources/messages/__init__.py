"""The message catalogues, one per language: a code → a template with named arguments.

``en`` names every code there is (the code list); another language's catalogue has the same
codes with the same arguments — a test holds them so. Each language is a package of parts
(``solve``, ``files``, ``words``) joined into one dict. To add a language, add a package
``<lang>/`` with the same parts as ``en/`` and list it here (the window's own widget texts are
in translations/, Qt's way).
"""

from __future__ import annotations

from . import en, ru

ENGLISH: dict[str, str] = en.MESSAGES
CATALOGUES: dict[str, dict[str, str]] = {"en": en.MESSAGES, "ru": ru.MESSAGES}
#: the languages offered (menus, ``--lang``), each named in its own words
LANGUAGES: dict[str, str] = {lang: cat["language.name"] for lang, cat in CATALOGUES.items()}
