"""English: every message code there is, with its template (see core/messages.py)."""

MESSAGES: dict[str, str] = {
    # --- angles (core/angles.py) ---
    "angle.decimals_last": "only the last part of {text} may have decimals",
    "angle.minutes": "minutes must be below 60 in {text}",
    "angle.seconds": "seconds must be below 60 in {text}",
    "angle.not_angle": "{text} is not an angle",
    "angle.not_angle_hint": "{text} is not an angle (degrees, DMS like 123°45'06.7\" or gon)",
    "angle.not_finite": "{text} is not a finite angle",
    "angle.empty": "empty angle",
    "angle.unit": "unit must be one of {units}, not {unit!r}",

    # --- solve path: cells, settings, field book, solver, interior, plates (section A) ---

    # cells (core/fieldbook.py parse_number, parse_use, parse_cell)
    "cell.not_number": "{text} is not a number",
    "cell.not_finite": "{text} is not a finite number",
    "cell.blank_number": "empty",
    "cell.not_yes_no": "{text} is not yes/no",
    "cell.no_name": "the point has no name",
    "cell.control": "the point name {text} has a control character or a line break",
    "cell.zenith": "zenith distance {text} is not between 0° and 180°",
    "cell.vertical": "vertical angle {text} is not between −90° and +90°",
    "cell.empty": "{column} is empty",
    # settings (core/fieldbook.py Settings.validate)
    "settings.model": "model must be one of {choices}, not {value!r}",
    "settings.frame": "frame must be one of {choices}, not {value!r}",
    "settings.angle_unit": "angle unit must be one of {choices}, not {value!r}",
    "settings.vertical": "vertical must be one of {choices}, not {value!r}",
    "settings.sigma_xz": "sigma of image coordinates must be 0.01 … 10000 µm, not {value!r}",
    "settings.sigma_dir": "sigma of directions must be 0 … 3600″, not {value!r}",
    "settings.base_azimuth": "base azimuth must be an angle of 0 … 360°, not {value!r}",
    "settings.weighted": "weighted must be true or false, not {value!r}",
    "settings.direction": "{text!r} is not a direction angle of 0 … 360°",
    # the field book (core/fieldbook.py)
    "book.no_station": "the field book has no station with points",
    "book.focal_positive": "the focal length must be a positive number of mm",
    "book.focal_max": "the focal length {f:g} mm is more than {most:g} mm",
    "book.plate_named": "the {plate} plate",
    "book.plate_any": "any plate (3·f)",
    "book.off_plate": "{axis} = {value} mm is off {plate} (|{axis}| ≤ {limit:g} mm): "
                      "a misplaced decimal point?",
    "book.repeated_line": "point {point!r} is already in line {line}",
    "book.repeated_row": "point {point!r} is already in row {row}",
    # the solver (core/adjust.py, core/solver.py, core/predict.py)
    "solve.converged": "converged in {n} iterations",
    "solve.not_converged": "did not converge in {n} iterations",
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
    # interior orientation (core/interior.py)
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
    "interior.not_converged": "did not converge in {n} iterations",
    "interior.fitted": "{model} from {marks} marks, dof {dof} (fitted)",
    "interior.given": "pitch {pitch:g} mm, {marks} marks checked (given)",
    # plates (core/plate.py, core/plate_rows.py)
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

    # --- files, stations, object points, GSI (section B) ---
    # reading a file (core/limits.py, core/io.py, core/io_values.py)
    "read.no_file": "no such file",
    "read.cannot": "cannot read: {reason}",
    "read.not_utf8": "cannot read: not UTF-8 text ({reason} at byte {start})",
    "read.folder": "this is a folder, not a file",
    "read.not_regular": "not a regular file (a device or a pipe?): refused",
    "read.not_zip": "not an XLSX workbook (not a zip archive)",
    "read.not_xlsx": "not an XLSX workbook ({kind})",
    "read.no_sheet": "the workbook has no table sheet",
    "read.empty_sheet": "the table sheet is empty",
    "read.suffix": "unknown kind of file {suffix!r} (use .csv, .xlsx or {project})",
    "read.columns_twice": "columns {first!r} and {second!r} are both {what}: keep one",
    "read.the_point_name": "the point name",
    "read.field_of_station": "{field} of station {station}",
    "read.no_point_column": "no 'point' column (columns are {columns})",
    "read.station_columns": "station {station} has no column {columns}",
    "read.use_column": "column use_{station}: {reason}",
    "read.no_stations": "no station columns (lambda_L, beta_L, x_L, z_L or the same with _R)",
    "read.header_invalid": "header line {key!r}: {value}: {reason}",
    "read.header_value": "header line {key!r}: {value} is not valid",
    "read.key_twice": "line {line}: {key} is given twice (also on line {first})",
    "read.no_table": "the file has no table",
    "read.not_csv": "not a CSV table: {reason}",
    "read.unclosed": "line {line}: a quoted cell is not closed",
    "read.row_width": "line {line} has {n} cells, the header has {width} "
                      "(a decimal comma in a ',' separated file?)",
    "read.focal": "the focal length must be a positive number of mm, at most {limit:g}",
    # limits a file may not pass (core/limits.py, core/io.py)
    "limit.mib": "{n:.0f} MiB",
    "limit.bytes": "{n} bytes",
    "limit.file_size": "the file has {size}, more than the {limit} a field book may have",
    "limit.file_more": "the file has more than the {limit} a field book may have",
    "limit.workbook": "the workbook unpacks to {size}, more than the {limit} a field book "
                      "may have",
    "limit.rows": "the table has more than {limit} rows, the most a field book may have",
    "limit.sheet_rows": "the sheet {sheet!r} has more than {limit} rows, the most a field book "
                        "may have",
    "limit.columns": "the table has {n} columns, more than the {limit} a field book may have",
    # the project file (core/project_file.py)
    "project.not_json": "not a project file: {reason} at line {line}",
    "project.too_deep": "not a project file: nested too deeply",
    "project.not_json_value": "not a project file: {reason}",
    "project.format": "not a project file (format is not {format!r})",
    "project.version": "project version {version!r} is not known to this program "
                       "(it reads version {known})",
    "project.invalid": "broken project file: {part}: {reason}",
    "project.broken": "broken project file: {part} is not valid",
    # writing a file (core/atomic.py, core/objects_io.py)
    "write.failed": "{path}: cannot write ({reason}); the previous file is intact",
    "write.too_big": "the file is larger than this process may write (file-size limit)",
    "write.no_space": "no space left on the device",
    "write.not_regular": "not a regular file",
    "write.folder_sync": "the folder could not be synced: {reason}",
    "write.catalogue_suffix": "{path}: the catalogue is .csv or .dxf",
    # stations and control points by coordinates (core/stations.py)
    "stations.not_number": "{text} is not a number",
    "stations.not_finite": "{text} is not a finite number",
    "stations.curvature": "curvature is on or off, not {text}",
    "stations.refraction": "the coefficient of refraction {text} is not between −1 and 1 "
                           "(0.13 is usual)",
    "stations.no_h": "station {station} gives E N without H: write {key}: E N H (m)",
    "stations.three": "station {station} needs three numbers E N H (m), not {text}",
    "stations.r_twice": "station R is given twice: by station_R and by base_length "
                        "(give one of them)",
    "stations.base_positive": "the base length must be positive, not {text}",
    "stations.needs_azimuth": "base_length needs base_azimuth (the direction angle of the base "
                              "from L to R)",
    "stations.dh_needs_length": "base_dh needs base_length (and base_azimuth)",
    "stations.missing": "station {other} is not given (station {station} is): give "
                        "station_{other}: E N H, or base_length and base_azimuth",
    "stations.same_spot": "the stations L and R stand on the same spot: the base has no length",
    "objects.no_name": "the point has no name",
    "objects.coordinates_twice": "point {point!r} has coordinates twice",
    "objects.coordinate_empty": "{column} is empty: a control point by coordinates needs E, N "
                                "and H (m), this one gives {given}",
    # object points (core/objects.py)
    "objects.no_stations": "{n} points have coordinates E, N, H (the first is {first!r}) but the "
                           "stations are not given: give station_L and station_R (E N H), or "
                           "base_length and base_azimuth",
    "objects.one_image": "point {point!r} has no λ, β and is on image {station} only: it is "
                         "neither a control point nor can it be intersected",
    "objects.new_needs_stations": "point {point!r} has no λ, β: a new point is intersected only "
                                  "when the stations are given (station_L and station_R, or "
                                  "base_length)",
    "objects.not_oriented": "image {station} is not oriented: no object points",
    "objects.parallel": "point {point!r}: the rays are nearly parallel (intersection angle "
                        "{gamma:.2f}° < {limit}°): no coordinates",
    "objects.behind": "point {point!r}: the rays meet behind a camera: check its x, z on both "
                      "images",
    "objects.not_determined": "point {point!r}: the intersection is not determined",
    "objects.not_converged": "point {point!r}: the intersection did not converge",
    # Leica GSI (core/gsi.py, core/gsi_write.py)
    "gsi.empty": "the file is empty (no GSI blocks)",
    "gsi.mixed_format": "a {which} block in a {format} file (line {first} is {format})",
    "gsi.bad_word": "not a {format} word (WI, 4 information characters, sign and {data} data "
                    "characters)",
    "gsi.twice": "word index {wi} twice in one block",
    "gsi.no_point": "the block has no point number (WI 11)",
    "gsi.no_hz": "the block has no horizontal circle reading Hz (WI 21)",
    "gsi.no_v": "the block has no vertical circle reading V (WI 22)",
    "gsi.unit": "unknown angle unit digit {digit!r} in position 6 (2 gon, 3 decimal degrees, "
                "4 DMS, 5 mil)",
    "gsi.mixed_units": "the angles are in {unit}, line {first} has {first_unit}: one unit per "
                       "file",
    "gsi.unit_name.gon": "gon",
    "gsi.unit_name.deg": "decimal degrees",
    "gsi.unit_name.dms": "DMS",
    "gsi.unit_name.mil": "mil",
    "gsi.bad_angle": "not an angle: {reason}",
    "gsi.not_digits": "the data are not digits",
    "gsi.dms_60": "minutes and seconds must be below 60",
    "gsi.range": "not a circle reading of 0 … 360°",
    "gsi.range_v": "not a circle reading of 0 … 360° (V set to elevation angles? zenith angles "
                   "are needed)",
    "gsi.vertical": "V points to the zenith or the nadir",
    "gsi.no_sightings": "the file has no sightings (blocks with WI 21 and 22)",
    "gsi.no_ref": "no sighting of the reference point {ref!r} (the file's points: {points}); "
                  "name it with --ref",
    "gsi.no_points": "none",
    "gsi.station": "station must be L or R, not {station!r}",
    "gsi.ref_azimuth": "the reference azimuth must be finite",
    "gsi.name_long": "point name {name!r} is longer than {width} characters",
    # where a problem is (core/errors.py Problem, FieldBookError; core/gsi.py GsiProblem)
    "problem.line": "line {line}",
    "problem.station": "station {station}",
    "problem.row": "row {row}",
    "problem.point": "point {point!r}",
    "problem.column": "column {column!r}",
    "problem.word": "word {word!r}",
    "problem.at": "{where}: {message}",
    "problem.more": "{text} (and {n} more)",
    "problem.source": "{source}: {text}",

    # --- end of section B ---

    # --- scans (app/scan) ---
    "scan.missing": "{path}: the scan is not there",
    "scan.not_image": "{path}: not an image this program reads (TIFF, JPEG or PNG)",
    "scan.truncated": "{path}: the file is truncated or damaged",
    "scan.empty": "{path}: the image has no pixels ({width} × {height})",
    "scan.bilevel": "{path}: a 1-bit (black and white) scan cannot be measured; scan in 8- or "
                    "16-bit",
    "scan.cmyk": "{path}: CMYK colour is not supported; save the scan as grey or RGB",
    "scan.float": "{path}: floating-point samples ({bits}-bit) are not supported; save as 8- or "
                  "16-bit",
    "scan.too_big": "{path}: {width} × {height} = {mpx} Mpx is more than the {limit} Mpx this "
                    "program opens",
    "scan.unsupported": "{path}: {detail} is not supported",
    "scan.changed": "{path}: the scan was changed on disk while it was shown; open the plate "
                    "again",

    # --- terms: values named per language (core.messages.term) ---
    "term.model.general": "general",
    "term.model.convergent": "convergent",
    "term.model.uniform": "uniform",

    # --- plots (app/plots*.py) ---
    "plot.image.L": "left image",
    "plot.image.R": "right image",
    "plot.plate_x": "x, mm",
    "plot.plate_z": "z, mm",
    "plot.per_point": "Residuals v_x, v_z per point, {image}",
    "plot.resid_um": "residual, µm",
    "plot.point": "point",
    "plot.band": "±3σ₀",
    "plot.v_x": "v_x",
    "plot.v_z": "v_z",
    "plot.angles": "Exterior orientation α, ω, κ with ±σ and ±3σ",
    "plot.deviation": "deviation from the estimate, ″",
    "plot.fixed": "fixed by the model",
    "plot.parallax": "Longitudinal parallax residuals v_p = p° − p",
    "plot.v_p_um": "v_p, µm",
    "plot.no_parallax": "no points on both images",
    "plot.no_images": "no images",
    "plot.kind.used": "used",
    "plot.kind.excluded": "excluded",
    "plot.kind.outlier": "outlier",
    "plot.um": "µm",
    "plot.deviation_cc": "deviation from the estimate, cc",
    "plot.vectors_title": "Residual vectors on the plates (exaggerated)",
    "plot.sample": "a sample: {shown} of {total} points",
    "plot.alpha_base": "α from the base normal",
    "plan.title": "Plan view: stations, rays to control points, object points",
    "plan.ellipses": "error ellipses 1σ ×{factor}",
    "plan.E": "E, m",
    "plan.N": "N, m",
    "plan.kind.control": "control point",
    "plan.kind.new": "new point",
    "plan.base": "base",
    "plan.ray": "ray (λ)",
    "plan.none": "no stations: give station_L and station_R, or base_length and base_azimuth",
    "plan.nothing": "no points on both oriented images",

    # --- end of plots ---

    # --- report (app/report/*) ---
    "report.title": "Orientation report",
    "report.project": "Project",
    "report.operator": "Operator",
    "report.date": "Date",
    "report.camera": "Camera",
    "report.focal": "Focal length {st}, mm",
    "report.model": "Model",
    "report.frame": "Frame",
    "report.base_azimuth": "Base azimuth",
    "report.units": "Units",
    "report.version": "Program",
    "report.generated": "Report generated",
    "report.units_text": "angles {unit}; image coordinates mm; residuals µm; σ of angles ″",
    "report.model.general": "general (α, ω, κ)",
    "report.model.convergent": "convergent (α; ω = κ = 0)",
    "report.model.uniform": "uniformly deviated (one α; ω = κ = 0)",
    "report.frame.azimuth": "azimuth (λ, α from north)",
    "report.frame.base": "base (λ, α from the base normal)",
    "report.unit.deg": "decimal degrees",
    "report.unit.dms": "degrees, minutes, seconds",
    "report.unit.gon": "gon",
    "report.image.L": "Left image (L)",
    "report.image.R": "Right image (R)",
    "report.orientation": "Exterior orientation",
    "report.angle": "Element",
    "report.value_dms": "Value (DMS)",
    "report.value_unit": "Value ({unit})",
    "report.sigma": "σ, ″",
    "report.fixed": "fixed (model)",
    "report.angle.alpha": "α",
    "report.angle.omega": "ω",
    "report.angle.kappa": "κ",
    "report.status": "Status",
    "report.converged": "converged",
    "report.not_converged": "did not converge",
    "report.iterations": "Iterations",
    "report.sigma0": "σ₀ (dof)",
    "report.sigma_apriori": "a-priori σ",
    "report.chi2": "Global χ² test (5 %)",
    "report.chi2_text": "T = {t:.2f} in [{lo:.2f}, {hi:.2f}]: {verdict}",
    "report.chi2_none": "not possible (no redundancy)",
    "report.verdict.accepted": "accepted",
    "report.verdict.sigma0_too_small": "σ₀ too small",
    "report.verdict.sigma0_too_large": "σ₀ too large",
    "report.cond": "Condition of the normal matrix",
    "report.corr": "Correlation matrix",
    "report.outliers": "Outliers (|w| > 3.29)",
    "report.none": "none",
    "report.points": "Points, {image}",
    "report.parallax": "Longitudinal parallax",
    "report.c_point": "Point",
    "report.c_lam": "λ",
    "report.c_beta": "β",
    "report.c_x": "x, mm",
    "report.c_z": "z, mm",
    "report.c_x0": "x°, mm",
    "report.c_z0": "z°, mm",
    "report.c_vx": "v_x, µm",
    "report.c_vz": "v_z, µm",
    "report.c_wx": "w_x",
    "report.c_wz": "w_z",
    "report.c_outlier": "Outlier",
    "report.c_used": "Used",
    "report.c_p": "p, mm",
    "report.c_p0": "p°, mm",
    "report.c_vp": "v_p, µm",
    "report.yes": "yes",
    "report.no": "no",
    "report.failed": "No solution: {message}",
    "report.figures": "Plots",
    "report.fig_vectors": "Residual vectors on the image frames",
    "report.fig_residuals": "Residuals v_x, v_z per point",
    "report.fig_angles": "Angles with σ",
    "report.fig_parallax": "Parallax residuals",
    "report.skipped": "Rows left out of the solution",
    "report.method": "Method",
    "report.page": "Page {i} of {n}",
    "report.sheet_summary": "Summary",
    "report.sheet_points": "Points {st}",
    "report.sheet_parallax": "Parallax",
    "report.sheet_corr": "Correlation",
    "report.sheet_skipped": "Left out",
    "report.c_station": "Station",
    "report.c_item": "Item",
    "report.c_value": "Value",
    "report.c_column": "Column",
    "report.c_row": "Row",
    "report.c_message": "Message",
    "report.um": "µm",
    "report.io_title": "Interior orientation, {image}: residuals at the fiducial marks",
    "report.io_model": "Interior orientation",
    "report.interior.pitch": "known pixel pitch",
    "report.interior.similarity": "similarity (4 parameters)",
    "report.interior.affine": "affine (6 parameters)",
    "report.interior.projective": "projective (8 parameters)",
    "report.io_sigma0": "σ₀ at the marks (dof)",
    "report.io_marks": "Fiducial marks measured",
    "report.io_scale": "Scale change x, z, ppm",
    "report.io_nonorth": "Non-orthogonality of the axes",
    "report.io_mark": "Mark",
    "report.predicted": "Predicted positions of the points not measured, {image}",
    "report.c_sx0": "σx°, µm",
    "report.c_sz0": "σz°, µm",
    "report.c_u0": "u°, px",
    "report.c_v0": "v°, px",
    "report.c_ell": "1σ ellipse a, px",
    "report.c_ell_b": "b, px",
    "report.c_ell_angle": "angle, °",
    "report.sheet_io": "Fiducials {st}",
    "report.sheet_predicted": "Predicted {st}",
    "report.method.what": (
        "For each image the angular elements of exterior orientation α (direction of the optical "
        "axis), ω (its tilt) and κ (rotation of the image about it) are found from the measured "
        "control directions λ, β and the image coordinates x, z of the same points, by iterative "
        "least squares with [vv] = min (E. I. Smirnov, 1987). No object coordinates are needed."
    ),
    "report.method.formulas": (
        "N_i = a_i sin λ + b_i cos λ + c_i tg β,   x° = f N₁ / N₂,   z° = f N₃ / N₂\n"
        "M = R_y(κ) · R_x(ω) · R_z(α);   v_x = x° − x,   v_z = z° − z (computed minus measured)\n"
        "∂x/∂ω = x (c₂ cos(λ − α) − cos ω tg β) / N₂ − f sin κ\n"
        "∂z/∂ω = z (c₂ cos(λ − α) − cos ω tg β) / N₂ − f cos κ,   ∂x/∂κ = z,   ∂z/∂κ = −x\n"
        "convergent: x° = f tg(λ − α),  z° = f tg β sec(λ − α),  ∂z/∂α = −x z / f\n"
        "p° = x°_L − x°_R,   v_p = p° − p"
    ),
    "report.method.start": (
        "The start needs no approximate values (closed-form best rotation between object "
        "directions and image rays); Gauss–Newton iterates until every correction is below 1e-10 "
        "rad. σ₀ = √([vv] / r), r = 2n − u; σ of an angle = σ₀ √Q_ii; standardized residuals w = v "
        "/ (σ √q_vv), outlier when |w| > 3.29 (α₀ = 0.001); the global χ² test compares σ₀ with "
        "the a-priori σ."
    ),
    "report.method.misprints": (
        "Misprints of the paper, corrected here: in (3) ∂x/∂ω, ∂z/∂ω end in − f sin κ, − f cos κ "
        "(printed sin α, cos α) and the “=” of ∂z/∂α is missing; in (4) the denominators are sin α "
        "sin λ + cos α cos λ = cos(λ − α) (printed with −); in (5) ∂z/∂α = − x z / f (printed +); "
        "in (6) dα = f (z° − z) / (x z) (printed z − z°)."
    ),
    "report.objects.heading": "Object points",
    "report.objects.station": "Station {st}: E, N, H",
    "report.objects.base": "Base length, m",
    "report.objects.base_az": "Base azimuth L → R",
    "report.objects.curvature": "Curvature and refraction",
    "report.objects.curv_on": "on, k = {k:g}",
    "report.objects.curv_off": "off (local frame)",
    "report.objects.sigma_note": (
        "σ with the orientation's covariance (total) and from the image coordinates alone (image); "
        "ellipse: 1σ plan error ellipse, azimuth of the major semi-axis; γ: intersection angle."
    ),
    "report.objects.catalogue": "Coordinate catalogue",
    "report.objects.sheet_catalogue": "Catalogue",
    "report.objects.precision": "Precision: σ from the image coordinates alone, plan error ellipse",
    "report.objects.sheet_precision": "Precision",
    "report.objects.theodolite": "Theodolite check: planar intersection of λ_L, λ_R, H from β",
    "report.objects.sheet_theodolite": "Theodolite check",
    "report.objects.plan": "Plan view",
    "report.objects.c_point": "Point",
    "report.objects.c_kind": "Kind",
    "report.objects.kind.control": "control",
    "report.objects.kind.new": "new",
    "report.objects.c_E": "E, m",
    "report.objects.c_N": "N, m",
    "report.objects.c_H": "H, m",
    "report.objects.c_sE": "σE, m",
    "report.objects.c_sN": "σN, m",
    "report.objects.c_sH": "σH, m",
    "report.objects.c_siE": "σE image, m",
    "report.objects.c_siN": "σN image, m",
    "report.objects.c_siH": "σH image, m",
    "report.objects.c_a": "a, m",
    "report.objects.c_b": "b, m",
    "report.objects.c_az": "az. a, °",
    "report.objects.c_gamma": "γ, °",
    "report.objects.c_note": "Note",
    "report.objects.c_d": "distance, m",
    "report.objects.c_tE": "E theod., m",
    "report.objects.c_tN": "N theod., m",
    "report.objects.c_tH": "H theod., m",

}
