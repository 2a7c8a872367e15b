"""English: fiducial marks found on the scan (core/photo/marks, `phototheo fiducials`, §12)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # the plate (core/photo/marks/find.py)
    "marks.scale": "the marks' layout at {pitch:g} mm/px spans {span_u:.0f} × {span_v:.0f} px "
                   "but the scan is {width} × {height} px ({ratio:.2f} of it): the pitch or the "
                   "scan is not what the field book says",
    "marks.search_px": "a search {value:g} px off the scan's centre: it must be more than 0 "
                       "and no wider than the scan ({width} × {height} px)",
    "marks.no_layout": "no calibrated fiducial marks (fiducial_S: NAME X_MM Z_MM lines)",
    "marks.kind": "mark shape {kind!r} is not one of {choices}",
    "marks.none_on_scan": "no marks on the scan (the best agreement of the marks is {score:.2f})",
    "marks.other_shape": "a {shape} here, but the plate's marks are of the shape {plate}",
    "marks.edge": "cut off by the scan's edge (at {u:.0f}, {v:.0f} px)",
    "marks.outside": "outside the scan (it would be at {u:.0f}, {v:.0f} px)",
    "marks.nothing": "nothing like the plate's marks near {u:.0f}, {v:.0f} px (correlation "
                     "{score:.2f})",
    "marks.no_fit": "the sub-pixel fit at {u:.1f}, {v:.1f} px did not converge",
    "marks.faint": "too faint or covered (symmetry {score:.2f}, contrast {signal:.1f}× the "
                   "noise, σ {sigma:.2f} px)",
    "marks.elsewhere": "the fit ran {d:.1f} px away from where the other marks put it",
    "marks.found": "found (match {score:.3f})",
    "marks.disagree": "{d:.1f} px off the similarity that the most marks ({n}) agree on: "
                       "not a mark of this plate",
    "marks.rejected": "{d:.2f} px off the fit of the others ({chi:.1f}σ)",
    # the command (app/cli_fiducials.py)
    "marks.no_pitch": "no pitch for the scan of station {station}: give pixel_mm_{station} "
                      "or a scan with its resolution tag",
    "marks.no_scan": "station {station} has no scan (scan_{station}: PATH)",
    "marks.no_station": "no station with a scan and fiducial marks in the field book",
    "marks.bad_hint": "fiducial_{what}_{station}: {value!r} is not {want}",
    "marks.output_format": "-o writes the CSV field book it read; {suffix} is not one",
    "marks.line": "{book} {station}: {verdict}",
    "marks.all_found": "all {n} marks found, σ0 {sigma0} µm ({model})",
    "marks.some_found": "{found} of {n} marks found, σ0 {sigma0} µm ({model}); look at: "
                        "{missing}",
    "marks.none_found": "no marks found: {why}",
    "marks.too_few_fit": "too few for the {model}",
    # shapes
    # the window (app/gui/plates/find_marks.py)
    "marks.find_button": "Find marks",
    "marks.find_tip": "Find every fiducial mark of the plate on the scan (no click)",
    "marks.finding": "Finding the fiducial marks of plate {station}…",
    "marks.undo": "fiducial marks of plate {station} found",
    "marks.placed_all": "All {n} fiducial marks found and placed.",
    "marks.placed_some": "{found} of {n} fiducial marks found and placed; click the others: "
                         "{missing}",
    "term.mark.cross": "cross",
    "term.mark.dot": "dot",
    "term.mark.ring": "ring",
    "term.mark.corner": "corner",
}
