"""Interior orientation of a scanned plate: pixels (u, v) ↔ plate millimetres (x, z) (§9).

Pixel frame: u along the row to the right, v down the columns, (0, 0) the centre of the top-left
pixel. Plate frame: x right, z up, mm from the principal point. Every model is a plane projective
map, so one 3×3 matrix ``H`` with (x, z, 1) ~ H·(u, v, 1) serves all of them for the maps, their
inverses and Jacobians; the models differ only in how ``H`` is found:

* ``pitch``: a known pixel pitch p and principal point (u0, v0): x = (u − u0)·p, z = (v0 − v)·p;
* ``similarity`` (4 parameters, ≥ 2 marks), ``affine`` (6, ≥ 3), ``projective`` (8, ≥ 4): least
  squares on the residuals at the fiducial marks, v = computed − calibrated, in mm. The first two
  are linear in their parameters, so the linear solution is the rigorous one; the projective map
  is not, so the linear DLT only starts a Gauss–Newton iteration on the true residuals.

Input errors (too few marks, a mark measured twice, a missing pitch) raise ``InteriorError``
subclasses; geometry that does not determine the map (marks on a line) is a result with a status.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from core.base.errors import PhotoTheoError
from core.base.messages import msg, term
from core.base.vocab import Interior
from core.photo.adjust import CONVERGED, NOT_CONVERGED, SINGULAR

MODELS: tuple[Interior, ...] = tuple(Interior)
PARAMETERS = {"pitch": 0, "similarity": 4, "affine": 6, "projective": 8}
MIN_MARKS = {"pitch": 0, "similarity": 2, "affine": 3, "projective": 4}
MAX_ITER = 50
TOL = 1e-12  # relative step of the projective iteration (the parameters are normalised)
COND_LIMIT = 1e12
LINE_LIMIT = 0.01  # marks on a plate are spread in both directions, never this close


class InteriorError(PhotoTheoError, ValueError):
    """An interior orientation that cannot be computed from what was given."""


class TooFewMarksError(InteriorError):
    """Fewer measured fiducial marks than the model needs."""


class DuplicateMarkError(InteriorError):
    """The same fiducial mark measured twice."""


@dataclass(frozen=True)
class Fiducial:
    """One fiducial mark: its calibrated plate coordinates (mm) and, once measured, its pixel
    position on the scan (``None`` while not measured)."""

    name: str
    x_mm: float
    z_mm: float
    u_px: float | None = None
    v_px: float | None = None

    @property
    def measured(self) -> bool:
        return (self.u_px is not None and self.v_px is not None
                and math.isfinite(self.u_px) and math.isfinite(self.v_px))


@dataclass
class InteriorResult:
    """A fitted interior orientation, like scipy's OptimizeResult: ``success``, ``status``,
    ``message``; ``H`` maps (u, v, 1) to (x, z, 1) up to scale.

    Residuals are computed − calibrated at the measured marks, in µm (``names`` in that order);
    ``sigma0_um = sqrt(vᵀv / dof)`` (NaN when dof = 0); ``dof`` = 2·marks − parameters
    (``redundancy`` is the same number). For ``affine`` the scale change of the axes against the
    nominal pitch (``pixel_mm``, else against their mean), in ppm, and the non-orthogonality:
    the angle between the scan's +u and −v axes as the plate sees them, less 90°, in degrees.
    """

    model: str
    status: int
    message: str
    H: np.ndarray = field(default_factory=lambda: np.full((3, 3), np.nan))
    parameters: np.ndarray = field(default_factory=lambda: np.zeros(0))
    names: list[str] = field(default_factory=list)
    residuals_um: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    sigma0_um: float = math.nan
    dof: int = 0
    iterations: int = 0
    pixel_mm: float | None = None
    scale_x_ppm: float = math.nan
    scale_z_ppm: float = math.nan
    scale_reference: str = ""  # "pixel_mm" or "mean": what the ppm are counted against
    non_orthogonality_deg: float = math.nan
    rotation_deg: float = math.nan  # of the plate's x axis against the scan's u axis

    @property
    def success(self) -> bool:
        return self.status == CONVERGED

    @property
    def redundancy(self) -> int:
        return self.dof

    @property
    def n_marks(self) -> int:
        return len(self.names)

    def _check(self) -> None:
        if not self.success:
            raise InteriorError(msg("interior.failed", model=term("interior", self.model),
                                    reason=self.message))

    def to_mm(self, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """(x, z) in mm of pixel positions (u, v); arrays of any one shape, the results too."""
        self._check()
        return _apply(self.H, u, v)

    def to_px(self, x: ArrayLike, z: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """(u, v) in px of plate positions (x, z) in mm: the inverse map (shapes as to_mm)."""
        self._check()
        return _apply(np.linalg.inv(self.H), x, z)

    def jacobian(self, u: ArrayLike, v: ArrayLike) -> np.ndarray:
        """∂(x, z)/∂(u, v) at n points (u, v) of any shape: shape (n, 2, 2), rows x, z, columns
        u, v (mm/px)."""
        self._check()
        return _jacobian(self.H, u, v)

    def jacobian_px(self, x: ArrayLike, z: ArrayLike) -> np.ndarray:
        """∂(u, v)/∂(x, z) at plate positions (x, z): shape (n, 2, 2) (px/mm); it carries a
        covariance in mm into px: Σ_px = J Σ_mm Jᵀ."""
        self._check()
        return _jacobian(np.linalg.inv(self.H), x, z)


def _apply(h: np.ndarray, a: ArrayLike, b: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    w = h[2, 0] * a + h[2, 1] * b + h[2, 2]
    return (h[0, 0] * a + h[0, 1] * b + h[0, 2]) / w, (h[1, 0] * a + h[1, 1] * b + h[1, 2]) / w


def _jacobian(h: np.ndarray, a: ArrayLike, b: ArrayLike) -> np.ndarray:
    a = np.atleast_1d(np.asarray(a, dtype=float)).ravel()
    b = np.atleast_1d(np.asarray(b, dtype=float)).ravel()
    w = h[2, 0] * a + h[2, 1] * b + h[2, 2]
    p = (h[0, 0] * a + h[0, 1] * b + h[0, 2]) / w
    q = (h[1, 0] * a + h[1, 1] * b + h[1, 2]) / w
    j = np.empty((len(a), 2, 2))
    j[:, 0, 0] = (h[0, 0] - p * h[2, 0]) / w
    j[:, 0, 1] = (h[0, 1] - p * h[2, 1]) / w
    j[:, 1, 0] = (h[1, 0] - q * h[2, 0]) / w
    j[:, 1, 1] = (h[1, 1] - q * h[2, 1]) / w
    return j


def _marks(fiducials: Iterable[Fiducial]) -> tuple[list[str], np.ndarray]:
    """Names and (n, 4) arrays x, z, u, v of the measured marks; named errors for bad ones."""
    names, rows, seen = [], [], set()
    for f in fiducials:
        name = str(f.name).strip()
        if not f.measured:
            continue  # a calibrated mark not yet found on the scan
        if name in seen:
            raise DuplicateMarkError(msg("interior.repeated_mark", name=name))
        seen.add(name)
        row = [float(f.x_mm), float(f.z_mm), float(f.u_px), float(f.v_px)]  # type: ignore[arg-type]  # measured: not None
        if not all(math.isfinite(c) for c in row):
            raise InteriorError(msg("interior.mark_not_finite", name=name))
        names.append(name)
        rows.append(row)
    return names, np.array(rows, dtype=float).reshape(-1, 4)


def _normaliser(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Shift to the centroid and scale to unit RMS distance: conditions the projective fit."""
    ca, cb = a.mean(), b.mean()
    s = math.sqrt(((a - ca) ** 2 + (b - cb) ** 2).mean()) or 1.0
    return np.array([[1 / s, 0, -ca / s], [0, 1 / s, -cb / s], [0, 0, 1.0]])


def fit_interior(model: str, fiducials: Iterable[Fiducial] = (), pixel_mm: float | None = None,
                 principal_px: Sequence[float] | None = None) -> InteriorResult:
    """The interior orientation ``model`` from ``fiducials`` (``Fiducial``s; unmeasured ones are
    left out) or, for ``pitch``, from ``pixel_mm`` and ``principal_px`` = (u0, v0).

    Raises ``TooFewMarksError``, ``DuplicateMarkError`` or ``InteriorError`` for input that
    cannot give the model (never a silent fallback to a simpler one).
    """
    if model not in MODELS:
        raise InteriorError(msg("interior.model", choices=", ".join(MODELS), model=model))
    if pixel_mm is not None and not (isinstance(pixel_mm, (int, float)) and math.isfinite(pixel_mm)
                                     and pixel_mm > 0):
        raise InteriorError(msg("interior.pitch_value", pitch=pixel_mm))
    names, m = _marks(fiducials)
    if model == Interior.PITCH:
        if pixel_mm is None or principal_px is None:
            raise InteriorError(msg("interior.pitch_needs"))
        u0, v0 = (float(c) for c in principal_px)
        if not (math.isfinite(u0) and math.isfinite(v0)):
            raise InteriorError(msg("interior.principal"))
        p = float(pixel_mm)
        h = np.array([[p, 0.0, -u0 * p], [0.0, -p, v0 * p], [0.0, 0.0, 1.0]])
        return _finish(model, h, np.array([p, u0, v0]), names, m, 0, pixel_mm)
    need = MIN_MARKS[model]
    if len(names) < need:
        raise TooFewMarksError(msg("interior.too_few", model=term("interior", model), need=need,
                                   count=len(names)))
    if model != Interior.SIMILARITY and _on_a_line(m[:, 2], m[:, 3]):
        return InteriorResult(model, SINGULAR, msg("interior.on_a_line"), names=names)
    if model in (Interior.SIMILARITY, Interior.AFFINE):
        return _fit_linear(model, names, m, pixel_mm)
    x, z, u, v = m.T
    return _fit_projective(names, x, z, u, v, pixel_mm)


def _fit_linear(model: str, names: list[str], m: np.ndarray,
                pixel_mm: float | None) -> InteriorResult:
    x, z, u, v = m.T
    n = len(x)
    # Centred pixel coordinates keep the normal matrix well conditioned (u, v are thousands).
    cu, cv = u.mean(), v.mean()
    du, dv = u - cu, v - cv
    s = math.sqrt((du ** 2 + dv ** 2).mean()) or 1.0
    du, dv = du / s, dv / s
    one, zero = np.ones(n), np.zeros(n)
    # Rows x, then rows z. Similarity: x = a u + b v + tx, z = b u − a v + tz, a rotation and
    # one scale of (u, −v).
    if model == Interior.SIMILARITY:
        a = np.concatenate([np.column_stack([du, dv, one, zero]),
                            np.column_stack([-dv, du, zero, one])])
    else:
        a = np.concatenate([np.column_stack([du, dv, one, zero, zero, zero]),
                            np.column_stack([zero, zero, zero, du, dv, one])])
    obs = np.concatenate([x, z])
    if _singular(a):
        return InteriorResult(model, SINGULAR, msg("interior.undetermined"), names=names)
    p, *_ = np.linalg.lstsq(a, obs, rcond=None)
    if model == Interior.SIMILARITY:
        ha = np.array([[p[0], p[1], p[2]], [p[1], -p[0], p[3]], [0, 0, 1.0]])
    else:
        ha = np.array([[p[0], p[1], p[2]], [p[3], p[4], p[5]], [0, 0, 1.0]])
    t = np.array([[1 / s, 0, -cu / s], [0, 1 / s, -cv / s], [0, 0, 1.0]])
    h = ha @ t
    params = (np.array([h[0, 0], h[0, 1], h[0, 2], h[1, 2]]) if model == Interior.SIMILARITY
              else h[:2].ravel().copy())
    return _finish(model, h, params, names, m, PARAMETERS[model], pixel_mm)


def _on_a_line(u: np.ndarray, v: np.ndarray) -> bool:
    """Marks whose spread across their main line is below 1 % of the spread along it."""
    sv = np.linalg.svd(np.column_stack([u - u.mean(), v - v.mean()]), compute_uv=False)
    return not sv[-1] > LINE_LIMIT * sv[0]


def _singular(a: np.ndarray) -> bool:
    sv = np.linalg.svd(a, compute_uv=False)
    return not (sv[-1] > 0 and sv[0] / sv[-1] < COND_LIMIT)


def _fit_projective(names: list[str], x: np.ndarray, z: np.ndarray, u: np.ndarray, v: np.ndarray,
                    pixel_mm: float | None) -> InteriorResult:
    tp = _normaliser(u, v)  # px → normalised
    tm = _normaliser(x, z)  # mm → normalised (a uniform scale: the least-squares solution is kept)
    un, vn = _apply(tp, u, v)
    xn, zn = _apply(tm, x, z)
    n = len(x)
    # DLT start: x (h7 u + h8 v + 1) = h1 u + h2 v + h3, likewise z — linear in h.
    one, zero = np.ones(n), np.zeros(n)
    a = np.concatenate([
        np.column_stack([un, vn, one, zero, zero, zero, -xn * un, -xn * vn]),
        np.column_stack([zero, zero, zero, un, vn, one, -zn * un, -zn * vn])])
    if _singular(a):
        return InteriorResult("projective", SINGULAR, msg("interior.undetermined_projective"),
                              names=names)
    h, *_ = np.linalg.lstsq(a, np.concatenate([xn, zn]), rcond=None)
    it, ok = 0, False
    for it in range(1, MAX_ITER + 1):  # Gauss–Newton on the true residuals (computed − calibrated)
        w = h[6] * un + h[7] * vn + 1.0
        px = (h[0] * un + h[1] * vn + h[2]) / w
        pz = (h[3] * un + h[4] * vn + h[5]) / w
        j = np.concatenate([
            np.column_stack([un / w, vn / w, one / w, zero, zero, zero, -px * un / w,
                             -px * vn / w]),
            np.column_stack([zero, zero, zero, un / w, vn / w, one / w, -pz * un / w,
                             -pz * vn / w])])
        r = np.concatenate([px - xn, pz - zn])
        if _singular(j):
            return InteriorResult("projective", SINGULAR, msg("interior.singular_projective"),
                                  names=names, iterations=it)
        dh, *_ = np.linalg.lstsq(j, -r, rcond=None)
        h = h + dh
        if np.abs(dh).max() < TOL * (1.0 + np.abs(h).max()):
            ok = True
            break
    hn = np.array([[h[0], h[1], h[2]], [h[3], h[4], h[5]], [h[6], h[7], 1.0]])
    hm = np.linalg.inv(tm) @ hn @ tp
    hm = hm / hm[2, 2]
    m = np.column_stack([x, z, u, v])
    res = _finish("projective", hm, hm.ravel()[:8].copy(), names, m, 8, pixel_mm, it)
    if not ok:
        res.status, res.message = NOT_CONVERGED, msg("interior.not_converged", n=it)
    return res


def _finish(model: str, h: np.ndarray, params: np.ndarray, names: list[str], m: np.ndarray,
            u_count: int, pixel_mm: float | None, iterations: int = 0) -> InteriorResult:
    x, z, u, v = m.T
    xc, zc = _apply(h, u, v)
    resid = np.column_stack([xc - x, zc - z]) * 1000.0
    dof = 2 * len(names) - u_count
    vtv = float((resid ** 2).sum())
    sigma0 = math.sqrt(vtv / dof) if dof > 0 else math.nan
    said = (msg("interior.fitted", model=term("interior", model), marks=len(names), dof=dof)
            if u_count else msg("interior.given", pitch=float(params[0]), marks=len(names)))
    res = InteriorResult(model, CONVERGED, said, h, params, names, resid,
                         sigma0, dof, iterations, pixel_mm)
    # Axes of the scan as the plate sees them: the images of +u and of −v (z runs up).
    ex, ez = h[:2, 0], -h[:2, 1]
    sx, sz = math.hypot(*ex), math.hypot(*ez)
    res.rotation_deg = math.degrees(math.atan2(ex[1], ex[0]))
    if model == Interior.AFFINE:
        ref = float(pixel_mm) if pixel_mm else math.sqrt(sx * sz)
        res.scale_reference = "pixel_mm" if pixel_mm else "mean"
        res.scale_x_ppm = (sx / ref - 1.0) * 1e6
        res.scale_z_ppm = (sz / ref - 1.0) * 1e6
        cos = float(ex @ ez) / (sx * sz)
        res.non_orthogonality_deg = math.degrees(math.acos(max(-1.0, min(1.0, cos)))) - 90.0
    return res
