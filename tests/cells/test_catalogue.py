"""The message catalogues: every code renders in every language, with the same arguments.

The list of codes is the English catalogue itself and the codes the source uses (found by
reading the source), never a hand-made list here.
"""

import copy
import pickle
import re
from pathlib import Path

import pytest

from core.base.angles import parse_angle
from core.base.errors import AngleError
from core.base.messages import Msg, fields, message_of, msg, render, term
from resources.messages import CATALOGUES, ENGLISH

ROOT = Path(__file__).resolve().parents[2]
_USE = re.compile(r"""\b(?:msg|text|Msg)\(\s*["']([a-z_]+\.[\w.]+)["']""")


def _codes_in_source() -> dict[str, str]:
    found = {}
    for folder in ("core", "app"):
        for path in (ROOT / folder).rglob("*.py"):
            for code in _USE.findall(path.read_text(encoding="utf-8")):
                found.setdefault(code, str(path.relative_to(ROOT)))
    return found


def _dummy(template: str) -> dict[str, object]:
    # a number fits every format spec the templates use ({n:d}, {cond:.3g}, {unit!r})
    return {name: 7 for name in fields(template)}


LANGS = sorted(CATALOGUES)


@pytest.mark.parametrize("lang", LANGS)
def test_every_language_has_every_code_with_the_same_arguments(lang):
    cat = CATALOGUES[lang]
    assert sorted(set(ENGLISH) - set(cat)) == [], f"{lang} lacks these codes"
    assert sorted(set(cat) - set(ENGLISH)) == [], f"{lang} has codes English does not"
    differ = [c for c in ENGLISH if fields(ENGLISH[c]) != fields(cat[c])]
    assert differ == [], f"{lang}: other arguments than English in {differ}"


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("code", sorted(ENGLISH))
def test_every_code_renders_in_every_language(code, lang):
    m = Msg(code, **_dummy(ENGLISH[code]))
    out = render(m, lang)  # a missing or misspelt argument raises here
    assert out.strip()
    if lang != "en" and not code.startswith("term.") and ENGLISH[code] != CATALOGUES[lang][code]:
        assert out != str(m)


def test_every_code_the_source_uses_is_in_the_catalogue():
    missing = {c: where for c, where in _codes_in_source().items() if c not in ENGLISH}
    assert missing == {}


def test_a_message_is_its_english_text_and_keeps_code_and_arguments():
    m = msg("angle.minutes", text="“12°60'”")
    assert m == "minutes must be below 60 in “12°60'”"
    assert (m.code, m.args) == ("angle.minutes", {"text": "“12°60'”"})
    assert render(m, "ru") == "минут должно быть меньше 60: “12°60'”"
    for twin in (copy.copy(m), copy.deepcopy(m), pickle.loads(pickle.dumps(m))):
        assert isinstance(twin, Msg) and twin.code == m.code and twin == m


def test_an_exception_carries_its_message_object():
    with pytest.raises(AngleError) as info:
        parse_angle("12°60'")
    got = message_of(info.value)
    assert isinstance(got, Msg) and got.code == "angle.minutes"
    assert str(info.value) == str(got)
    assert message_of(ValueError("plain")) == "plain"


def test_nested_messages_and_terms_render_in_the_language():
    inner = msg("angle.empty")
    assert render(msg("angle.not_angle", text=inner), "ru") == "угол не заполнен — не угол"
    assert render(term("model", "general"), "ru") == "общий случай"
    assert term("model", "foo") == "foo"  # not a named value: quoted as typed
    assert render("not a message", "ru") == "not a message"
    with pytest.raises(KeyError):
        msg("no.such.code")


@pytest.mark.parametrize("lang", LANGS)
def test_a_code_is_in_one_part_of_a_catalogue_only(lang):
    import importlib

    parts = importlib.import_module(f"resources.messages.{lang}").PARTS
    assert sorted(parts) == sorted(importlib.import_module("resources.messages.en").PARTS)
    for name, part in parts.items():
        other = {c for n, p in parts.items() if n != name for c in p}
        assert sorted(set(part) & other) == [], (lang, name)


def test_every_language_offered_has_both_catalogues():
    """A language is offered (window menu, ``--lang``) when it has a message catalogue; the
    window's own texts need its Qt catalogue too — a language added half-way fails here."""
    from resources.messages import LANGUAGES

    assert set(LANGUAGES) == set(CATALOGUES) and "en" in LANGUAGES
    assert len(set(LANGUAGES.values())) == len(LANGUAGES)  # each named in its own words
    for lang in set(LANGUAGES) - {"en"}:
        assert (ROOT / "resources" / "translations" / f"phototheo_{lang}.qm").is_file(), lang
        assert (ROOT / "resources" / "translations" / f"phototheo_{lang}.ts").is_file(), lang


def test_the_gsi_dialog_words_every_problem_the_reader_makes():
    """The import dialog says the file's problems in its own words (gsi.dialog.<kind>): a kind
    the reader can make without its dialog text would fall back to the command line's advice."""
    import ast

    tree = ast.parse((ROOT / "core" / "book" / "gsi.py").read_text(encoding="utf-8"))
    kinds = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", "") in ("_problem", "add"):
            kind = node.args[2]
            if isinstance(kind, ast.Constant):
                kinds.add(kind.value)
        if isinstance(node, ast.Tuple) and len(node.elts) == 2 \
                and isinstance(node.elts[1], ast.Constant) and str(node.elts[1].value) \
                .startswith("no_"):  # the (WI, kind) pairs of the missing words
            kinds.add(node.elts[1].value)
    assert len(kinds) >= 14
    assert sorted(k for k in kinds if f"gsi.dialog.{k}" not in ENGLISH) == []
