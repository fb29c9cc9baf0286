"""Line searches that do not re-evaluate residuals they already have (same steps, fewer evaluations).

OpenMDAO's line searches evaluate the whole group's residuals at the start of every Newton step,
although Newton has just evaluated them at that very point (after its sub-solves), and
``BoundsEnforceLS`` evaluates them twice per step only to record norms: the bound enforcement itself
is geometric. In this model those evaluations were about a quarter of a solve (profile:
``benchmarks/profile_solve.py``). The two classes below take the same steps:

- :class:`BoundsEnforceOnly` adds the Newton step and enforces the bounds, nothing else (the norms
  of the step are not recorded; Newton evaluates the residuals at the new point itself);
- :class:`ArmijoGoldsteinNoReeval` uses Newton's current residual norm as the line search's
  starting value instead of evaluating it again; the backtracking is ArmijoGoldsteinLS's own.

:func:`lean_linesearches` puts them in place of the stock ones on every Newton solver of a group
(``QuadrotorSystem.configure``), keeping their options. The iterates are bit-for-bit those of the
stock line searches: only evaluations whose results were already in the residual vector are left
out. (They override OpenMDAO's ``_solve`` / ``_iter_initialize`` hooks, as ``sweep.SweepDriver``
does for the DOE driver; written against OpenMDAO 3.35-3.45.)
"""
from __future__ import annotations

import openmdao.api as om
from openmdao.core.analysis_error import AnalysisError

__all__ = ["BoundsEnforceOnly", "ArmijoGoldsteinNoReeval", "lean_linesearches"]


class BoundsEnforceOnly(om.BoundsEnforceLS):
    """``BoundsEnforceLS`` without the two residual evaluations it makes to record the step's norms
    (the step and the bound enforcement are the same)."""

    def _solve(self):
        self._iter_count = 0
        system = self._system()
        u = system._outputs
        du = system._doutputs
        u += du
        if system._has_bounds:
            self._enforce_bounds(step=du, alpha=1.0)


class ArmijoGoldsteinNoReeval(om.ArmijoGoldsteinLS):
    """``ArmijoGoldsteinLS`` whose starting norm is the residual norm Newton has just computed at the
    same point (the stock one evaluates the residuals again first); otherwise the same."""

    def _iter_initialize(self):
        system = self._system()
        self.alpha = alpha = self.options["alpha"]
        u = system._outputs
        du = system._doutputs
        phi0 = self._line_search_objective()       # residuals are current: Newton's last evaluation
        if phi0 == 0.0:
            phi0 = 1.0
        self._phi0 = phi0
        self._dir_derivative = -phi0
        u.add_scal_vec(alpha, du)
        self._enforce_bounds(step=du, alpha=alpha)
        try:
            cache = self._solver_info.save_cache()
            self._run_apply()
            phi = self._line_search_objective()
        except AnalysisError as err:
            self._solver_info.restore_cache(cache)
            if self.options["retry_on_analysis_error"]:
                self._analysis_error_raised = True
            else:
                raise err
            phi = float("nan")
        return phi


_REPLACE = ((om.ArmijoGoldsteinLS, ArmijoGoldsteinNoReeval), (om.BoundsEnforceLS, BoundsEnforceOnly))


def lean_linesearches(group: om.Group) -> int:
    """Replace the stock line search of every Newton solver in ``group`` (recursively, itself
    included) by its lean twin above, with the same options; returns how many were replaced. Call
    after the subsystems are set up (``configure``)."""
    n = 0
    for s in group.system_iter(include_self=True, recurse=True, typ=om.Group):
        ns = s.nonlinear_solver
        ls = getattr(ns, "linesearch", None) if isinstance(ns, om.NewtonSolver) else None
        if ls is None:
            continue
        for stock, lean in _REPLACE:
            if type(ls) is stock:
                new = lean()
                for k in ls.options:
                    if k in new.options:
                        new.options[k] = ls.options[k]
                ns.linesearch = new
                n += 1
                break
    return n
