"""Русский: координатные метки, найденные на скане (core/photo/marks,
`phototheo fiducials`, §12)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    "marks.scale": "расположение меток при шаге {pitch:g} мм/пкс занимает {span_u:.0f} × "
                   "{span_v:.0f} пкс, а скан — {width} × {height} пкс ({ratio:.2f} от него): "
                   "шаг или скан не те, что указаны в журнале",
    "marks.search_px": "поиск на {value:g} пкс от центра скана: должно быть больше 0 и не "
                       "шире скана ({width} × {height} пкс)",
    "marks.no_layout": "нет калиброванных координатных меток (строки fiducial_S: ИМЯ X_ММ Z_ММ)",
    "marks.kind": "форма метки {kind!r} — не одна из {choices}",
    "marks.none_on_scan": "на скане нет меток (лучшее согласие меток {score:.2f})",
    "marks.other_shape": "здесь {shape}, а метки снимка имеют форму «{plate}»",
    "marks.edge": "обрезана краем скана (в точке {u:.0f}, {v:.0f} пкс)",
    "marks.outside": "вне скана (была бы в точке {u:.0f}, {v:.0f} пкс)",
    "marks.nothing": "ничего похожего на метки снимка около {u:.0f}, {v:.0f} пкс (корреляция "
                     "{score:.2f})",
    "marks.no_fit": "субпиксельное уточнение в точке {u:.1f}, {v:.1f} пкс не сошлось",
    "marks.faint": "слишком слабая или закрыта (симметрия {score:.2f}, контраст {signal:.1f} "
                   "шума, σ {sigma:.2f} пкс)",
    "marks.elsewhere": "уточнение ушло на {d:.1f} пкс от места, указанного другими метками",
    "marks.found": "найдена (совпадение {score:.3f})",
    "marks.disagree": "на {d:.1f} пкс от подобия, с которым согласно больше всего меток ({n}): "
                       "не метка этого снимка",
    "marks.rejected": "на {d:.2f} пкс от подбора по остальным ({chi:.1f}σ)",
    "marks.no_pitch": "нет шага пикселя для скана станции {station}: укажите "
                      "pixel_mm_{station} или скан с тегом разрешения",
    "marks.no_scan": "у станции {station} нет скана (scan_{station}: ПУТЬ)",
    "marks.no_station": "в полевом журнале нет станции со сканом и координатными метками",
    "marks.bad_hint": "fiducial_{what}_{station}: {value!r} — не {want}",
    "marks.output_format": "-o записывает прочитанный CSV-журнал; {suffix} — не он",
    "marks.line": "{book} {station}: {verdict}",
    "marks.all_found": "найдены все {n} меток, σ0 {sigma0} мкм ({model})",
    "marks.some_found": "найдено {found} из {n} меток, σ0 {sigma0} мкм ({model}); "
                        "проверьте: {missing}",
    "marks.none_found": "метки не найдены: {why}",
    "marks.too_few_fit": "мало для модели «{model}»",
    "marks.find_button": "Найти метки",
    "marks.find_tip": "Найти на скане все координатные метки снимка (без щелчка)",
    "marks.finding": "Поиск координатных меток снимка {station}…",
    "marks.undo": "найдены координатные метки снимка {station}",
    "marks.placed_all": "Все {n} координатных меток найдены и поставлены.",
    "marks.placed_some": "Найдено и поставлено {found} из {n} координатных меток; "
                         "остальные укажите щелчком: {missing}",
    "term.mark.cross": "крест",
    "term.mark.dot": "точка",
    "term.mark.ring": "кольцо",
    "term.mark.corner": "уголок",
}
