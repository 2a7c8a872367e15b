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

    # cells (core/fieldbook.py parse_number, parse_use, parse_cell)
    "cell.not_number": "{text} — не число",
    "cell.not_finite": "{text} — не конечное число",
    "cell.blank_number": "не заполнено",
    "cell.not_yes_no": "{text} — не «да» и не «нет»",
    "cell.no_name": "у точки нет названия",
    "cell.control": "в названии точки {text} есть управляющий символ или перевод строки",
    "cell.zenith": "зенитное расстояние {text} вне пределов 0° … 180°",
    "cell.vertical": "вертикальный угол {text} вне пределов −90° … +90°",
    "cell.empty": "{column}: не заполнено",
    # settings (core/fieldbook.py Settings.validate)
    "settings.model": "модель — одна из {choices}, а не {value!r}",
    "settings.frame": "система отсчёта — одна из {choices}, а не {value!r}",
    "settings.angle_unit": "единица углов — одна из {choices}, а не {value!r}",
    "settings.vertical": "вертикальный угол — один из {choices}, а не {value!r}",
    "settings.sigma_xz": "СКО координат на снимке должна быть от 0,01 до 10000 мкм, "
                         "а не {value!r}",
    "settings.sigma_dir": "СКО направлений должна быть от 0 до 3600″, а не {value!r}",
    "settings.base_azimuth": "дирекционный угол базиса — угол от 0 до 360°, а не {value!r}",
    "settings.weighted": "«с весами» — да или нет (true или false), а не {value!r}",
    "settings.direction": "{text!r} — не дирекционный угол (0 … 360°)",
    # the field book (core/fieldbook.py)
    "book.no_station": "в полевом журнале нет станции с точками",
    "book.focal_positive": "фокусное расстояние должно быть положительным числом миллиметров",
    "book.focal_max": "фокусное расстояние {f:g} мм больше {most:g} мм",
    "book.plate_named": "пластинки {plate}",
    "book.plate_any": "любой пластинки (3·f)",
    "book.off_plate": "{axis} = {value} мм за пределами {plate} (|{axis}| ≤ {limit:g} мм): "
                      "запятая не на месте?",
    "book.repeated_line": "точка {point!r} уже есть в строке {line}",
    "book.repeated_row": "точка {point!r} уже есть в строке таблицы {row}",
    # the solver (core/adjust.py, core/solver.py, core/predict.py)
    "solve.converged": "сошлось, итераций: {n}",
    "solve.not_converged": "не сошлось за {n} итераций",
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
    # interior orientation (core/interior.py)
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
    "interior.not_converged": "не сошлось за {n} итераций",
    "interior.fitted": "{model}: меток {marks}, степеней свободы {dof} (уравнено)",
    "interior.given": "шаг пикселя {pitch:g} мм, проверено меток: {marks} (задано)",
    # plates (core/plate.py, core/plate_rows.py)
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

    # --- files, stations, object points, GSI (section B) ---
    # чтение файла (core/limits.py, core/io.py, core/io_values.py)
    "read.no_file": "файла нет",
    "read.cannot": "не удаётся прочитать: {reason}",
    "read.not_utf8": "не удаётся прочитать: текст не в кодировке UTF-8 ({reason} в байте {start})",
    "read.folder": "это папка, а не файл",
    "read.not_regular": "не обычный файл (устройство или канал?): отклонено",
    "read.not_zip": "не книга XLSX (не zip-архив)",
    "read.not_xlsx": "не книга XLSX ({kind})",
    "read.no_sheet": "в книге нет листа с таблицей",
    "read.empty_sheet": "лист с таблицей пуст",
    "read.suffix": "неизвестный вид файла {suffix!r} (нужен .csv, .xlsx или {project})",
    "read.columns_twice": "столбцы {first!r} и {second!r} — оба {what}: оставьте один",
    "read.the_point_name": "название точки",
    "read.field_of_station": "{field} станции {station}",
    "read.no_point_column": "нет столбца 'point' (столбцы: {columns})",
    "read.station_columns": "у станции {station} нет столбца {columns}",
    "read.use_column": "столбец use_{station}: {reason}",
    "read.no_stations": "нет столбцов станций (lambda_L, beta_L, x_L, z_L или те же с _R)",
    "read.header_invalid": "строка заголовка {key!r}: {value}: {reason}",
    "read.header_value": "строка заголовка {key!r}: недопустимое значение {value}",
    "read.key_twice": "строка {line}: {key} задан дважды (ещё в строке {first})",
    "read.no_table": "в файле нет таблицы",
    "read.not_csv": "не таблица CSV: {reason}",
    "read.unclosed": "строка {line}: не закрыта кавычка ячейки",
    "read.row_width": "в строке {line} ячеек {n}, в заголовке {width} "
                      "(десятичная запятая в файле с разделителем ','?)",
    "read.focal": "фокусное расстояние должно быть положительным числом миллиметров, "
                  "не больше {limit:g}",
    # пределы, которые файл не может превысить (core/limits.py, core/io.py)
    "limit.mib": "{n:.0f} МиБ",
    "limit.bytes": "{n} байт",
    "limit.file_size": "размер файла {size} — больше допустимых для полевого журнала {limit}",
    "limit.file_more": "файл больше допустимых для полевого журнала {limit}",
    "limit.workbook": "книга распаковывается в {size} — больше допустимых для полевого журнала "
                      "{limit}",
    "limit.rows": "в таблице больше {limit} строк — больше, чем допустимо для полевого журнала",
    "limit.sheet_rows": "на листе {sheet!r} больше {limit} строк — больше, чем допустимо для "
                        "полевого журнала",
    "limit.columns": "в таблице {n} столбцов — больше допустимых для полевого журнала {limit}",
    # файл проекта (core/project_file.py)
    "project.not_json": "не файл проекта: {reason} в строке {line}",
    "project.too_deep": "не файл проекта: слишком глубокая вложенность",
    "project.not_json_value": "не файл проекта: {reason}",
    "project.format": "не файл проекта (формат не {format!r})",
    "project.version": "версия проекта {version!r} этой программе не известна "
                       "(она читает версию {known})",
    "project.invalid": "файл проекта повреждён: {part}: {reason}",
    "project.broken": "файл проекта повреждён: недопустимое значение {part}",
    # запись файла (core/atomic.py, core/objects_io.py)
    "write.failed": "{path}: не удаётся записать ({reason}); прежний файл не тронут",
    "write.too_big": "файл больше, чем этому процессу разрешено записать (предел размера файла)",
    "write.no_space": "на устройстве не осталось места",
    "write.not_regular": "не обычный файл",
    "write.folder_sync": "не удалось синхронизировать папку: {reason}",
    "write.catalogue_suffix": "{path}: каталог записывается в .csv или .dxf",
    # станции и опорные точки по координатам (core/stations.py)
    "stations.not_number": "{text} — не число",
    "stations.not_finite": "{text} — не конечное число",
    "stations.curvature": "curvature — on или off, а не {text}",
    "stations.refraction": "коэффициент рефракции {text} вне пределов −1 … 1 "
                           "(обычно 0.13)",
    "stations.no_h": "для станции {station} даны E N без H: напишите {key}: E N H (м)",
    "stations.three": "для станции {station} нужны три числа E N H (м), а не {text}",
    "stations.r_twice": "станция R задана дважды: ключом station_R и ключом base_length "
                        "(оставьте один)",
    "stations.base_positive": "длина базиса должна быть положительной, а не {text}",
    "stations.needs_azimuth": "для base_length нужен base_azimuth (дирекционный угол базиса "
                              "от L на R)",
    "stations.dh_needs_length": "для base_dh нужен base_length (и base_azimuth)",
    "stations.missing": "станция {other} не задана (станция {station} задана): укажите "
                        "station_{other}: E N H или base_length и base_azimuth",
    "stations.same_spot": "станции L и R стоят в одной точке: у базиса нет длины",
    "objects.no_name": "у точки нет названия",
    "objects.coordinates_twice": "координаты точки {point!r} даны дважды",
    "objects.coordinate_empty": "{column} не заполнено: опорной точке по координатам нужны E, N "
                                "и H (м), у этой есть только {given}",
    # точки объекта (core/objects.py)
    "objects.no_stations": "у {n} точек есть координаты E, N, H (первая — {first!r}), но "
                           "станции не заданы: укажите station_L и station_R (E N H) или "
                           "base_length и base_azimuth",
    "objects.one_image": "у точки {point!r} нет λ, β, и она есть только на снимке {station}: "
                         "она не опорная и не может быть засечена",
    "objects.new_needs_stations": "у точки {point!r} нет λ, β: новая точка засекается только "
                                  "при заданных станциях (station_L и station_R или "
                                  "base_length)",
    "objects.not_oriented": "снимок {station} не ориентирован: точек объекта нет",
    "objects.parallel": "точка {point!r}: лучи почти параллельны (угол засечки "
                        "{gamma:.2f}° < {limit}°): координат нет",
    "objects.behind": "точка {point!r}: лучи пересекаются позади камеры: проверьте её x, z "
                      "на обоих снимках",
    "objects.not_determined": "точка {point!r}: засечка не определена",
    "objects.not_converged": "точка {point!r}: засечка не сошлась",
    # Leica GSI (core/gsi.py, core/gsi_write.py)
    "gsi.empty": "файл пуст (нет блоков GSI)",
    "gsi.mixed_format": "блок {which} в файле {format} (строка {first} — {format})",
    "gsi.bad_word": "не слово {format} (WI, 4 знака информации, знак и {data} знаков "
                    "данных)",
    "gsi.twice": "индекс слова {wi} дважды в одном блоке",
    "gsi.no_point": "в блоке нет номера точки (WI 11)",
    "gsi.no_hz": "в блоке нет отсчёта по горизонтальному кругу Hz (WI 21)",
    "gsi.no_v": "в блоке нет отсчёта по вертикальному кругу V (WI 22)",
    "gsi.unit": "неизвестная цифра единицы угла {digit!r} в позиции 6 (2 гоны, 3 десятичные "
                "градусы, 4 градусы-минуты-секунды, 5 тысячные)",
    "gsi.mixed_units": "углы в единицах «{unit}», а в строке {first} — «{first_unit}»: в файле "
                       "должна быть одна единица",
    "gsi.unit_name.gon": "гоны",
    "gsi.unit_name.deg": "десятичные градусы",
    "gsi.unit_name.dms": "градусы-минуты-секунды",
    "gsi.unit_name.mil": "тысячные",
    "gsi.bad_angle": "не угол: {reason}",
    "gsi.not_digits": "данные — не цифры",
    "gsi.dms_60": "минут и секунд должно быть меньше 60",
    "gsi.range": "не отсчёт по кругу 0 … 360°",
    "gsi.range_v": "не отсчёт по кругу 0 … 360° (V настроен на углы наклона? нужны зенитные "
                   "расстояния)",
    "gsi.vertical": "V направлен в зенит или надир",
    "gsi.no_sightings": "в файле нет наведений (блоков с WI 21 и 22)",
    "gsi.no_ref": "нет наведения на начальную точку {ref!r} (точки файла: {points}); "
                  "укажите её ключом --ref",
    "gsi.no_points": "нет",
    "gsi.station": "станция — L или R, а не {station!r}",
    "gsi.ref_azimuth": "дирекционный угол начального направления должен быть конечным",
    "gsi.name_long": "название точки {name!r} длиннее {width} знаков",
    # где проблема (core/errors.py Problem, FieldBookError; core/gsi.py GsiProblem)
    "problem.line": "строка {line}",
    "problem.station": "станция {station}",
    "problem.row": "строка {row}",
    "problem.point": "точка {point!r}",
    "problem.column": "столбец {column!r}",
    "problem.word": "слово {word!r}",
    "problem.at": "{where}: {message}",
    "problem.more": "{text} (и ещё {n})",
    "problem.source": "{source}: {text}",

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
    "plot.image.L": "левый снимок",
    "plot.image.R": "правый снимок",
    "plot.plate_x": "x, мм",
    "plot.plate_z": "z, мм",
    "plot.per_point": "Поправки v_x, v_z по точкам, {image}",
    "plot.resid_um": "поправка, мкм",
    "plot.point": "точка",
    "plot.band": "±3σ₀",
    "plot.v_x": "v_x",
    "plot.v_z": "v_z",
    "plot.angles": "Элементы внешнего ориентирования α, ω, κ с ±σ и ±3σ",
    "plot.deviation": "отклонение от оценки, ″",
    "plot.fixed": "фиксирован моделью",
    "plot.parallax": "Поправки продольного параллакса v_p = p° − p",
    "plot.v_p_um": "v_p, мкм",
    "plot.no_parallax": "нет точек на обоих снимках",
    "plot.no_images": "нет снимков",
    "plot.kind.used": "используется",
    "plot.kind.excluded": "исключена",
    "plot.kind.outlier": "грубая ошибка",
    "plot.um": "мкм",
    "plot.deviation_cc": "отклонение от оценки, cc",
    "plot.vectors_title": "Векторы поправок на пластинках (в увеличенном масштабе)",
    "plot.sample": "выборка: {shown} из {total} точек",
    "plot.alpha_base": "α от нормали к базису",
    "plan.title": "План: станции, лучи на опорные точки, точки объекта",
    "plan.ellipses": "эллипсы ошибок 1σ ×{factor}",
    "plan.E": "E, м",
    "plan.N": "N, м",
    "plan.kind.control": "опорная точка",
    "plan.kind.new": "новая точка",
    "plan.base": "базис",
    "plan.ray": "луч (λ)",
    "plan.none": "нет станций: задайте station_L и station_R или base_length и base_azimuth",
    "plan.nothing": "нет точек на обоих ориентированных снимках",

    # --- end of plots ---

    # --- report (app/report/*) ---
    "report.title": "Отчёт об ориентировании снимков",
    "report.project": "Объект",
    "report.operator": "Исполнитель",
    "report.date": "Дата",
    "report.camera": "Фототеодолит",
    "report.focal": "Фокусное расстояние {st}, мм",
    "report.model": "Модель",
    "report.frame": "Система координат",
    "report.base_azimuth": "Дирекционный угол базиса",
    "report.units": "Единицы",
    "report.version": "Программа",
    "report.generated": "Отчёт составлен",
    "report.units_text": "углы — {unit}; координаты на снимке — мм; поправки — мкм; σ углов — ″",
    "report.model.general": "общий случай (α, ω, κ)",
    "report.model.convergent": "конвергентный случай (α; ω = κ = 0)",
    "report.model.uniform": "равномерно отклонённый случай (одно α; ω = κ = 0)",
    "report.frame.azimuth": "дирекционная (λ, α от севера)",
    "report.frame.base": "базисная (λ, α от нормали к базису)",
    "report.unit.deg": "десятичные градусы",
    "report.unit.dms": "градусы, минуты, секунды",
    "report.unit.gon": "гоны",
    "report.image.L": "Левый снимок (L)",
    "report.image.R": "Правый снимок (R)",
    "report.orientation": "Элементы внешнего ориентирования",
    "report.angle": "Элемент",
    "report.value_dms": "Значение (° ′ ″)",
    "report.value_unit": "Значение ({unit})",
    "report.sigma": "σ, ″",
    "report.fixed": "фиксирован (модель)",
    "report.angle.alpha": "α",
    "report.angle.omega": "ω",
    "report.angle.kappa": "κ",
    "report.status": "Состояние",
    "report.converged": "сошлось",
    "report.not_converged": "не сошлось",
    "report.iterations": "Итераций",
    "report.sigma0": "σ₀ (число степеней свободы)",
    "report.sigma_apriori": "априорная σ",
    "report.chi2": "Глобальный тест χ² (5 %)",
    "report.chi2_text": "T = {t:.2f} в [{lo:.2f}, {hi:.2f}]: {verdict}",
    "report.chi2_none": "невозможен (нет избыточных измерений)",
    "report.verdict.accepted": "принят",
    "report.verdict.sigma0_too_small": "σ₀ слишком мала",
    "report.verdict.sigma0_too_large": "σ₀ слишком велика",
    "report.cond": "Число обусловленности нормальной матрицы",
    "report.corr": "Корреляционная матрица",
    "report.outliers": "Грубые ошибки (|w| > 3,29)",
    "report.none": "нет",
    "report.points": "Точки, {image}",
    "report.parallax": "Продольный параллакс",
    "report.c_point": "Точка",
    "report.c_lam": "λ",
    "report.c_beta": "β",
    "report.c_x": "x, мм",
    "report.c_z": "z, мм",
    "report.c_x0": "x°, мм",
    "report.c_z0": "z°, мм",
    "report.c_vx": "v_x, мкм",
    "report.c_vz": "v_z, мкм",
    "report.c_wx": "w_x",
    "report.c_wz": "w_z",
    "report.c_outlier": "Грубая",
    "report.c_used": "Исп.",
    "report.c_p": "p, мм",
    "report.c_p0": "p°, мм",
    "report.c_vp": "v_p, мкм",
    "report.yes": "да",
    "report.no": "нет",
    "report.failed": "Решения нет: {message}",
    "report.figures": "Графики",
    "report.fig_vectors": "Векторы поправок на кадрах снимков",
    "report.fig_residuals": "Поправки v_x, v_z по точкам",
    "report.fig_angles": "Углы с σ",
    "report.fig_parallax": "Поправки продольного параллакса",
    "report.skipped": "Строки, не вошедшие в решение",
    "report.method": "Методика",
    "report.page": "Страница {i} из {n}",
    "report.sheet_summary": "Сводка",
    "report.sheet_points": "Точки {st}",
    "report.sheet_parallax": "Параллакс",
    "report.sheet_corr": "Корреляции",
    "report.sheet_skipped": "Исключённые строки",
    "report.c_station": "Снимок",
    "report.c_item": "Параметр",
    "report.c_value": "Значение",
    "report.c_column": "Столбец",
    "report.c_row": "Строка",
    "report.c_message": "Сообщение",
    "report.um": "мкм",
    "report.io_title": "Внутреннее ориентирование, {image}: поправки на координатных метках",
    "report.io_model": "Внутреннее ориентирование",
    "report.interior.pitch": "известный шаг пикселя",
    "report.interior.similarity": "подобие (4 параметра)",
    "report.interior.affine": "аффинное (6 параметров)",
    "report.interior.projective": "проективное (8 параметров)",
    "report.io_sigma0": "σ₀ на метках (число степеней свободы)",
    "report.io_marks": "Измерено координатных меток",
    "report.io_scale": "Изменение масштаба по x, z, млн⁻¹",
    "report.io_nonorth": "Неортогональность осей",
    "report.io_mark": "Метка",
    "report.predicted": "Предвычисленные положения неизмеренных точек, {image}",
    "report.c_sx0": "σx°, мкм",
    "report.c_sz0": "σz°, мкм",
    "report.c_u0": "u°, пикс.",
    "report.c_v0": "v°, пикс.",
    "report.c_ell": "эллипс 1σ a, пикс.",
    "report.c_ell_b": "b, пикс.",
    "report.c_ell_angle": "угол, °",
    "report.sheet_io": "Метки {st}",
    "report.sheet_predicted": "Предвычисленные {st}",
    "report.method.what": (
        "Для каждого снимка угловые элементы внешнего ориентирования α (дирекционный угол "
        "оптической оси), ω (её наклон) и κ (поворот снимка) определяются по измеренным "
        "корректурным направлениям λ, β и координатам x, z изображений тех же точек на снимке "
        "итерационным методом наименьших квадратов, [vv] = min (Е. И. Смирнов, 1987). Координаты "
        "точек объекта не нужны."
    ),
    "report.method.formulas": (
        "N_i = a_i sin λ + b_i cos λ + c_i tg β,   x° = f N₁ / N₂,   z° = f N₃ / N₂\n"
        "M = R_y(κ) · R_x(ω) · R_z(α);   v_x = x° − x,   v_z = z° − z (вычисл. минус измер.)\n"
        "∂x/∂ω = x (c₂ cos(λ − α) − cos ω tg β) / N₂ − f sin κ\n"
        "∂z/∂ω = z (c₂ cos(λ − α) − cos ω tg β) / N₂ − f cos κ,   ∂x/∂κ = z,   ∂z/∂κ = −x\n"
        "конвергентный случай: x° = f tg(λ − α),  z° = f tg β sec(λ − α),  ∂z/∂α = −x z / f\n"
        "p° = x°_L − x°_R,   v_p = p° − p"
    ),
    "report.method.start": (
        "Приближённые значения не нужны (начальный поворот — замкнутое решение по направлениям на "
        "объект и лучам снимка); итерации Гаусса–Ньютона продолжаются, пока все поправки не станут "
        "меньше 1e-10 рад. σ₀ = √([vv] / r), r = 2n − u; σ угла = σ₀ √Q_ii; нормированные поправки "
        "w = v / (σ √q_vv), грубая ошибка при |w| > 3,29 (α₀ = 0,001); глобальный тест χ² "
        "сравнивает σ₀ с априорной σ."
    ),
    "report.method.misprints": (
        "Опечатки статьи, исправленные здесь: в (3) ∂x/∂ω, ∂z/∂ω оканчиваются на − f sin κ, − f "
        "cos κ (напечатано sin α, cos α), у ∂z/∂α пропущен знак «=»; в (4) знаменатели sin α sin λ "
        "+ cos α cos λ = cos(λ − α) (напечатано с −); в (5) ∂z/∂α = − x z / f (напечатано +); в "
        "(6) dα = f (z° − z) / (x z) (напечатано z − z°)."
    ),
    "report.objects.heading": "Точки объекта",
    "report.objects.station": "Станция {st}: E, N, H",
    "report.objects.base": "Длина базиса, м",
    "report.objects.base_az": "Дирекционный угол базиса L → R",
    "report.objects.curvature": "Кривизна Земли и рефракция",
    "report.objects.curv_on": "учитываются, k = {k:g}",
    "report.objects.curv_off": "не учитываются (местная система)",
    "report.objects.sigma_note": (
        "σ с учётом ковариаций ориентирования (полная) и только от ошибок координат снимков "
        "(снимки); эллипс: средний эллипс ошибок в плане, дирекционный угол большой полуоси; γ: "
        "угол засечки."
    ),
    "report.objects.catalogue": "Каталог координат",
    "report.objects.sheet_catalogue": "Каталог",
    "report.objects.precision": "Точность: σ только от координат снимков, эллипс ошибок в плане",
    "report.objects.sheet_precision": "Точность",
    "report.objects.theodolite": "Контроль по теодолиту: прямая засечка по λ_L, λ_R, H по β",
    "report.objects.sheet_theodolite": "Контроль по теодолиту",
    "report.objects.plan": "План",
    "report.objects.c_point": "Точка",
    "report.objects.c_kind": "Тип",
    "report.objects.kind.control": "опорная",
    "report.objects.kind.new": "новая",
    "report.objects.c_E": "E, м",
    "report.objects.c_N": "N, м",
    "report.objects.c_H": "H, м",
    "report.objects.c_sE": "σE, м",
    "report.objects.c_sN": "σN, м",
    "report.objects.c_sH": "σH, м",
    "report.objects.c_siE": "σE снимки, м",
    "report.objects.c_siN": "σN снимки, м",
    "report.objects.c_siH": "σH снимки, м",
    "report.objects.c_a": "a, м",
    "report.objects.c_b": "b, м",
    "report.objects.c_az": "д. у. a, °",
    "report.objects.c_gamma": "γ, °",
    "report.objects.c_note": "Примечание",
    "report.objects.c_d": "расхождение, м",
    "report.objects.c_tE": "E теод., м",
    "report.objects.c_tN": "N теод., м",
    "report.objects.c_tH": "H теод., м",

}
