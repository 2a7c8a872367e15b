"""Русский: reading and writing files, stations, object points, GSI, scans (the same codes and
arguments as en/files.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # --- files, stations, object points, GSI (section B) ---
    # чтение файла (core/base/limits.py, core/run/io.py, core/run/io_values.py)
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
    "read.unknown_key": "ключ заголовка {key!r} неизвестен: пропущен",
    "read.unknown_key_like": "ключ заголовка {key!r} неизвестен: пропущен (может быть, {like!r}?)",
    "read.unknown_column": "столбец {column!r} программа не читает: пропущен",
    "read.unknown_column_like": ("столбец {column!r} программа не читает: пропущен "
                                 "(может быть, {like!r}?)"),
    "read.key_twice": "строка {line}: {key} задан дважды (ещё в строке {first})",
    "read.no_table": "в файле нет таблицы",
    "read.not_csv": "не таблица CSV: {reason}",
    "read.unclosed": "строка {line}: не закрыта кавычка ячейки",
    "read.row_width": "в строке {line} ячеек {n}, в заголовке {width} "
                      "(десятичная запятая в файле с разделителем ','?)",
    "read.focal": "фокусное расстояние должно быть положительным числом миллиметров, "
                  "не больше {limit:g}",
    # пределы, которые файл не может превысить (core/base/limits.py, core/run/io.py)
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
    # файл проекта (core/run/project_file.py)
    "project.not_json": "не файл проекта: {reason} в строке {line}",
    "project.too_deep": "не файл проекта: слишком глубокая вложенность",
    "project.not_json_value": "не файл проекта: {reason}",
    "project.format": "не файл проекта (формат не {format!r})",
    "project.version": "версия проекта {version!r} этой программе не известна "
                       "(она читает версию {known})",
    "project.invalid": "файл проекта повреждён: {part}: {reason}",
    "project.broken": "файл проекта повреждён: недопустимое значение {part}",
    # запись файла (core/base/atomic.py, core/run/objects_io.py)
    "write.failed": "{path}: не удаётся записать ({reason}); прежний файл не тронут",
    "write.too_big": "файл больше, чем этому процессу разрешено записать (предел размера файла)",
    "write.no_space": "на устройстве не осталось места",
    "write.not_regular": "не обычный файл",
    "write.folder_sync": "не удалось синхронизировать папку: {reason}",
    "write.catalogue_suffix": "{path}: каталог записывается в .csv или .dxf",
    # станции и опорные точки по координатам (core/book/stations.py)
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
    # точки объекта (core/solve/objects.py)
    "objects.no_stations": "у {n} точек есть координаты E, N, H (первая — {first!r}), но "
                           "станции не заданы: укажите station_L и station_R (E N H) или "
                           "base_length и base_azimuth",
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
    # Leica GSI (core/book/gsi.py, core/gsi_write.py)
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
    # где проблема (core/base/errors.py Problem, FieldBookError; core/book/gsi.py GsiProblem)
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

    # --- the GSI import dialog (app/gui/book/gsi_import.py): the file's problems in its words ---
    "gsi.dialog.bad_word": ("«{word}» — не слово {format} (индекс слова, 4 знака информации, знак, "
        "данные)"),
    "gsi.dialog.twice": "«{word}»: индекс слова дважды в одном блоке",
    "gsi.dialog.no_point": "в блоке нет номера точки (WI 11)",
    "gsi.dialog.no_hz": "в блоке нет отсчёта по горизонтальному кругу Hz (WI 21)",
    "gsi.dialog.no_v": "в блоке нет отсчёта по вертикальному кругу V (WI 22)",
    "gsi.dialog.unit": ("«{word}»: неизвестный код единиц угла (2 — гоны, 3 — градусы, 4 — "
        "градусы, минуты, секунды, 5 — тысячные)"),
    "gsi.dialog.mixed_units": ("«{word}»: единицы углов не те, что в строке {first} (в файле "
        "должны быть одни единицы)"),
    "gsi.dialog.mixed_format": "в одном файле смешаны блоки GSI-8 и GSI-16",
    "gsi.dialog.bad_angle": "«{word}» — не угол",
    "gsi.dialog.range": "«{word}» — не отсчёт по кругу 0…360° (нужны зенитные расстояния)",
    "gsi.dialog.vertical": "«{word}»: V направлен в зенит или надир",
    "gsi.dialog.empty": "файл пуст (нет блоков GSI)",
    "gsi.dialog.no_sightings": "в файле нет наведений (блоков с WI 21 и 22)",
    "gsi.dialog.no_ref": "нет наведения на начальную точку {ref}",
    "gsi.dialog.line": "строка {line}: {text}",

    # --- scans (app/scan) ---
    "scan.memory": "{path}: не хватает памяти, чтобы открыть скан",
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
}
