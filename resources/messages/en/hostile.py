"""English: hostile scans, caches, projects and instrument files (issue 18)."""

MESSAGES: dict[str, str] = {
    "scan.failed": "{path}: the scan could not be opened ({detail})",
    "cell.surrogate": "the point name {text} has half a character (a lone surrogate) that no "
                      "file can hold",
}
