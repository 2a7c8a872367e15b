"""The readable text summary that ``phototheo solve`` prints by default."""

from __future__ import annotations

import math

from core import __version__
from core.angles import format_angle, format_dms

_NAMES = {"L": "left", "R": "right"}


def _um(v: float) -> str:
    return "—" if not math.isfinite(v) else f"{v * 1000:7.1f}"


def _w(v: float) -> str:
    return "   —" if not math.isfinite(v) else f"{v:5.2f}"


def _sigma(v) -> str:
    return "fixed" if v is None else ("—" if not math.isfinite(v) else f"± {v:.1f}″")


def image_summary(r, unit: str = "dms") -> list[str]:
    lines = [f"Image {r.station} ({_NAMES.get(r.station, r.station)}), f = {r.f:.3f} mm: "
             f"{r.message}"]
    if not math.isfinite(r.alpha_deg):
        return lines
    for key, sym in (("alpha", "α"), ("omega", "ω"), ("kappa", "κ")):
        val = getattr(r, f"{key}_deg")
        shown = format_dms(val) if unit == "dms" else format_angle(val, unit)
        lines.append(f"  {sym} = {shown:>16}  {_sigma(r.sigma_arcsec.get(key))}")
    lines.append(f"  σ0 = {r.sigma0_mm * 1000:.1f} µm (a priori {r.sigma_apriori_mm * 1000:.1f} µm)"
                 f", dof {r.dof}, condition {r.cond:.3g}")
    if r.chi2 is not None:
        c = r.chi2
        lines.append(f"  global χ² test: {c.verdict} (T = {c.statistic:.2f}, "
                     f"{1 - c.level:.0%} range {c.lower:.2f} … {c.upper:.2f})")
    head = (f"  {'point':>8} {'x mm':>9} {'z mm':>9} {'x° mm':>9} {'z° mm':>9} "
            f"{'v_x µm':>7} {'v_z µm':>7} {'w_x':>5} {'w_z':>5}")
    lines.append(head)
    for p in r.points.to_dict("records"):
        flag = "  OUTLIER" if p["outlier"] else ("  (not used)" if not p["used"] else "")
        x0 = "—" if not math.isfinite(p["x0"]) else f"{p['x0']:9.4f}"
        z0 = "—" if not math.isfinite(p["z0"]) else f"{p['z0']:9.4f}"
        lines.append(f"  {str(p['point']):>8} {p['x']:9.4f} {p['z']:9.4f} {x0:>9} {z0:>9} "
                     f"{_um(p['v_x'])} {_um(p['v_z'])} {_w(p['w_x'])} {_w(p['w_z'])}{flag}")
    out = r.outliers
    lines.append(f"  outliers (|w| > 3.29): {', '.join(out) if out else 'none'}")
    return lines


def summary(fb, sol, source: str = "") -> str:
    unit = fb.settings.angle_unit
    frame = sol.frame + (f" (base azimuth {format_dms(sol.base_azimuth)})"
                         if sol.frame == "base" else "")
    lines = [f"PhotoTheo {__version__} — {source or fb.meta.get('name', '')}",
             f"model: {sol.model}, frame: {frame}"]
    if fb.meta.get("name") and source:
        lines.append(f"project: {fb.meta['name']}")
    for p in sol.skipped:
        lines.append(f"skipped: {p}")
    for r in sol.images.values():
        lines.append("")
        lines.extend(image_summary(r, unit))
    if len(sol.parallax):
        lines += ["", "Longitudinal parallaxes p = x_L − x_R",
                  f"  {'point':>8} {'p mm':>9} {'p° mm':>9} {'v_p µm':>7}"]
        for p in sol.parallax.to_dict("records"):
            p0 = "—" if not math.isfinite(p["p0"]) else f"{p['p0']:9.4f}"
            lines.append(f"  {str(p['point']):>8} {p['p']:9.4f} {p0:>9} {_um(p['v_p'])}")
    return "\n".join(lines)
