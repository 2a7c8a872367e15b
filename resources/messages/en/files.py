"""English: reading and writing files, stations, object points, GSI, scans."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # --- files, stations, object points, GSI (section B) ---
    # reading a file (core/base/limits.py, core/run/io.py, core/run/io_values.py)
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
    "read.unknown_key": "header key {key!r} is not known: ignored",
    "read.unknown_key_like": "header key {key!r} is not known: ignored (did you mean {like!r}?)",
    "read.unknown_column": "column {column!r} is not one the program reads: ignored",
    "read.unknown_column_like": ("column {column!r} is not one the program reads: ignored "
                                 "(did you mean {like!r}?)"),
    "read.key_twice": "line {line}: {key} is given twice (also on line {first})",
    "read.no_table": "the file has no table",
    "read.not_csv": "not a CSV table: {reason}",
    "read.unclosed": "line {line}: a quoted cell is not closed",
    "read.row_width": "line {line} has {n} cells, the header has {width} "
                      "(a decimal comma in a ',' separated file?)",
    "read.focal": "the focal length must be a positive number of mm, at most {limit:g}",
    # limits a file may not pass (core/base/limits.py, core/run/io.py)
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
    # the project file (core/run/project_file.py)
    "project.not_json": "not a project file: {reason} at line {line}",
    "project.too_deep": "not a project file: nested too deeply",
    "project.not_json_value": "not a project file: {reason}",
    "project.format": "not a project file (format is not {format!r})",
    "project.version": "project version {version!r} is not known to this program "
                       "(it reads version {known})",
    "project.invalid": "broken project file: {part}: {reason}",
    "project.broken": "broken project file: {part} is not valid",
    # writing a file (core/base/atomic.py, core/run/objects_io.py)
    "write.failed": "{path}: cannot write ({reason}); the previous file is intact",
    "write.too_big": "the file is larger than this process may write (file-size limit)",
    "write.no_space": "no space left on the device",
    "write.not_regular": "not a regular file",
    "write.folder_sync": "the folder could not be synced: {reason}",
    "write.catalogue_suffix": "{path}: the catalogue is .csv or .dxf",
    # stations and control points by coordinates (core/book/stations.py)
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
    # object points (core/solve/objects.py)
    "objects.no_stations": "{n} points have coordinates E, N, H (the first is {first!r}) but the "
                           "stations are not given: give station_L and station_R (E N H), or "
                           "base_length and base_azimuth",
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
    # Leica GSI (core/book/gsi.py, core/gsi_write.py)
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
    # where a problem is (core/base/errors.py Problem, FieldBookError; core/book/gsi.py GsiProblem)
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

    # --- the GSI import dialog (app/gui/book/gsi_import.py): the file's problems in its words ---
    "gsi.dialog.bad_word": ("“{word}” is not a {format} word (word index, 4 information characters,"
        " sign, data)"),
    "gsi.dialog.twice": "“{word}”: the word index is twice in one block",
    "gsi.dialog.no_point": "the block has no point number (WI 11)",
    "gsi.dialog.no_hz": "the block has no horizontal circle reading Hz (WI 21)",
    "gsi.dialog.no_v": "the block has no vertical circle reading V (WI 22)",
    "gsi.dialog.unit": "“{word}”: unknown angle unit digit (2 gon, 3 degrees, 4 DMS, 5 mil)",
    "gsi.dialog.mixed_units": "“{word}”: another angle unit than line {first} (one unit per file)",
    "gsi.dialog.mixed_format": "GSI-8 and GSI-16 blocks mixed in one file",
    "gsi.dialog.bad_angle": "“{word}” is not an angle",
    "gsi.dialog.range": "“{word}” is not a circle reading of 0…360° (zenith angles are needed)",
    "gsi.dialog.vertical": "“{word}”: V points to the zenith or the nadir",
    "gsi.dialog.empty": "the file is empty (no GSI blocks)",
    "gsi.dialog.no_sightings": "the file has no sightings (blocks with WI 21 and 22)",
    "gsi.dialog.no_ref": "no sighting of the reference point {ref}",
    "gsi.dialog.line": "line {line}: {text}",

    # --- scans (app/scan) ---
    "scan.memory": "{path}: not enough memory to open the scan",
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
}
