"""Precision of an adjustment: cofactors, redundancy numbers, standardized residuals, χ² test."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from statistics import NormalDist

import numpy as np

OUTLIER_W = 3.29  # two-sided normal quantile for α0 = 0.001 (§7)


@dataclass(frozen=True)
class ChiSquareTest:
    """Global test of σ0 against the a-priori σ: T = vᵀPv / σ² ~ χ²(r), two-sided."""

    statistic: float
    dof: int
    lower: float
    upper: float
    level: float = 0.05

    @property
    def passed(self) -> bool:
        return self.lower <= self.statistic <= self.upper

    @property
    def verdict(self) -> str:
        if self.passed:
            return "accepted"
        return "sigma0 too small" if self.statistic < self.lower else "sigma0 too large"


def _gamma_p(a: float, x: float) -> float:
    """Regularized lower incomplete gamma P(a, x): series below a + 1, Lentz's continued
    fraction for Q = 1 − P above (Numerical Recipes §6.2)."""
    if x <= 0.0:
        return 0.0
    log_front = -x + a * math.log(x) - math.lgamma(a)
    if x < a + 1.0:
        term = total = 1.0 / a
        n = a
        for _ in range(10_000):
            n += 1.0
            term *= x / n
            total += term
            if abs(term) < abs(total) * 1e-17:
                break
        return total * math.exp(log_front)
    tiny = 1e-300
    b = x + 1.0 - a
    c, d = 1.0 / tiny, 1.0 / b
    h = d
    for i in range(1, 10_000):
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = tiny if abs(d) < tiny else d
        c = b + an / c
        c = tiny if abs(c) < tiny else c
        d = 1.0 / d
        step = d * c
        h *= step
        if abs(step - 1.0) < 1e-16:
            break
    return 1.0 - math.exp(log_front) * h


def chi2_quantile(q: float, dof: int) -> float:
    """x with P(χ²(dof) ≤ x) = q: Newton on P(dof/2, x/2) from the Wilson–Hilferty start,
    kept inside a bisection bracket. Pure Python, so the window need not import scipy for it."""
    k = float(dof)
    z = NormalDist().inv_cdf(q)
    x = max(k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3, 1e-300)
    lo, hi = 0.0, max(2.0 * x, k + 40.0 * math.sqrt(k) + 100.0)
    log_norm = (k / 2.0) * math.log(2.0) + math.lgamma(k / 2.0)
    for _ in range(200):
        err = _gamma_p(k / 2.0, x / 2.0) - q
        if err > 0:
            hi = x
        else:
            lo = x
        pdf = math.exp((k / 2.0 - 1.0) * math.log(x) - x / 2.0 - log_norm)
        step = err / pdf if pdf > 0 else math.inf
        new = x - step
        if not lo < new < hi:  # Newton left the bracket: bisect instead
            new = 0.5 * (lo + hi)
        if abs(new - x) <= 1e-15 * max(x, 1e-300):
            return new
        x = new
    return x


@lru_cache(maxsize=256)
def chi2_bounds(dof: int, level: float) -> tuple[float, float]:
    """Two-sided quantiles of χ²(dof) for the global test at ``level``."""
    return chi2_quantile(level / 2, dof), chi2_quantile(1 - level / 2, dof)


def chi_square_test(vtpv_unit: float, dof: int, level: float = 0.05) -> ChiSquareTest | None:
    """``vtpv_unit`` is vᵀPv already divided by the a-priori variance of unit weight."""
    if dof <= 0:
        return None
    return ChiSquareTest(float(vtpv_unit), int(dof), *chi2_bounds(int(dof), level), level)


def cofactors(a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Q = (AᵀA)⁻¹ (u, u), the redundancy numbers r_i = 1 − (A Q Aᵀ)_ii (m,) of a whitened design
    ``a`` (m, u), and the normal matrix AᵀA (u, u)."""
    n = a.T @ a
    q = np.linalg.inv(n)
    r = 1.0 - np.einsum("ij,jk,ik->i", a, q, a)
    return q, np.clip(r, 0.0, 1.0), n


def correlation(q: np.ndarray) -> np.ndarray:
    """The correlation matrix (u, u) of the cofactor matrix q (u, u)."""
    s = np.sqrt(np.diag(q))
    return q / np.outer(s, s)


def standardized(v: np.ndarray, sigma: float, r: np.ndarray) -> np.ndarray:
    """w = v / (σ √q_vv); NaN where an observation has no redundancy (it checks nothing).

    v, r: (m,) residuals and redundancy numbers; the result (m,)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(r > 1e-10, v / (sigma * np.sqrt(r)), np.nan)
