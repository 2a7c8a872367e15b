"""Fill the unfinished messages of a Qt .ts catalogue from a JSON dict {source: translation}.

After ``pyside6-lupdate -extensions py app -ts resources/translations/phototheo_ru.ts`` adds the
new widget texts as unfinished, ``python scripts/translate_ts.py phototheo_ru.ts ru.json`` writes
their translations; ``pyside6-lupdate`` once more writes the file in its own form, and
``pyside6-lrelease`` builds the .qm. Plural messages (``%n``) take a list of forms.
"""

from __future__ import annotations

import json
import sys
import xml.etree.ElementTree as ET


def main(ts_path: str, json_path: str) -> int:
    words = json.loads(open(json_path, encoding="utf-8").read())
    tree = ET.parse(ts_path)
    missing = []
    for msg in tree.getroot().iter("message"):
        tr = msg.find("translation")
        if tr is None or tr.get("type") not in ("unfinished",):
            continue
        source = msg.findtext("source")
        if source not in words:
            missing.append(source)
            continue
        value = words[source]
        tr.attrib.pop("type", None)
        if isinstance(value, list):
            for child in list(tr):
                tr.remove(child)
            for form in value:
                ET.SubElement(tr, "numerusform").text = form
        else:
            tr.text = value
    body = ET.tostring(tree.getroot(), encoding="unicode")
    with open(ts_path, "w", encoding="utf-8") as out:  # the header lupdate writes
        out.write('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + body + "\n")
    for source in missing:
        print(f"untranslated: {source!r}", file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
