"""What reading a book ignored is said in the window: tinted in the status bar, in its language."""

from __future__ import annotations

from pathlib import Path

SAMPLES = Path(__file__).resolve().parents[2] / "resources" / "samples"


def test_an_unknown_header_key_is_shown_tinted_until_another_book(window, tmp_path):
    book = tmp_path / "book.csv"
    book.write_text("# modle: convergent\n" + (SAMPLES / "general_pair.csv").read_text(
        encoding="utf-8"), encoding="utf-8")
    assert not window.notices.isVisibleTo(window)
    assert window.files.open_file(str(book))
    assert window.notices.isVisibleTo(window)
    assert "'modle'" in window.notices.text() and "'model'" in window.notices.text()
    assert "background" in window.notices.styleSheet()
    window.set_language("ru")
    assert "неизвестен" in window.notices.text()
    assert window.files.open_file(str(SAMPLES / "general_pair.csv"))
    assert not window.notices.isVisibleTo(window)
