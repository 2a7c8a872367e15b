"""Counts read right in every language: a message about n has the plural forms of its language."""

from __future__ import annotations

import pytest

from core.base.messages import msg, render
from resources.messages import CATALOGUES, PLURAL

FORMS = {"en": 2, "ru": 3}  # gettext's nplurals


def test_every_language_has_a_plural_rule_and_its_forms():
    assert set(PLURAL) == set(CATALOGUES) == set(FORMS)
    for lang, cat in CATALOGUES.items():
        for code, template in cat.items():
            if isinstance(template, tuple):
                assert len(template) == FORMS[lang], (lang, code)
                assert all("{n}" in form for form in template), (lang, code)


@pytest.mark.parametrize("n, en, ru", [
    (1, "1 iteration", "1 итерацию"), (2, "2 iterations", "2 итерации"),
    (4, "4 iterations", "4 итерации"), (5, "5 iterations", "5 итераций"),
    (11, "11 iterations", "11 итераций"), (12, "12 iterations", "12 итераций"),
    (21, "21 iterations", "21 итерацию"), (22, "22 iterations", "22 итерации"),
    (0, "0 iterations", "0 итераций"), (111, "111 iterations", "111 итераций")])
def test_converged_in_n_iterations(n, en, ru):
    m = msg("solve.converged", n=n)
    assert str(m).endswith(en)
    assert render(m, "ru").endswith(ru)


def test_the_plural_codes_the_window_uses():
    assert render(msg("count.rows_skipped", n=1), "en") == "1 row skipped"
    assert render(msg("count.rows_skipped", n=3), "ru") == "пропущены 3 строки"
    assert render(msg("count.rows_deleted", n=5, table="t"), "ru") == "удалено 5 строк (t)"
