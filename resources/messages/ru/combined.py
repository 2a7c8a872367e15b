"""Русский: совместное уравнивание обоих снимков (§14; core/solve/combined*.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    "settings.adjustment": "уравнивание — одно из {choices}, а не {value!r}",
    "settings.sigma_enh": "sigma_enh_m {value} вне {lo} … {hi} м (0 — координаты опорных точек "
                          "твёрдые)",
    "settings.variance_components": "variance_components — on или off, а не {value!r}",
    "combined.no_stations": "совместному уравниванию нужны обе станции: задайте station_L и "
                            "station_R (E N H) или base_length и base_azimuth",
    "combined.sigma_dir": "совместное уравнивание взвешивает направления по sigma_dir_arcsec: "
                          "она должна быть больше 0",
    "combined.not_oriented": "совместное уравнивание начинается с раздельного ориентирования "
                             "снимков: снимок {station}: {why}",
    "combined.no_image": "этого снимка в журнале нет",
    "combined.one_image": "точка {point!r} есть только на снимке {station} и не имеет "
                          "направлений: она не неизвестная совместного уравнивания",
    "combined.directions_only": "у точки {point!r} есть направления только со станции "
                                "{station} и нет координат на снимке: она не неизвестная "
                                "совместного уравнивания",
    "combined.nothing": "в совместном уравнивании нет ни одной точки",
    "combined.no_start": "точка {point!r}: её лучи с L и R не пересекаются перед обеими "
                         "станциями: проверьте её x, z или λ, β",
    "combined.converged": "совместное уравнивание сошлось, итераций: {n}",
    "combined.not_converged": "совместное уравнивание не сошлось за {n} итераций",
    "combined.diverged": "совместное уравнивание разошлось (поправка стала бесконечной)",
    "combined.behind": "точка {point!r} в совместном уравнивании оказалась позади камеры: "
                       "проверьте её x, z",
    "combined.singular_point": "точка {point!r}: её положение не определяется (лучи почти "
                               "параллельны или она видна вдоль одной линии)",
    "combined.singular": "нормальная матрица совместного уравнивания вырождена: наблюдения не "
                         "определяют углы снимков",
    "report.adjustment": "Уравнивание",
    "report.adjustment.separate": "раздельное (каждый снимок отдельно, метод статьи)",
    "report.adjustment.combined": "совместное (оба снимка, направления и координаты вместе)",
    "report.combined.heading": "Совместное уравнивание",
    "report.combined.sigma0": "σ0 (единицы веса) и число степеней свободы",
    "report.combined.group.image": "Координаты на снимках",
    "report.combined.group.direction": "Направления λ, β",
    "report.combined.group.coordinate": "Координаты опорных точек",
    "report.combined.group_text": "измерений {n}, избыточность {r:.1f}, коэффициент дисперсии {vf}",
    "report.combined.not_adjusted": "Не уравнена: {why}",
    "report.combined.directions": "Поправки направлений на станции {station}",
    "report.combined.sheet_directions": "Направления {st}",
    "report.combined.c_vl": "v_λ, ″",
    "report.combined.c_vb": "v_β, ″",
    "report.combined.c_wl": "w_λ",
    "report.combined.c_wb": "w_β",
    "gui.adjustment": "Уравнивание",
    "gui.adjustment.separate": "раздельное (каждый снимок отдельно)",
    "gui.adjustment.combined": "совместное (оба снимка вместе)",
    "gui.adjustment.tip": "Совместное: одно уравнивание x, z обоих снимков, направлений λ, β и "
                          "координат опорных точек; нужны обе станции",
    "gui.project.settings.adjustment": "уравнивание",
    "gui.sigma_enh": "σ опорных E, N, H",
    "gui.sigma_enh.tip": "Априорная σ координат опорных точек в совместном уравнивании; 0 — "
                         "координаты твёрдые",
    "gui.variance_components": "Компоненты дисперсии",
    "gui.variance_components.tip": "Совместное уравнивание: оценить σ каждой группы измерений "
                                   "(координаты на снимках, направления, координаты)",
    "gui.project.settings.sigma_enh_m": "σ координат опорных точек",
    "gui.project.settings.variance_components": "компоненты дисперсии",
}
