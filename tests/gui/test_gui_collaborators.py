"""The window's parts are collaborators given what they need: FileActions works
with any parent widget, and edits arrive at the undo stack by a signal, not a callable poked into
the models."""

from __future__ import annotations

from PySide6.QtWidgets import QWidget

from app.gui.book.fieldbook_table import FieldBookTableModel
from app.gui.files import FileActions
from app.model import Document, SetCells, example_fieldbook


def test_file_actions_need_only_a_document_settings_a_parent_and_a_commit(tmp_path, settings,
                                                                          qtbot):
    parent = QWidget()
    qtbot.addWidget(parent)
    doc = Document(example_fieldbook(), None, recovery_dir=tmp_path / "rec")
    committed, replaced, saved, said = [], [], [], []
    files = FileActions(doc, settings, parent, lambda: committed.append(1))
    files.replaced.connect(lambda: replaced.append(doc.fieldbook))
    files.saved.connect(lambda path, clean: saved.append((path, clean)))
    files.message.connect(said.append)
    doc.modified = True
    path = str(tmp_path / "p.phototheo")
    assert files.save_to(path)
    assert committed and saved == [(path, True)] and said[-1] == f"Saved {path}"
    assert not doc.modified and doc.path == path
    assert files.recent_menu.actions()[0].text().endswith("p.phototheo")
    files.new_file()  # nothing unsaved: no question
    assert replaced == [doc.fieldbook] and doc.path is None
    assert list(doc.fieldbook.focal.values()) == [190.0, 190.0]


def test_table_edits_reach_the_undo_stack_by_a_signal(window, qtbot):
    model = window.table_models["L"]
    before = window.undo_stack.count()
    with qtbot.waitSignal(model.edit_requested) as blocker:
        model.setData(model.index(0, 0), "P-signal")
    command = blocker.args[0]
    assert isinstance(command, SetCells) and command.changes[0][3] == "P-signal"
    assert window.undo_stack.count() == before + 1
    window.undo_stack.undo()
    assert model.table.get(0, "point") != "P-signal"
    assert not hasattr(window.coordinates_model, "editor")


def test_a_model_nobody_listens_to_applies_its_edits_at_once(tmp_path):
    doc = Document(example_fieldbook(), None, recovery_dir=tmp_path / "rec")
    model = FieldBookTableModel(doc, "R")
    assert model.setData(model.index(1, 0), "alone")
    assert doc.fieldbook.stations["R"].get(1, "point") == "alone"
