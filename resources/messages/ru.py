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

    # --- scans (app/scan) ---
    "scan.missing": "{path}: скана нет на месте",
    "scan.not_image": "{path}: это не изображение, которое читает программа (TIFF, JPEG или PNG)",
    "scan.truncated": "{path}: файл обрезан или повреждён",
    "scan.empty": "{path}: в изображении нет пикселей ({width} × {height})",
    "scan.bilevel": "{path}: по 1-битному (чёрно-белому) скану измерять нельзя; сканируйте в 8 "
                    "или 16 бит",
    "scan.cmyk": "{path}: цвет CMYK не поддерживается; сохраните скан в оттенках серого или RGB",
    "scan.float": "{path}: отсчёты с плавающей точкой ({bits} бит) не поддерживаются; сохраните "
                  "в 8 или 16 бит",
    "scan.too_big": "{path}: {width} × {height} = {mpx} Мпикс — больше {limit} Мпикс, которые "
                    "открывает программа",
    "scan.unsupported": "{path}: не поддерживается: {detail}",
    "scan.changed": "{path}: скан изменён на диске, пока был открыт; откройте снимок заново",

    # --- terms: values named per language (core.messages.term) ---
    "term.model.general": "общий случай",
    "term.model.convergent": "конвергентный",
    "term.model.uniform": "равномерно отклонённый",

    # --- plots (app/plots*.py) ---

    # --- end of plots ---

    # --- report (app/report/*) ---

}
