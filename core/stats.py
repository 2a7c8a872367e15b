"""Precision of an adjustment: cofactors, redundancy numbers, standardized residuals, χ² test."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

OUTLIER_W = 3.29  # two-sided normal quantile for α0 = 0.001 (SPEC §7)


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


@lru_cache(maxsize=256)
def chi2_bounds(dof: int, level: float) -> tuple[float, float]:
    """Two-sided quantiles of χ²(dof): 2·P⁻¹(dof/2, q), the regularized incomplete gamma inverted.

    ``scipy.special`` instead of ``scipy.stats`` and imported here, not at the top: scipy.stats
    costs the window half a second of start-up for two numbers.
    """
    from scipy.special import gammaincinv

    return (float(2.0 * gammaincinv(dof / 2.0, level / 2)),
            float(2.0 * gammaincinv(dof / 2.0, 1 - level / 2)))


def chi_square_test(vtpv_unit: float, dof: int, level: float = 0.05) -> ChiSquareTest | None:
    """``vtpv_unit`` is vᵀPv already divided by the a-priori variance of unit weight."""
    if dof <= 0:
        return None
    return ChiSquareTest(float(vtpv_unit), int(dof), *chi2_bounds(int(dof), level), level)


def cofactors(a: np.ndarray):
    """Q = (AᵀA)⁻¹ and the redundancy numbers r_i = 1 − (A Q Aᵀ)_ii of a whitened design."""
    n = a.T @ a
    q = np.linalg.inv(n)
    r = 1.0 - np.einsum("ij,jk,ik->i", a, q, a)
    return q, np.clip(r, 0.0, 1.0), n


def correlation(q: np.ndarray) -> np.ndarray:
    s = np.sqrt(np.diag(q))
    return q / np.outer(s, s)


def standardized(v: np.ndarray, sigma: float, r: np.ndarray) -> np.ndarray:
    """w = v / (σ √q_vv); NaN where an observation has no redundancy (it checks nothing)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(r > 1e-10, v / (sigma * np.sqrt(r)), np.nan)
