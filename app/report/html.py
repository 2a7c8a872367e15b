"""The report as one self-contained HTML page: inline CSS, plots as inline SVG, all text escaped."""

from __future__ import annotations

import re
from html import escape

from core.base import atomic

from .blocks import Figure, Heading, KeyValues, Para, Report, Table

CSS = """
body { font-family: "DejaVu Sans", "Segoe UI", Arial, sans-serif; font-size: 10pt;
       margin: 2em auto; max-width: 60em; color: #222; }
h1 { font-size: 16pt; } h2 { font-size: 13pt; margin-top: 1.6em; border-bottom: 1px solid #aaa; }
table { border-collapse: collapse; margin: 0.6em 0 1em; }
th, td { border: 1px solid #bbb; padding: 2px 6px; }
th { background: #eef; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.kv th { text-align: left; font-weight: normal; background: #f4f4f4; }
caption { text-align: left; font-weight: bold; padding: 0.3em 0; }
tr.outlier td { color: #c00; font-weight: bold; } tr.excluded td { color: #888; }
pre.formula { background: #f7f7f7; padding: 0.6em; white-space: pre-wrap; }
p.warning { color: #c00; font-weight: bold; }
figure { margin: 1em 0; } figure svg { width: 100%; height: auto; }
@media print { thead { display: table-header-group; } tr { page-break-inside: avoid; } }
"""

_SVG_START = re.compile(rb"<svg[\s>]")


def inline_svg(svg: bytes) -> str:
    """The <svg> element alone: the XML declaration and DOCTYPE are not allowed inside HTML."""
    m = _SVG_START.search(svg)
    return svg[m.start():].decode("utf-8") if m else ""


def cell_text(col, value) -> str:
    if isinstance(value, str) and col.kind != "text":
        return value  # a note in a number column ("fixed")
    try:
        return col.fmt(value)
    except (TypeError, ValueError):
        return str(value)


def table_html(t: Table) -> str:
    head = "".join(f"<th>{escape(c.header)}</th>" for c in t.columns)
    body = []
    for i, row in enumerate(t.rows):
        mark = t.marks[i] if i < len(t.marks) else ""
        cls = f' class="{mark}"' if mark else ""
        cells = "".join(
            f'<td class="num">{escape(cell_text(c, v))}</td>' if c.kind in ("num", "angle")
            else f"<td>{escape(cell_text(c, v))}</td>" for c, v in zip(t.columns, row, strict=True))
        body.append(f"<tr{cls}>{cells}</tr>")
    return (f"<table><caption>{escape(t.title)}</caption><thead><tr>{head}</tr></thead>"
            f"<tbody>{''.join(body)}</tbody></table>")


def kv_html(kv: KeyValues) -> str:
    rows = "".join(f"<tr><th>{escape(k)}</th><td>{escape(v)}</td></tr>" for k, v, _ in kv.rows)
    return f'<table class="kv"><tbody>{rows}</tbody></table>'


def render(rep: Report) -> str:
    parts = []
    for b in rep.blocks:
        if isinstance(b, Heading):
            parts.append(f"<h{b.level}>{escape(b.text)}</h{b.level}>")
        elif isinstance(b, KeyValues):
            parts.append(kv_html(b))
        elif isinstance(b, Table):
            parts.append(table_html(b))
        elif isinstance(b, Para):
            if b.kind == "formula":
                parts.append(f'<pre class="formula">{escape(b.text)}</pre>')
            else:
                cls = ' class="warning"' if b.kind == "warning" else ""
                parts.append(f"<p{cls}>{escape(b.text)}</p>")
        elif isinstance(b, Figure):
            parts.append(f"<figure>{inline_svg(b.svg)}<figcaption>{escape(b.title)}"
                         "</figcaption></figure>")
    return (f'<!DOCTYPE html>\n<html lang="{rep.lang}"><head><meta charset="utf-8">'
            f"<title>{escape(rep.title)}</title><style>{CSS}</style></head><body>\n"
            + "\n".join(parts) + "\n</body></html>\n")


def write(path, rep: Report) -> None:
    atomic.write_text(path, render(rep))
