"""English: every message code there is, with its template (see core/base/messages.py)."""

from . import combined, files, hostile, marks, matching, solve, surface, words

#: one per part of the program, each small enough to read; a code is in one part only
PARTS: dict[str, dict[str, str | tuple[str, ...]]] = {
    "solve": solve.MESSAGES, "files": files.MESSAGES, "words": words.MESSAGES,
    "combined": combined.MESSAGES, "matching": matching.MESSAGES,
    "hostile": hostile.MESSAGES, "marks": marks.MESSAGES, "surface": surface.MESSAGES}
MESSAGES: dict[str, str | tuple[str, ...]] = {code: text for part in PARTS.values()
                            for code, text in part.items()}
