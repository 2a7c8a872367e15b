"""What the plate view draws over a scan, as plain data (pixels, §9: u right, v down).

The view knows nothing of field books or solutions: the window turns those into these lists, so
the widget can be tested and reused without the core's plate model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Mark:
    """A measured point or a fiducial mark at (u, v) px; ``kind`` "point", "matched" (a point
    found by matching, not yet accepted) or "fiducial"."""

    name: str
    u: float
    v: float
    kind: str = "point"


@dataclass(frozen=True)
class Prediction:
    """Predicted position (u°, v°) px with its covariance (px²)."""

    name: str
    u: float
    v: float
    cov_uu: float = 0.0
    cov_uv: float = 0.0
    cov_vv: float = 0.0

    @classmethod
    def from_ellipse(cls, name: str, u: float, v: float, a: float, b: float,
                     angle_deg: float) -> Prediction:
        """From 1σ semi-axes a, b (px) and the angle of a from +u towards +v."""
        t = math.radians(angle_deg)
        c, s = math.cos(t), math.sin(t)
        a2, b2 = (a * a, b * b) if math.isfinite(a) and math.isfinite(b) else (0.0, 0.0)
        return cls(name, u, v, a2 * c * c + b2 * s * s, (a2 - b2) * c * s,
                   a2 * s * s + b2 * c * c)

    def ellipse(self) -> tuple[float, float, float]:
        """1σ semi-axes (a ≥ b, px) and the angle of a from the u axis (degrees, towards +v)."""
        a, b, c = self.cov_uu, self.cov_uv, self.cov_vv
        mean, diff = (a + c) / 2, math.hypot((a - c) / 2, b)
        big, small = mean + diff, max(mean - diff, 0.0)
        angle = 0.5 * math.degrees(math.atan2(2 * b, a - c)) if (b or a != c) else 0.0
        return math.sqrt(max(big, 0.0)), math.sqrt(small), angle


@dataclass(frozen=True)
class Residual:
    """A residual vector at a measured point: from (u, v), (du, dv) px (computed − measured)."""

    name: str
    u: float
    v: float
    du: float
    dv: float
