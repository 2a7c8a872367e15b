"""English: hostile scans, caches, projects and instrument files."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    "scan.failed": "{path}: the scan could not be opened ({detail})",
    "cell.surrogate": "the point name {text} has half a character (a lone surrogate) that no "
                      "file can hold",
    "scan.cache_changed": "{path}: a cached level of the scan was cut short on disk while it "
                          "was shown; open the plate again (the level is built anew)",
    "gsi.dialog.more": "… and {n} more problems, not listed",
    "gsi.long_block": "more than {n} words on one line: not a GSI block",
    "gsi.dialog.long_block": "more than 64 words on one line: not a GSI block",
    "plate.too_many_marks": "a plate has at most {limit} fiducial marks",
    "cell.name_long": "the point name {text} has {n} characters, more than the {limit} a name "
                      "may have",
    "plot.sample_outliers": "a sample: {shown} of {total} points; {hidden} outliers not drawn",
    "gsi.name_control": "the point number has a control character",
    "gsi.dialog.name_control": "“{word}”: the point number has a control character",
    "plate.scan_control": "the scan's path {path} has a control character",
    "gsi.spread": "point {point}: {what} differ by {spread}, more than the {limit}″ an "
                  "instrument's readings may (lines {lines}): a wrong sighting, or one point "
                  "number given to two points",
    "gsi.spread_hz": "the repeated Hz readings of one face",
    "gsi.spread_v": "the repeated V readings of one face",
    "gsi.spread_faces_hz": "Hz in face I and face II",
    "gsi.spread_faces_v": "V in face I and face II",
    "gsi.dialog.spread": "point {point}: {what} differ by {spread}, more than {limit}″ "
                         "(lines {lines})",
    "gsi.reference_spread": "reference {ref}: faces {faces}, its readings agree within {hz}″ "
                            "in Hz and {v}″ in V",
    "gsi.reference_single": "reference {ref}: one sighting ({faces}), nothing to check it "
                            "against",
    "scan.bomb": "{path}: {mpx} Mpx would unpack from {packed}, {ratio} times its size (a "
                 "scan compresses a few times): a damaged file or a decompression bomb, not "
                 "opened",
    "report.preview_more": ("… and {n} more row, in the exported report",
                            "… and {n} more rows, in the exported report"),
    "scan.interlaced": "{path}: an interlaced PNG of {mpx} Mpx cannot be read a few rows at a "
                       "time; save it without interlacing",
}
