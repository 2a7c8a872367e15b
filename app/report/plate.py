"""The scanned plate's part of the report (§9): the interior orientation with its residuals
at the fiducial marks, and the predicted positions of the points not yet measured."""

from __future__ import annotations

import math
from typing import Any

from core.base.messages import text
from core.base.vocab import Interior

from .blocks import KeyValues, Table, columns, num
from .strings import named


def plate_blocks(r, st_name: str, lang: str) -> list:
    """Blocks for one solved image ``r`` (an ``ImageResult``); none without a plate."""
    blocks: list = []
    rows: list[Any]  # key-value rows (KeyValues), then table rows (Table)
    ior = r.interior
    if ior is not None:
        s0 = ior.sigma0_um
        um = text("report.um", lang)
        rows = [(text("report.io_model", lang), named("report.interior", ior.model, lang),
                 ior.model),
                (text("report.io_sigma0", lang), "—" if not math.isfinite(s0) else
                 f"{s0:.1f} {um} ({ior.dof})", s0 if math.isfinite(s0) else None),
                (text("report.io_marks", lang), str(ior.n_marks), ior.n_marks)]
        if ior.model == Interior.AFFINE:
            rows += [(text("report.io_scale", lang),
                      f"{ior.scale_x_ppm:+.0f}, {ior.scale_z_ppm:+.0f}", ior.scale_x_ppm),
                     (text("report.io_nonorth", lang),
                      f"{ior.non_orthogonality_deg * 3600:+.1f}″",
                      ior.non_orthogonality_deg * 3600)]
        blocks.append(KeyValues(rows, sheet_prefix=r.station))
        if ior.n_marks:
            cols = columns(lang, ("report.io_mark", "text"), ("report.c_vx", "num", num(1)),
                           ("report.c_vz", "num", num(1)))
            marks = [[n, float(vx), float(vz)] for n, (vx, vz)
                     in zip(ior.names, ior.residuals_um, strict=True)]
            blocks.append(Table(text("report.io_title", lang, image=st_name), cols, marks,
                                sheet=text("report.sheet_io", lang, st=r.station)))
    p = r.points
    if not p.measured.all():
        cols = columns(lang, ("report.c_point", "text"), ("report.c_x0", "num", num(4)),
                       ("report.c_z0", "num", num(4)), ("report.c_sx0", "num", num(1)),
                       ("report.c_sz0", "num", num(1)))
        px = ior is not None and p.u0 is not None
        if px:
            cols += columns(lang, ("report.c_u0", "num", num(1)), ("report.c_v0", "num", num(1)),
                            ("report.c_ell", "num", num(2)), ("report.c_ell_b", "num", num(2)),
                            ("report.c_ell_angle", "num", num(1)))
        rows = []
        for rec in p.take(~p.measured).records():
            row = [str(rec["point"]), rec["x0"], rec["z0"], rec["sigma_x0"] * 1000,
                   rec["sigma_z0"] * 1000]
            if px:
                row += [rec["u0"], rec["v0"], rec["ellipse_a_px"], rec["ellipse_b_px"],
                        rec["ellipse_angle_deg"]]
            rows.append(row)
        blocks.append(Table(text("report.predicted", lang, image=st_name), cols, rows,
                            sheet=text("report.sheet_predicted", lang, st=r.station)))
    return blocks
