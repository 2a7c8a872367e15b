"""The scanned plate's part of the report (§9): the interior orientation with its residuals
at the fiducial marks, and the predicted positions of the points not yet measured."""

from __future__ import annotations

import math
from typing import Any

from .content import Column, KeyValues, Table, num


def plate_blocks(r, st_name: str, s: dict) -> list:
    """Blocks for one solved image ``r`` (an ``ImageResult``); none without a plate."""
    blocks: list = []
    rows: list[Any]  # key-value rows (KeyValues), then table rows (Table)
    ior = r.interior
    if ior is not None:
        s0 = ior.sigma0_um
        rows = [(s["io_model"], s.get(f"io_{ior.model}", ior.model), ior.model),
                (s["io_sigma0"], "—" if not math.isfinite(s0) else
                 f"{s0:.1f} {s['um']} ({ior.dof})", s0 if math.isfinite(s0) else None),
                (s["io_marks"], str(ior.n_marks), ior.n_marks)]
        if ior.model == "affine":
            rows += [(s["io_scale"], f"{ior.scale_x_ppm:+.0f}, {ior.scale_z_ppm:+.0f}",
                      ior.scale_x_ppm),
                     (s["io_nonorth"], f"{ior.non_orthogonality_deg * 3600:+.1f}″",
                      ior.non_orthogonality_deg * 3600)]
        blocks.append(KeyValues(rows, sheet_prefix=r.station))
        if ior.n_marks:
            cols = [Column(s["io_mark"], "text"), Column(s["c_vx"], "num", num(1)),
                    Column(s["c_vz"], "num", num(1))]
            marks = [[n, float(vx), float(vz)] for n, (vx, vz)
                     in zip(ior.names, ior.residuals_um, strict=True)]
            blocks.append(Table(s["io_title"].format(image=st_name), cols, marks,
                                sheet=s["sheet_io"].format(st=r.station)))
    p = r.points
    if "measured" in p and not p["measured"].all():
        cols = [Column(s["c_point"], "text"), Column(s["c_x0"], "num", num(4)),
                Column(s["c_z0"], "num", num(4)), Column(s["c_sx0"], "num", num(1)),
                Column(s["c_sz0"], "num", num(1))]
        px = ior is not None and "u0" in p
        if px:
            cols += [Column(s["c_u0"], "num", num(1)), Column(s["c_v0"], "num", num(1)),
                     Column(s["c_ell"], "num", num(2)), Column(s["c_ell_b"], "num", num(2)),
                     Column(s["c_ell_angle"], "num", num(1))]
        rows = []
        for rec in p[~p["measured"]].to_dict("records"):
            row = [str(rec["point"]), rec["x0"], rec["z0"], rec["sigma_x0"] * 1000,
                   rec["sigma_z0"] * 1000]
            if px:
                row += [rec["u0"], rec["v0"], rec["ellipse_a_px"], rec["ellipse_b_px"],
                        rec["ellipse_angle_deg"]]
            rows.append(row)
        blocks.append(Table(s["predicted"].format(image=st_name), cols, rows,
                            sheet=s["sheet_predicted"].format(st=r.station)))
    return blocks
