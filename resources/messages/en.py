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

    # --- end of section A ---

    # --- files, stations, object points, GSI (section B) ---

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

    # --- end of plots ---

    # --- report (app/report/*) ---

}
