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
