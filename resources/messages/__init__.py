"""The message catalogues, one per language: a code → a template with named arguments.

``en`` names every code there is (the code list); another language's catalogue has the same
codes with the same arguments — a test holds them so. A message about a count ``n`` may be a
tuple of plural forms instead of one template: as many as the language's rule in ``PLURAL``
tells apart. Each language is a package of parts
(``solve``, ``files``, ``words``) joined into one dict. To add a language, add a package
``<lang>/`` with the same parts as ``en/`` and list it here (the window's own widget texts are
in translations/, Qt's way).
"""

from __future__ import annotations

from . import en, ru

#: a template, or for a count the plural forms of one (chosen by ``PLURAL[lang](n)``)
Template = str | tuple[str, ...]

ENGLISH: dict[str, Template] = en.MESSAGES
CATALOGUES: dict[str, dict[str, Template]] = {"en": en.MESSAGES, "ru": ru.MESSAGES}


def _plural_en(n: int) -> int:
    return 0 if n == 1 else 1


def _plural_ru(n: int) -> int:
    """CLDR's one / few / many: 1, 21 итерация; 2–4, 22 итерации; 5–20, 11–14 итераций."""
    if n % 10 == 1 and n % 100 != 11:
        return 0
    return 1 if 2 <= n % 10 <= 4 and not 12 <= n % 100 <= 14 else 2


#: per language, which of a message's plural forms a count ``n`` takes (as gettext's
#: Plural-Forms): English has two, Russian three
PLURAL = {"en": _plural_en, "ru": _plural_ru}
#: the languages offered (menus, ``--lang``), each named in its own words
LANGUAGES: dict[str, str] = {lang: str(cat["language.name"]) for lang, cat in CATALOGUES.items()}
