"""Русский: the angles, the solve path (cells, settings, field book, solver, interior orientation,
plates) and the terms (the same codes and arguments as en/solve.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # --- angles (core/base/angles.py) ---
    "angle.decimals_last": "дробной может быть только последняя часть: {text}",
    "angle.minutes": "минут должно быть меньше 60: {text}",
    "angle.seconds": "секунд должно быть меньше 60: {text}",
    "angle.not_angle": "{text} — не угол",
    "angle.not_angle_hint": "{text} — не угол (градусы, 123°45'06.7\" или гоны)",
    "angle.not_finite": "{text} — не конечный угол",
    "angle.empty": "угол не заполнен",
    "angle.unit": "единица — одна из {units}, а не {unit!r}",

    # --- solve path: cells, settings, field book, solver, interior, plates (section A) ---

    # cells (core/book/fieldbook.py parse_number, parse_use, parse_cell)
    "cell.not_number": "{text} — не число",
    "cell.not_finite": "{text} — не конечное число",
    "cell.blank_number": "не заполнено",
    "cell.not_yes_no": "{text} — не «да» и не «нет»",
    "cell.no_name": "у точки нет названия",
    "cell.control": "в названии точки {text} есть управляющий символ или перевод строки",
    "cell.zenith": "зенитное расстояние {text} вне пределов 0° … 180°",
    "cell.vertical": "вертикальный угол {text} вне пределов −90° … +90°",
    "cell.empty": "{column}: не заполнено",
    # settings (core/book/fieldbook.py Settings.validate)
    "settings.model": "модель — одна из {choices}, а не {value!r}",
    "settings.frame": "система отсчёта — одна из {choices}, а не {value!r}",
    "settings.angle_unit": "единица углов — одна из {choices}, а не {value!r}",
    "settings.vertical": "вертикальный угол — один из {choices}, а не {value!r}",
    "settings.sigma_xz": "СКО координат на снимке должна быть от {lo:g} до {hi:g} мкм, "
                         "а не {value!r}",
    "settings.sigma_dir": "СКО направлений должна быть от {lo:g} до {hi:g}″, а не {value!r}",
    "settings.base_azimuth": "дирекционный угол базиса — угол от 0 до 360°, а не {value!r}",
    "settings.weighted": "«с весами» — да или нет (true или false), а не {value!r}",
    "settings.direction": "{text!r} — не дирекционный угол (0 … 360°)",
    # the field book (core/book/fieldbook.py)
    "book.no_station": "в полевом журнале нет станции с точками",
    "book.focal_positive": "фокусное расстояние должно быть положительным числом миллиметров",
    "book.focal_max": "фокусное расстояние {f:g} мм больше {most:g} мм",
    "book.plate_named": "пластинки {plate}",
    "book.plate_any": "любой пластинки (3·f)",
    "book.off_plate": "{axis} = {value} мм за пределами {plate} (|{axis}| ≤ {limit:g} мм): "
                      "запятая не на месте?",
    "book.repeated_line": "точка {point!r} уже есть в строке {line}",
    "book.repeated_row": "точка {point!r} уже есть в строке таблицы {row}",
    # the solver (core/photo/adjust.py, core/solve/solver.py, core/photo/predict.py)
    "solve.converged": ("сошлось за {n} итерацию", "сошлось за {n} итерации",
                        "сошлось за {n} итераций"),
    "solve.not_converged": ("не сошлось за {n} итерацию", "не сошлось за {n} итерации",
                            "не сошлось за {n} итераций"),
    "solve.diverged": "итерации расходятся",
    "solve.too_few": "для модели «{model}» нужно не меньше {need} используемых точек, "
                     "на снимке {used}",
    "solve.behind": "точка {point!r} оказалась позади камеры {station} (Y* ≤ 0): проверьте "
                    "её λ, β и x, z",
    "solve.singular_cond": "нормальная матрица вырождена (обусловленность {cond:.3g}): "
                           "корректурные направления почти совпадают",
    "solve.singular": "нормальная матрица вырождена: корректурные направления почти совпадают",
    "solve.not_finite": "точка {point!r}: {column} — не конечное число",
    "solve.settings": "настройки: {error}",
    "solve.observations": "наблюдения: ключ {key!r} — 'L' или 'R' с Observations",
    "solve.image_model": "для одного снимка модель — 'general' или 'convergent', а не {model!r}",
    "solve.length": "в {name} значений {count}, в lam — {n}",
    "solve.focal": "f — фокусное расстояние, положительное число миллиметров, а не {f!r}",
    "solve.cov_shape": "cov_theta должна быть 3×3 (α, ω, κ), а не {shape}",
    "solve.no_solution": "у снимка {station} нет решения, предвычислять не из чего",
    # interior orientation (core/photo/interior.py)
    "interior.failed": "внутреннее ориентирование «{model}» не получилось: {reason}",
    "interior.repeated_mark": "координатная метка {name!r} измерена дважды",
    "interior.mark_not_finite": "координатная метка {name!r}: координата — не конечное число",
    "interior.model": "внутреннее ориентирование — одно из {choices}, а не {model!r}",
    "interior.pitch_value": "шаг пикселя должен быть положительным числом миллиметров, "
                            "а не {pitch!r}",
    "interior.pitch_needs": "для внутреннего ориентирования по шагу пикселя нужны шаг "
                            "(pixel_mm) и главная точка (principal_px)",
    "interior.principal": "главная точка — не пара конечных чисел",
    "interior.too_few": "для внутреннего ориентирования «{model}» нужно не меньше {need} "
                        "измеренных координатных меток, измерено {count}",
    "interior.on_a_line": "координатные метки лежат почти на одной прямой и не определяют "
                          "преобразование",
    "interior.undetermined": "координатные метки не определяют преобразование (лежат на одной "
                             "прямой или совпадают)",
    "interior.undetermined_projective": "координатные метки не определяют проективное "
                                        "преобразование (три из них на одной прямой или "
                                        "совпадают)",
    "interior.singular_projective": "проективное преобразование вырождено на метках",
    "interior.not_converged": ("не сошлось за {n} итерацию", "не сошлось за {n} итерации",
                               "не сошлось за {n} итераций"),
    "interior.fitted": "{model}: меток {marks}, степеней свободы {dof} (уравнено)",
    "interior.given": "шаг пикселя {pitch:g} мм, проверено меток: {marks} (задано)",
    # plates (core/book/plate.py, core/book/plate_rows.py)
    "plate.interior_model": "внутреннее ориентирование — одно из {choices}",
    "plate.pitch": "шаг пикселя должен быть положительным числом миллиметров",
    "plate.principal": "главная точка — два числа: U0 V0 (пикселы)",
    "plate.fiducial": "координатная метка записывается как ИМЯ X_MM Z_MM U_PX V_PX (или ИМЯ "
                      "X_MM Z_MM, пока не измерена)",
    "plate.header": "заголовок {key!r}: недопустимое значение {value!r}",
    "plate.header_why": "заголовок {key!r}: недопустимое значение {value!r}: {reason}",
    "plate.header_line": "строка {line}, заголовок {key!r}: недопустимое значение {value!r}",
    "plate.header_line_why": "строка {line}, заголовок {key!r}: недопустимое значение "
                             "{value!r}: {reason}",
    "plate.both": "укажите x, z или u, v, но не обе пары",
    "plate.needs_interior": "для u, v нужно внутреннее ориентирование снимка {station} "
                            "(interior_{station} и координатные метки или шаг пикселя)",
    # terms of the solve path: column names and interior orientation models
    "term.column.point": "название точки",
    "term.column.lam": "λ",
    "term.column.beta": "β",
    "term.column.x": "x",
    "term.column.z": "z",
    "term.column.use": "отметка «Исп.»",
    "term.column.u": "u",
    "term.column.v": "v",
    "term.interior.pitch": "по шагу пикселя",
    "term.interior.similarity": "подобие",
    "term.interior.affine": "аффинное",
    "term.interior.projective": "проективное",
    # --- end of section A ---

    # --- terms: values named per language (core.base.messages.term) ---
    "term.model.general": "общий случай",
    "term.model.convergent": "конвергентный",
    "term.model.uniform": "равномерно отклонённый",
}
