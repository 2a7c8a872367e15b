"""A field book run through every layer: its observations (§7–§9), the orientation of its
images, the object points when both stations are known (§10) and the combined adjustment when
the book asks for it (§14). The one place that knows the order of the steps.
"""

from __future__ import annotations

from core.base.errors import FieldBookError, Problem
from core.base.vocab import Adjustment
from core.book.fieldbook import FieldBook
from core.run.combined_result import solve_combined
from core.solve.objects import object_points
from core.solve.solver import Solution, solve


def solve_fieldbook(fb: FieldBook) -> Solution:
    """Everything a field book gives: the orientation (§7), the object points when both
    stations are known (§10), and the combined adjustment when the book asks for it (§14).

    Parameters
    ----------
    fb : FieldBook
        The book as read (``core.run.io.load``) or built; rows with problems are left out.

    Returns
    -------
    Solution
        As ``solve``, with ``objects`` (an ``ObjectResult`` or None) and ``combined``;
        ``skipped`` lists every row left out with its problem, and the reason when the
        combined adjustment could not be made (the separate solution then stands).
    """
    obs, problems = fb.observations()
    sol = solve(obs, fb.settings, problems)
    sol.objects = object_points(fb, sol, obs)  # §10, with the orientation in one go
    if fb.settings.adjustment == Adjustment.COMBINED and sol.success:
        try:
            sol = solve_combined(fb, obs, sol)  # §14, started from the separate solution
        except FieldBookError as exc:  # the separate solution stands, with the reason why
            sol.skipped.append(Problem("", -1, "", "adjustment", "combined", exc.args[0]))
    return sol
