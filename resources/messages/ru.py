"""Русский: те же коды, что в en.py, с теми же аргументами."""

MESSAGES: dict[str, str] = {
    # --- angles (core/angles.py) ---
    "angle.decimals_last": "дробной может быть только последняя часть: {text}",
    "angle.minutes": "минут должно быть меньше 60: {text}",
    "angle.seconds": "секунд должно быть меньше 60: {text}",
    "angle.not_angle": "{text} — не угол",
    "angle.not_angle_hint": "{text} — не угол (градусы, 123°45'06.7\" или гоны)",
    "angle.not_finite": "{text} — не конечный угол",
    "angle.empty": "угол не заполнен",
    "angle.unit": "единица — одна из {units}, а не {unit!r}",

    # --- solve path: cells, settings, field book, solver, interior, plates (section A) ---

    # --- end of section A ---

    # --- files, stations, object points, GSI (section B) ---

    # --- end of section B ---

    # --- terms: values named per language (core.messages.term) ---
    "term.model.general": "общий случай",
    "term.model.convergent": "конвергентный",
    "term.model.uniform": "равномерно отклонённый",

    # --- plots (app/plots*.py) ---

    # --- end of plots ---

    # --- report (app/report/*) ---

}
