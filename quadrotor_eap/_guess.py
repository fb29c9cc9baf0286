"""Keep a converged solution when nothing changed: the computed initial guesses of the Newton groups
(``guess_nonlinear``) are estimates from the inputs; re-applying one when the inputs equal those of
the previous solve would throw the converged state away and cost a full Newton solve again."""
from __future__ import annotations

import numpy as np

__all__ = ["inputs_unchanged", "forget"]

_ATTR = "_qe_guess_inputs"


def inputs_unchanged(system, inputs) -> bool:
    """True when every input of ``system`` equals its value at the previous guess call (the outputs
    then hold that solve's solution). Records the current inputs for the next call."""
    if hasattr(inputs, "asarray"):
        cur = np.array(np.real(inputs.asarray()), dtype=float, copy=True)
    else:   # a plain mapping (direct calls in tests)
        cur = np.concatenate([np.real(np.ravel(v)).astype(float) for v in inputs.values()]) if inputs else np.zeros(0)
    prev = getattr(system, _ATTR, None)
    setattr(system, _ATTR, cur)
    return prev is not None and prev.shape == cur.shape and bool(np.array_equal(prev, cur))


def forget(problem) -> None:
    """Invalidate the recorded inputs of every system (call after restoring a cold initial state)."""
    for s in problem.model.system_iter(recurse=True, include_self=True):
        if hasattr(s, _ATTR):
            delattr(s, _ATTR)
