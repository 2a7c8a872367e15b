"""English: the angles, the solve path (cells, settings, field book, solver, interior orientation,
plates) and the terms."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # --- angles (core/base/angles.py) ---
    "angle.decimals_last": "only the last part of {text} may have decimals",
    "angle.minutes": "minutes must be below 60 in {text}",
    "angle.seconds": "seconds must be below 60 in {text}",
    "angle.not_angle": "{text} is not an angle",
    "angle.not_angle_hint": "{text} is not an angle (degrees, DMS like 123°45'06.7\" or gon)",
    "angle.not_finite": "{text} is not a finite angle",
    "angle.empty": "empty angle",
    "angle.unit": "unit must be one of {units}, not {unit!r}",

    # --- solve path: cells, settings, field book, solver, interior, plates (section A) ---

    # cells (core/book/fieldbook.py parse_number, parse_use, parse_cell)
    "cell.not_number": "{text} is not a number",
    "cell.not_finite": "{text} is not a finite number",
    "cell.blank_number": "empty",
    "cell.not_yes_no": "{text} is not yes/no",
    "cell.no_name": "the point has no name",
    "cell.control": "the point name {text} has a control character or a line break",
    "cell.zenith": "zenith distance {text} is not between 0° and 180°",
    "cell.vertical": "vertical angle {text} is not between −90° and +90°",
    "cell.empty": "{column} is empty",
    # settings (core/book/fieldbook.py Settings.validate)
    "settings.model": "model must be one of {choices}, not {value!r}",
    "settings.frame": "frame must be one of {choices}, not {value!r}",
    "settings.angle_unit": "angle unit must be one of {choices}, not {value!r}",
    "settings.vertical": "vertical must be one of {choices}, not {value!r}",
    "settings.sigma_xz": "sigma of image coordinates must be {lo:g} … {hi:g} µm, not {value!r}",
    "settings.sigma_dir": "sigma of directions must be {lo:g} … {hi:g}″, not {value!r}",
    "settings.base_azimuth": "base azimuth must be an angle of 0 … 360°, not {value!r}",
    "settings.weighted": "weighted must be true or false, not {value!r}",
    "settings.direction": "{text!r} is not a direction angle of 0 … 360°",
    # the field book (core/book/fieldbook.py)
    "book.no_station": "the field book has no station with points",
    "book.focal_positive": "the focal length must be a positive number of mm",
    "book.focal_max": "the focal length {f:g} mm is more than {most:g} mm",
    "book.plate_named": "the {plate} plate",
    "book.plate_any": "any plate (3·f)",
    "book.off_plate": "{axis} = {value} mm is off {plate} (|{axis}| ≤ {limit:g} mm): "
                      "a misplaced decimal point?",
    "book.repeated_line": "point {point!r} is already in line {line}",
    "book.repeated_row": "point {point!r} is already in row {row}",
    # the solver (core/photo/adjust.py, core/solve/solver.py, core/photo/predict.py)
    "solve.converged": ("converged in {n} iteration", "converged in {n} iterations"),
    "solve.not_converged": ("did not converge in {n} iteration",
                            "did not converge in {n} iterations"),
    "solve.diverged": "the iteration diverged",
    "solve.too_few": "the {model} model needs at least {need} used points, this image has {used}",
    "solve.behind": "point {point!r} lies behind camera {station} (Y* ≤ 0): check its λ, β "
                    "and x, z",
    "solve.singular_cond": "the normal matrix is singular (condition {cond:.3g}): the control "
                           "directions are nearly all the same",
    "solve.singular": "the normal matrix is singular: the control directions are nearly all "
                      "the same",
    "solve.not_finite": "point {point!r}: {column} is not a finite number",
    "solve.settings": "settings: {error}",
    "solve.observations": "observations: {key!r} must be 'L' or 'R' with Observations",
    "solve.image_model": "model must be 'general' or 'convergent' for one image, not {model!r}",
    "solve.length": "{name} has {count} values, lam has {n}",
    "solve.focal": "f must be a positive focal length in mm, not {f!r}",
    "solve.cov_shape": "cov_theta must be 3×3 (α, ω, κ), not {shape}",
    "solve.no_solution": "image {station} has no solution to predict from",
    # interior orientation (core/photo/interior.py)
    "interior.failed": "the {model} interior orientation failed: {reason}",
    "interior.repeated_mark": "fiducial mark {name!r} is measured twice",
    "interior.mark_not_finite": "fiducial mark {name!r}: a coordinate is not a finite number",
    "interior.model": "interior orientation must be one of {choices}, not {model!r}",
    "interior.pitch_value": "the pixel pitch must be a positive number of mm, not {pitch!r}",
    "interior.pitch_needs": "the pitch interior orientation needs the pixel pitch (pixel_mm) "
                            "and the principal point (principal_px)",
    "interior.principal": "the principal point is not a pair of finite numbers",
    "interior.too_few": "the {model} interior orientation needs at least {need} measured "
                        "fiducial marks, there are {count}",
    "interior.on_a_line": "the fiducial marks lie nearly on a line: they do not determine the map",
    "interior.undetermined": "the fiducial marks do not determine the map (they lie on a line "
                             "or coincide)",
    "interior.undetermined_projective": "the fiducial marks do not determine the projective map "
                                        "(three of them on a line, or coincident)",
    "interior.singular_projective": "the projective map is singular at the marks",
    "interior.not_converged": ("did not converge in {n} iteration",
                               "did not converge in {n} iterations"),
    "interior.fitted": "{model} from {marks} marks, dof {dof} (fitted)",
    "interior.given": "pitch {pitch:g} mm, {marks} marks checked (given)",
    # plates (core/book/plate.py, core/book/plate_rows.py)
    "plate.interior_model": "the interior orientation is one of {choices}",
    "plate.pitch": "the pixel pitch must be a positive number of mm",
    "plate.principal": "the principal point is two numbers: U0 V0 (px)",
    "plate.fiducial": "a fiducial mark is NAME X_MM Z_MM U_PX V_PX (or NAME X_MM Z_MM while "
                      "not measured)",
    "plate.header": "header {key!r}: {value!r} is not valid",
    "plate.header_why": "header {key!r}: {value!r} is not valid: {reason}",
    "plate.header_line": "line {line}, header {key!r}: {value!r} is not valid",
    "plate.header_line_why": "line {line}, header {key!r}: {value!r} is not valid: {reason}",
    "plate.both": "give x, z or u, v, not both",
    "plate.needs_interior": "u, v need the interior orientation of plate {station} "
                            "(interior_{station} and its marks or pitch)",
    # terms of the solve path: column names and interior orientation models
    "term.column.point": "point",
    "term.column.lam": "λ",
    "term.column.beta": "β",
    "term.column.x": "x",
    "term.column.z": "z",
    "term.column.use": "use",
    "term.column.u": "u",
    "term.column.v": "v",
    "term.interior.pitch": "pitch",
    "term.interior.similarity": "similarity",
    "term.interior.affine": "affine",
    "term.interior.projective": "projective",
    # --- end of section A ---

    # --- terms: values named per language (core.base.messages.term) ---
    "term.model.general": "general",
    "term.model.convergent": "convergent",
    "term.model.uniform": "uniform",
}
