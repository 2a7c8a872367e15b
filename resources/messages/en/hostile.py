"""English: hostile scans, caches, projects and instrument files (issue 18)."""

MESSAGES: dict[str, str] = {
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
}
