"""Русский: поверхность объекта по стереопаре (§15, core/surface/, app/cli_surface.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    "surface.no_stations": "для поверхности нужны обе станции: задайте station_L и station_R "
                           "(E N H) или base_length и base_azimuth",
    "surface.no_scan": "у снимка {station} нет скана (задайте scan_{station}): сопоставлять "
                       "нечего",
    "surface.not_oriented": "снимок {station} не ориентирован ({why}): без этого поверхности "
                            "нет",
    "surface.cell": "--cell {cell}: ячейка ЦМР — длина в метрах больше 0 и не более {most:g}",
    "surface.cell_too_large": "--cell {cell:g}: область, видимая на обоих снимках, всего "
                              "{width:.0f} × {height:.0f} м: задайте ячейку меньше",
    "surface.cell_too_small": "--cell {cell:g}: в ЦМР было бы {cells:,} ячеек (не более "
                              "{most:,}): задайте ячейку больше",
    "surface.no_overlap": "на снимках L и R почти нет общего ({share:.0%} левого снимка может "
                          "быть на правом): поверхности нет",
    "surface.featureless": "снимок {station} без текстуры (лишь {share:.1%} его текстурнее "
                           "шума {noise:.1f} уровня серого): сопоставлять нечего",
    "surface.too_few": "на обоих снимках сопоставлено лишь {n:,} точек ({share:.2%} общей "
                       "части): поверхности по столь малому нет",
    "surface.cancelled": "построение поверхности отменено",
    "surface.crs": "--crs {crs}: {why}",
    "surface.crs_geographic": "{crs} — географическая СК (градусы): поверхность в метрах E, N; "
                              "задайте проекционную СК",
    "surface.contours": "--contours требует --contours-out OUT.dxf, а --contours-out — "
                        "--contours ИНТЕРВАЛ",
    "surface.interval": "--contours {interval}: высота сечения — длина в метрах больше 0",
    "surface.cloud_suffix": "--cloud {path}: облако точек записывается как .ply или .las",
    "surface.dem_suffix": "-o {path}: ЦМР записывается как GeoTIFF (.tif или .tiff)",
    "surface.no_folder": "его папки не существует",
    "surface.dxf_suffix": "--contours-out {path}: горизонтали записываются как .dxf",
    "surface.summary": "{points:,} точек, {cells:,} ячеек по {cell:g} м, {coverage:.0%} "
                       "области, видимой на обоих снимках; медиана σ_H {sigma:.2f} м",
    "surface.local_frame": "Локальная система PhotoTheo: E, N, H в метрах станций",
    # the picture and the report's page (app/plots_surface.py, app/report/surface.py)
    "plot.surface.title": "Поверхность: отмывка и горизонтали, ячейки {cell:g} м",
    "plot.surface.e": "E (м)",
    "plot.surface.n": "N (м)",
    "plot.surface.area": "область, видимая на обоих снимках",
    "plot.surface.stations": "станции",
    "plot.surface.control": "опорные точки",
    "report.surface.heading": "Поверхность объекта",
    "report.surface.points": "Сопоставлено и засечено точек",
    "report.surface.cells": "Ячеек ЦМР с высотой",
    "report.surface.cell": "Ячейка (м)",
    "report.surface.coverage": "Доля области, видимой на обоих снимках",
    "report.surface.sigma_h": "Медиана σ_H ячейки (м)",
    "report.surface.sigma_d": "σ параллакса (пкс уровня сопоставления)",
    "report.surface.figure": "Отмывка, горизонтали, станции и опорные точки",
}
