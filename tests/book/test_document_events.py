"""The document the window edits says what changed (app.model.Document.events), without Qt: a
view subscribes to what it shows instead of being refreshed by whoever made the change."""

from __future__ import annotations

from app.events import EmitterGroup
from app.model import Document, InsertRows, RemoveRows, SetCells, SetProject, example_fieldbook
from app.objects_model import InsertCoordinateRows, SetCoordinate


def _watched(tmp_path):
    doc = Document(example_fieldbook(), None, recovery_dir=tmp_path)
    seen: list[tuple] = []
    for name in doc.events.names:
        getattr(doc.events, name).connect(
            lambda e: seen.append((e.type, {k: v for k, v in vars(e).items()
                                            if k not in ("type", "source", "command")})))
    return doc, seen


def test_an_edit_of_cells_names_its_station_rows_and_columns(tmp_path):
    doc, seen = _watched(tmp_path)
    old = doc.fieldbook.stations["L"].get(3, "x")
    doc.apply(SetCells("L", [(3, "x", old, "1,5"), (1, "lam", "", "10")]))
    assert seen == [("dirty", {"modified": True}),
                    ("book", {"station": "L", "rows": (1, 3), "columns": ("lam", "x")}),
                    ("edited", {})]
    seen.clear()
    doc.apply(SetCells("L", [(3, "x", old, "1,5")]), undo=True)
    assert seen[0] == ("book", {"station": "L", "rows": (3,), "columns": ("x",)})
    assert doc.fieldbook.stations["L"].get(3, "x") == old


def test_rows_are_announced_before_they_move_and_after(tmp_path):
    doc, seen = _watched(tmp_path)
    n = len(doc.fieldbook.stations["R"])
    order = []
    doc.events.book_changing.connect(lambda e: order.append(len(doc.fieldbook.stations["R"])))
    doc.events.book.connect(lambda e: order.append(len(doc.fieldbook.stations["R"])))
    command = InsertRows("R", 2, 3)
    doc.apply(command)
    doc.apply(command, undo=True)
    assert order == [n, n + 3, n + 3, n]  # a Qt model's begin… comes before the change
    changing = [what for kind, what in seen if kind == "book_changing"]
    assert changing == [{"station": "R", "row": 2, "count": 3, "inserting": True},
                        {"station": "R", "row": 2, "count": 3, "inserting": False}]
    removed = RemoveRows("R", 0, 1)
    doc.apply(removed)
    assert [w["inserting"] for k, w in seen if k == "book_changing"][-1] is False


def test_project_values_coordinates_and_plates_have_their_own_events(tmp_path):
    doc, seen = _watched(tmp_path)
    doc.apply(SetProject("meta.name", "", "Survey"))
    doc.apply(InsertCoordinateRows(0))
    doc.apply(SetCoordinate(0, "E", "", "100.0"))

    class MarkMoved:  # a command of the plate stage: neither cells nor project values
        def do(self, fb):
            pass

        def undo(self, fb):
            pass

    doc.apply(MarkMoved())
    kinds = [k for k, _ in seen if k not in ("dirty", "edited")]
    assert kinds == ["project", "coordinates", "coordinates", "plates"]
    assert ("project", {"key": "meta.name"}) in seen
    assert [k for k, _ in seen].count("edited") == 4
    assert doc.fieldbook.objects.table.get(0, "E") == "100.0" and doc.title == "Survey"


def test_path_dirty_and_a_new_book_are_said_once_each(tmp_path):
    doc, seen = _watched(tmp_path)
    doc.modified = True
    doc.modified = True  # no change, no event
    doc.saved(str(tmp_path / "a.phototheo"))
    assert seen == [("dirty", {"modified": True}),
                    ("path", {"path": str(tmp_path / "a.phototheo")}),
                    ("dirty", {"modified": False})]
    seen.clear()
    doc.replace(example_fieldbook(), None)
    assert seen == [("path", {"path": None}), ("replaced", {})]


def test_a_callback_may_leave_while_the_event_is_said():
    group = EmitterGroup(object(), "book")
    got = []

    def once(event):
        got.append(event.rows)
        group.book.disconnect(once)

    group.book.connect(once)
    group.book.connect(lambda e: got.append("second"))
    group.book(rows=(1,))
    group.book(rows=(2,))
    assert got == [(1,), "second", "second"]
