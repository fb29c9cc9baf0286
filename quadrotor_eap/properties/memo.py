"""Per-component memo of an explicit component's evaluation, keyed on its input vector.

A Newton solve evaluates most explicit components many times at inputs equal to the last bit to
those of the previous evaluation (a group's ``solve_nonlinear`` and the residual evaluation that
follows it, a line search returning to the full step, ``compute_partials`` after ``compute``):
``benchmarks/profile_solve.py --what sweep`` counts 70-99 % of the TMS and electrical components'
``compute`` calls as repeats. For a component whose outputs are a pure function of its input
vector (no state, no discrete variables), :class:`MemoizedCompute` lets ``compute`` restore the
outputs it wrote for the same inputs, and lets ``compute`` and ``compute_partials`` share one
evaluation of the component's intermediate state (property lookups, map interpolation).

The key is the input vector's exact bytes and dtype (a complex-step evaluation never matches a real
one) together with the vector object itself (a new set-up gets new vectors, so nothing survives a
re-setup). A hit reproduces bit-identical outputs; an evaluation that raises stores nothing, so it
raises again. Nothing is attached to OpenMDAO objects: the memo lives on the component instance
(the subclass), like ``engine/_thermo.py``'s ``CachedState``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["MemoizedCompute"]


def _key(inputs):
    x = inputs.asarray()
    return inputs, x.dtype.char, x.tobytes()


def _same(a, b) -> bool:
    return a is not None and a[0] is b[0] and a[1] == b[1] and a[2] == b[2]


def _frozen(v):
    """A copy of ``v`` that later changes of the input vector cannot reach (arrays copied)."""
    if isinstance(v, np.ndarray):
        return v.copy()
    if isinstance(v, tuple):
        return tuple(_frozen(e) for e in v)
    if isinstance(v, dict):
        return {k: _frozen(e) for k, e in v.items()}
    return v


class MemoizedCompute:
    """Mixin for an ``om.ExplicitComponent`` whose outputs depend on its input vector only.

    In ``compute``::

        if self._memo_restore(inputs, outputs):
            return
        ...  # evaluate and write every output
        self._memo_save(inputs, outputs)

    and for state shared by ``compute`` and ``compute_partials``: ``st = self._memo_state(inputs,
    self._state)`` (``self._state(inputs)`` is evaluated once per distinct input vector; the
    returned arrays must not be modified in place by the caller). ``compute`` must write every
    output (the restore writes the whole output vector).
    """

    _memo_out = None
    _memo_st = None

    def _memo_restore(self, inputs, outputs) -> bool:
        """Write the outputs saved for these exact inputs; False (nothing written) if there are none."""
        m = self._memo_out
        if m is not None and _same(m[0], _key(inputs)):
            outputs.set_val(m[1])
            return True
        return False

    def _memo_save(self, inputs, outputs) -> None:
        """Remember the outputs just computed for the current inputs."""
        self._memo_out = (_key(inputs), outputs.asarray(copy=True))

    def _memo_state(self, inputs, func):
        """``func(inputs)``, evaluated once per distinct input vector (arrays copied when stored)."""
        k = _key(inputs)
        m = self._memo_st
        if m is not None and _same(m[0], k):
            return m[1]
        st = func(inputs)
        self._memo_st = (k, _frozen(st))
        return self._memo_st[1]
