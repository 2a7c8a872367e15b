"""The report's section on the combined adjustment (§14): σ0, the variance factor of each group
of observations, the residuals of the directions and the points left out. Blocks of
``content``, so PDF, HTML and XLSX agree."""

from __future__ import annotations

import math

from core.base.messages import render, text

from .blocks import Heading, KeyValues, Para, Table, columns, num


def adjustment_row(solution, lang: str) -> tuple[str, str, str]:
    """The header's row saying which adjustment was made."""
    kind = "combined" if getattr(solution, "combined", None) is not None else "separate"
    return (text("report.adjustment", lang), text(f"report.adjustment.{kind}", lang), kind)


def blocks(solution, lang: str = "en") -> list:
    """The section, or nothing for the separate adjustment."""
    info = getattr(solution, "combined", None)
    if info is None:
        return []
    fit = info.fit
    heading = text("report.combined.heading", lang)
    out: list = [Heading(heading)]
    rows = [(text("report.combined.sigma0", lang), f"{fit.sigma0:.3f} ({fit.dof})", fit.sigma0),
            (text("report.iterations", lang), str(fit.iterations), fit.iterations)]
    for name, g in info.groups().items():
        if not g["observations"]:
            continue
        vf = g["variance_factor"]
        rows.append((text(f"report.combined.group.{name}", lang),
                     text("report.combined.group_text", lang, n=g["observations"],
                          r=g["redundancy"], vf="—" if vf is None else f"{vf:.3f}"), vf))
    out.append(KeyValues(rows, sheet_prefix=heading))
    for m in info.left_out:
        out.append(Para(text("report.combined.not_adjusted", lang, why=render(m, lang)),
                        "warning"))
    for st, r in solution.images.items():
        out.append(_directions(st, r, lang))
    return out


def _directions(st: str, r, lang: str) -> Table:
    cols = columns(lang, ("report.c_point", "text"), ("report.combined.c_vl", "num", num(2)),
                   ("report.combined.c_vb", "num", num(2)), ("report.combined.c_wl", "num",
                                                              num(2)),
                   ("report.combined.c_wb", "num", num(2)))
    t = r.points
    rows, marks = [], []
    for i, name in enumerate(t.point.tolist()):
        vl = float(t.v_lambda_arcsec[i])
        if not math.isfinite(vl):
            continue
        rows.append([str(name), vl, float(t.v_beta_arcsec[i]), float(t.w_lambda[i]),
                     float(t.w_beta[i])])
        marks.append("outlier" if bool(t.outlier_direction[i]) else "")
    return Table(text("report.combined.directions", lang, station=st), cols, rows,
                 sheet=text("report.combined.sheet_directions", lang, st=st), marks=marks)
