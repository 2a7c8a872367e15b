"""A file that cannot be opened or saved is said in the window's language (core messages are
codes rendered through the catalogue), and in English exactly as the command line says it."""

from __future__ import annotations

from pathlib import Path


def _open_broken(window, tmp_path: Path) -> Path:
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n", encoding="utf-8")
    assert window.files.open_file(str(bad)) is False
    return bad


def test_a_file_that_cannot_be_opened_is_said_in_russian(window, messages, tmp_path):
    window.set_language("ru")
    bad = _open_broken(window, tmp_path)
    title, text, _ = messages[-1]
    assert text == f"{bad}: нет столбца 'point' (столбцы: a, b)"
    assert title != "Cannot open the file"  # the window's own words are translated by Qt


def test_in_english_the_dialog_says_what_the_command_line_says(window, messages, tmp_path):
    window.set_language("en")
    bad = _open_broken(window, tmp_path)
    assert messages[-1][1] == f"{bad}: no 'point' column (columns are a, b)"


def test_a_failed_save_names_the_reason_in_russian(window, messages, tmp_path):
    window.set_language("ru")
    folder = tmp_path / "folder.phototheo"
    folder.mkdir()  # not a regular file: the atomic writer refuses it
    assert window.files.save_to(str(folder)) is False
    text = messages[-1][1]
    assert "не обычный файл" in text and "not a regular file" not in text


def test_the_problems_of_a_book_are_detailed_in_russian(window, messages, tmp_path):
    from app.gui.errors import known_error
    from core.base.errors import FieldBookError, Problem
    from core.base.messages import msg

    window.set_language("ru")
    problems = [Problem("", 0, "A", "H", "", msg("objects.coordinates_twice", point="A"), 4),
                Problem("", 1, "", "point", "", msg("objects.no_name"), 5)]
    known_error(window, FieldBookError("invalid", problems, source="b.csv"))
    _, text, details = messages[-1]
    assert text == "b.csv: строка 4, точка 'A', столбец 'H': координаты точки 'A' даны дважды " \
        "(и ещё 1)"
    assert details.splitlines()[1] == "строка 5, столбец 'point': у точки нет названия"


def test_the_file_dialog_speaks_russian_in_every_label(qapp):
    """Qt's own dialog: its catalogue lacks two labels of this Qt's form; ours has them."""
    from PySide6.QtWidgets import QFileDialog, QLabel

    from app import i18n

    i18n.set_language("ru")
    try:
        dialog = QFileDialog(None, "x")
        dialog.setOption(QFileDialog.Option.DontUseNativeDialog)
        labels = [label.text() for label in dialog.findChildren(QLabel) if label.text()]
        assert len(labels) == 3
        assert not any(c.isascii() and c.isalpha() for text in labels for c in text), labels
        import shiboken6

        shiboken6.delete(dialog)  # now: it writes its state to this test's settings folder
    finally:
        i18n.set_language("en")
