"""Messages as codes: what the program says, as a code and its arguments, rendered per language.

Like scipy's ``status`` plus ``TERMINATION_MESSAGES``, the core never builds a sentence for a
person by hand: it makes ``msg("angle.minutes", text=…)`` and the catalogue of the language
(``resources/messages/<lang>/``, one per language, for the core, the plots and the report alike)
turns the code into words. A ``Msg`` *is* a ``str`` — its English text — so the command line, the
JSON output, logs and older callers need nothing; the window and the report render the same
object in their language with ``render(m, lang)``.

An argument that is itself a ``Msg`` (a term such as a model's name, or a message quoted inside
another) is rendered in the same language. Everything else is formatted by the template's own
format spec (``{cond:.3g}``).
"""

from __future__ import annotations

import string
from collections.abc import Mapping

from resources.messages import CATALOGUES, ENGLISH, PLURAL, Template


class Msg(str):
    """A message: its English text as the string value, with ``code`` and ``args`` kept."""

    code: str
    args: dict[str, object]

    def __new__(cls, code: str, **args: object) -> Msg:
        if code not in ENGLISH:
            raise KeyError(f"no message code {code!r} in resources/messages/en/")
        self = super().__new__(cls, _fill(ENGLISH[code], args, "en"))
        self.code = code
        self.args = args
        return self

    def __reduce__(self) -> tuple[object, ...]:
        # copy, deepcopy and pickle rebuild it from the code, not the text
        return (_rebuild, (self.code, tuple(self.args.items())))

    def __repr__(self) -> str:
        return f"Msg({self.code!r}, {self.args!r})"


def _rebuild(code: str, items: tuple[tuple[str, object], ...]) -> Msg:
    return Msg(code, **dict(items))


def msg(code: str, **args: object) -> Msg:
    """The message ``code`` with its arguments (``KeyError`` for a code no catalogue has)."""
    return Msg(code, **args)


def term(kind: str, value: object) -> Msg | str:
    """A value that the catalogue names per language (``term("model", "general")``), or the
    value as typed when it is not one of the named ones (a bad setting is quoted as given)."""
    code = f"term.{kind}.{value}"
    return Msg(code) if code in ENGLISH else str(value)


def _fill(template: Template, args: Mapping[str, object], lang: str) -> str:
    if not isinstance(template, str):  # plural forms: the count n chooses one
        n = args.get("n")
        count = int(n) if isinstance(n, (int, float)) and float(n).is_integer() else 2
        template = template[min(PLURAL[lang](abs(count)), len(template) - 1)]
    values = {k: render(v, lang) if isinstance(v, Msg) else v for k, v in args.items()}
    return template.format(**values)


def render(message: object, lang: str = "en") -> str:
    """``message`` in ``lang``: a ``Msg`` through that language's catalogue (English where the
    catalogue lacks the code), anything else — an operating system's text, a number — as it is."""
    if message is None:
        return ""
    if not isinstance(message, Msg):
        return str(message)
    if lang == "en" or lang not in CATALOGUES:
        return str.__str__(message)
    template = CATALOGUES[lang].get(message.code, ENGLISH[message.code])
    return _fill(template, message.args, lang)


def text(code: str, lang: str = "en", **args: object) -> str:
    """The words of ``code`` in ``lang`` at once (the plots' and the report's labels)."""
    return render(Msg(code, **args), lang)


def message_of(exc: BaseException) -> Msg | str:
    """The message an exception carries: its ``Msg`` when it was raised with one."""
    first = exc.args[0] if exc.args else ""
    return first if isinstance(first, Msg) else str(exc)


def fields(template: Template) -> set[str]:
    """The argument names a template (or all its plural forms) uses: the catalogue test
    compares them across languages."""
    forms = (template,) if isinstance(template, str) else template
    return {name.split(".")[0].split("[")[0] for form in forms
            for _lit, name, _spec, _conv in string.Formatter().parse(form) if name}
