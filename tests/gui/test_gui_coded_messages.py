"""The window says the solve path's coded messages in its language (core.base.messages.render)."""

from PySide6.QtCore import Qt

TIP = Qt.ItemDataRole.ToolTipRole


def test_a_typed_cell_and_a_solver_failure_are_said_in_russian(window):
    window.set_language("ru")
    model = window.table_models["L"]
    model.setData(model.index(1, 3), "abc")  # x of a point: not a number
    assert model.data(model.index(1, 3), TIP) == "“abc” — не число"
    for row in range(2, model.rowCount()):  # one point left: too few for the general model
        model.setData(model.index(row, 5), Qt.CheckState.Unchecked.value,
                      Qt.ItemDataRole.CheckStateRole)
    window.solve_now()
    status = window.status.text()
    assert "для модели «общий случай» нужно не меньше 2 используемых точек" in status, status
    assert "needs at least" not in status


def test_a_direction_angle_out_of_range_is_refused_in_russian(window):
    window.set_language("ru")
    panel = window.project_panel
    edit = panel.widgets["settings.base_azimuth"]
    panel._line_done("settings.base_azimuth", "800")
    assert edit.toolTip() == "'800' — не дирекционный угол (0 … 360°)"
    window.set_language("en")
    panel._line_done("settings.base_azimuth", "800")
    assert edit.toolTip() == "'800' is not a direction angle of 0 … 360°"


def test_where_a_problem_is_is_said_in_the_language_too():
    """The results' and the objects' notes took str(problem), English, for the where part."""
    from core.base.errors import Problem
    from core.base.messages import msg

    p = Problem("L", -1, "", "focal_L", "", msg("book.focal_positive"))
    assert p.render("en") == str(p)
    ru = p.render("ru")
    assert ru.startswith("станция L") and "station" not in ru
