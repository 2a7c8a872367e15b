"""The core's messages in the interface language.

``core`` is pure and speaks English; its messages have fixed shapes (see core/angles.py,
core/fieldbook.py, core/adjust.py), so the window, the plots and the report translate them here by
shape. A message of no known shape is shown as it is — better English than nothing.
"""

from __future__ import annotations

import re

from core.messages import Msg, render

_MODELS_RU = {"general": "общий случай", "convergent": "конвергентный",
              "uniform": "равномерно отклонённый"}
_COLUMNS_RU = {"point": "название точки", "lam": "λ", "beta": "β", "x": "x", "z": "z",
               "use": "отметка «Исп.»", "λ": "λ", "β": "β", "u": "u", "v": "v"}
_INTERIOR_RU = {"pitch": "по шагу пикселя", "similarity": "подобие", "affine": "аффинное",
                "projective": "проективное"}

_RU = [
    (r"converged in (\d+) iterations", "сошлось, итераций: {0}"),
    (r"did not converge in (\d+) iterations", "не сошлось за {0} итераций"),
    (r"the iteration diverged", "итерации расходятся"),
    (r"the (\w+) model needs at least (\d+) used points, this image has (\d+)",
     "для модели «{m0}» нужно не меньше {1} используемых точек, на снимке {2}"),
    (r"point (.+) lies behind camera ([LR]) \(Y\* ≤ 0\): check its λ, β and x, z",
     "точка {0} оказалась позади камеры {1} (Y* ≤ 0): проверьте её λ, β и x, z"),
    (r"the normal matrix is singular \(condition (.+)\): the control directions are nearly all "
     r"the same", "нормальная матрица вырождена (обусловленность {0}): корректурные направления "
     "почти совпадают"),
    (r"the normal matrix is singular: the control directions are nearly all the same",
     "нормальная матрица вырождена: корректурные направления почти совпадают"),
    (r"point (.+): (.) is not a finite number", "точка {0}: {1} — не конечное число"),
    (r"(“.*”) is not a number", "{0} — не число"),
    (r"(“.*”) is not a finite number", "{0} — не конечное число"),
    (r"(“.*”) is not yes/no", "{0} — не «да» и не «нет»"),
    (r"minutes must be below 60 in (“.*”)", "минут должно быть меньше 60: {0}"),
    (r"seconds must be below 60 in (“.*”)", "секунд должно быть меньше 60: {0}"),
    (r"only the last part of (“.*”) may have decimals",
     "дробной может быть только последняя часть: {0}"),
    (r"(“.*”) is not a finite angle", "{0} — не конечный угол"),
    (r"(“.*”) is not an angle.*", "{0} — не угол (градусы, 123°45'06.7\" или гоны)"),
    (r"empty angle", "угол не заполнен"),
    (r"(\S+) is empty", "{c0}: не заполнено"),
    (r"the point has no name", "у точки нет названия"),
    (r"point (.+) is already in (?:row|line) (\d+)", "точка {0} уже есть в строке {1}"),
    (r"vertical angle (“.*”) is not between −90° and \+90°",
     "вертикальный угол {0} вне пределов −90° … +90°"),
    (r"zenith distance (“.*”) is not between 0° and 180°",
     "зенитное расстояние {0} вне пределов 0° … 180°"),
    (r"([xz]) = (.+) mm is off (?:the (.+) plate|any plate \(3·f\)) \(\|[xz]\| ≤ (.+) mm\): a "
     r"misplaced decimal point\?", "{0} = {1} мм за пределами пластинки (|{0}| ≤ {3} мм): "
     "запятая не на месте?"),
    (r"the focal length must be a positive number of mm",
     "фокусное расстояние должно быть положительным числом миллиметров"),
    (r"the focal length (.+) mm is more than (.+) mm",
     "фокусное расстояние {0} мм больше {1} мм"),
    (r"the point name (“.*”) has a control character or a line break",
     "в названии точки {0} есть управляющий символ или перевод строки"),
    # scanned plates (core/interior.py, core/fieldbook.py)
    (r"give x, z or u, v, not both", "укажите x, z или u, v, но не обе пары"),
    (r"u, v need the interior orientation of plate ([LR]) \(interior_[LR] and its marks or "
     r"pitch\)", "для u, v нужно внутреннее ориентирование снимка {0} (interior_{0} и "
     "координатные метки или шаг пикселя)"),
    (r"the (\w+) interior orientation needs at least (\d+) measured fiducial marks, there are "
     r"(\d+)", "для внутреннего ориентирования «{i0}» нужно не меньше {1} измеренных "
     "координатных меток, измерено {2}"),
    (r"fiducial mark (.+) is measured twice", "координатная метка {0} измерена дважды"),
    (r"fiducial mark (.+): a coordinate is not a finite number",
     "координатная метка {0}: координата — не конечное число"),
    (r"the pitch interior orientation needs the pixel pitch \(pixel_mm\) and the principal "
     r"point \(principal_px\)", "для внутреннего ориентирования по шагу пикселя нужны шаг "
     "(pixel_mm) и главная точка (principal_px)"),
    (r"the pixel pitch must be a positive number of mm, not (.+)",
     "шаг пикселя должен быть положительным числом миллиметров, а не {0}"),
    (r"the principal point is not a pair of finite numbers",
     "главная точка — не пара конечных чисел"),
    (r"interior orientation must be one of (.+), not (.+)",
     "внутреннее ориентирование — одно из {0}, а не {1}"),
    (r"the (\w+) interior orientation failed: (.+)",
     "внутреннее ориентирование «{i0}» не получилось: {inner}"),
    (r"the fiducial marks lie nearly on a line: they do not determine the map",
     "координатные метки лежат почти на одной прямой и не определяют преобразование"),
    (r"the fiducial marks do not determine the (?:projective )?map.*",
     "координатные метки не определяют преобразование (лежат на одной прямой или совпадают)"),
    (r"the projective map is singular at the marks",
     "проективное преобразование вырождено на метках"),
]
_COMPILED = {"ru": [(re.compile(f"^{p}$"), t) for p, t in _RU]}


def localize(text: str, lang: str = "en") -> str:
    """``text`` from the core in ``lang`` (unchanged for English or an unknown shape)."""
    if isinstance(text, Msg):  # a coded message: its catalogue, no guessing by shape
        return render(text, lang)
    if not text or lang not in _COMPILED:
        return text
    for pattern, template in _COMPILED[lang]:
        m = pattern.match(text)
        if m:
            groups = [g if g is not None else "" for g in m.groups()]
            extra = {"m0": _MODELS_RU.get(groups[0], groups[0]) if groups else "",
                     "c0": _COLUMNS_RU.get(groups[0], groups[0]) if groups else "",
                     "i0": _INTERIOR_RU.get(groups[0], groups[0]) if groups else "",
                     # a message that quotes another (the interior orientation's own)
                     "inner": localize(groups[-1], lang) if groups else ""}
            return template.format(*groups, **extra)
    return text
