"""The object points in the command line's summary: stations and the coordinate catalogue."""

from __future__ import annotations

import math

from core.base.vocab import POINT_OK


def _m(v, width=11, digits=3) -> str:
    return f"{v:{width}.{digits}f}" if v is not None and math.isfinite(v) else f"{'—':>{width}}"


def objects_summary(result) -> list[str]:
    st = result.stations
    lines = ["Object points (§10): E, N, H in metres, σ with the orientation's covariance",
             f"  stations  L {_m(st.L[0])} {_m(st.L[1])} {_m(st.L[2])}",
             f"            R {_m(st.R[0])} {_m(st.R[1])} {_m(st.R[2])}   base {st.base:.3f} m, "
             f"curvature {'on, k = ' + format(st.k, 'g') if st.curvature else 'off'}"]
    if result.message:
        lines.append(f"  {result.message}")
    lines.append(f"  {'point':>8} {'kind':>7} {'E':>11} {'N':>11} {'H':>11} {'σE':>7} {'σN':>7} "
                 f"{'σH':>7} {'γ°':>6} {'theod. d':>9}")
    for r in result.points.records():
        if r["status"] != POINT_OK:
            lines.append(f"  {str(r['point']):>8} {r['kind']:>7}  {r['message']}")
            continue
        lines.append(f"  {str(r['point']):>8} {r['kind']:>7} {_m(r['E'])} {_m(r['N'])} "
                     f"{_m(r['H'])} {_m(r['sigma_E'], 7)} {_m(r['sigma_N'], 7)} "
                     f"{_m(r['sigma_H'], 7)} {_m(r['gamma_deg'], 6, 2)} "
                     f"{_m(r['theo_d_m'], 9)}")
    return lines
