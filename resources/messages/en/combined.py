"""English: the combined adjustment of both images (§14; core/solve/combined*.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # settings (core/book/fieldbook.py Settings.validate)
    "settings.adjustment": "adjustment must be one of {choices}, not {value!r}",
    "settings.sigma_enh": "sigma_enh_m {value} is outside {lo} … {hi} m (0 holds the control "
                          "coordinates fixed)",
    "settings.variance_components": "variance_components must be on or off, not {value!r}",
    # setting up (core/run/combined_book.py)
    "combined.no_stations": "the combined adjustment needs both stations: give station_L and "
                            "station_R (E N H), or base_length and base_azimuth",
    "combined.sigma_dir": "the combined adjustment weighs the directions by sigma_dir_arcsec: "
                          "it must be above 0",
    "combined.not_oriented": "the combined adjustment starts from each image oriented alone: "
                             "image {station}: {why}",
    "combined.no_image": "the book has no image there",
    "combined.one_image": "point {point!r} is on image {station} only and has no directions: "
                          "not an unknown of the combined adjustment",
    "combined.directions_only": "point {point!r} has directions from station {station} only "
                                "and no image coordinates: not an unknown of the combined "
                                "adjustment",
    "combined.nothing": "the combined adjustment has no point to adjust",
    "combined.no_start": "point {point!r}: its rays from L and R do not meet in front of both "
                         "stations: check its x, z or λ, β",
    # the iteration (core/solve/combined.py)
    "combined.converged": "combined adjustment converged in {n} iterations",
    "combined.not_converged": "the combined adjustment did not converge in {n} iterations",
    "combined.diverged": "the combined adjustment diverged (a correction went infinite)",
    "combined.behind": "point {point!r} lies behind a camera in the combined adjustment: check "
                       "its x, z",
    "combined.singular_point": "point {point!r}: its position is not determined (the rays are "
                               "nearly parallel, or it is seen along one line only)",
    "combined.singular": "the combined adjustment's normal matrix is singular: the observations "
                         "do not fix the angles of the images",
    # the report (app/report/combined.py)
    "report.adjustment": "Adjustment",
    "report.adjustment.separate": "separate (each image alone, the paper's method)",
    "report.adjustment.combined": "combined (both images, directions and coordinates together)",
    "report.combined.heading": "Combined adjustment",
    "report.combined.sigma0": "σ0 (unit weight) and its degrees of freedom",
    "report.combined.group.image": "Image coordinates",
    "report.combined.group.direction": "Directions λ, β",
    "report.combined.group.coordinate": "Control coordinates",
    "report.combined.group_text": "{n} observations, redundancy {r:.1f}, variance factor {vf}",
    "report.combined.not_adjusted": "Not adjusted: {why}",
    "report.combined.directions": "Residuals of the directions at station {station}",
    "report.combined.sheet_directions": "Directions {st}",
    "report.combined.c_vl": "v_λ, ″",
    "report.combined.c_vb": "v_β, ″",
    "report.combined.c_wl": "w_λ",
    "report.combined.c_wb": "w_β",
    # the window (app/gui/book/project_panel.py, commands.py)
    "gui.adjustment": "Adjustment",
    "gui.adjustment.separate": "separate (each image alone)",
    "gui.adjustment.combined": "combined (both images together)",
    "gui.adjustment.tip": "Combined: one adjustment of both images' x, z, the directions λ, β "
                          "and the control coordinates; needs both stations",
    "gui.project.settings.adjustment": "adjustment",
    "gui.sigma_enh": "σ of control E, N, H",
    "gui.sigma_enh.tip": "A-priori σ of the control coordinates in the combined adjustment; 0 "
                         "holds them fixed",
    "gui.variance_components": "Variance components",
    "gui.variance_components.tip": "Combined adjustment: estimate the σ of each group of "
                                   "observations (image coordinates, directions, coordinates)",
    "gui.project.settings.sigma_enh_m": "σ of control coordinates",
    "gui.project.settings.variance_components": "variance components",
}
