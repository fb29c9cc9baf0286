"""Keep a converged solution when nothing changed: the computed initial guesses of the Newton groups
(``guess_nonlinear``) are estimates from the inputs; re-applying one when the inputs equal those of
the previous solve would throw the converged state away and cost a full Newton solve again.

Only a group's *external* inputs count (those whose source lies outside the group): the inputs
connected inside the group follow its own state, which the guess is about to set, and at the time
of the guess call they hold whatever the previous transfer left. Equality is up to round-off
(``UNCHANGED_RTOL``): an upstream Newton that re-converges to the last bit of another iterate must
not make a converged group throw its state away."""

from __future__ import annotations

import weakref
from collections import OrderedDict

import numpy as np
import openmdao.api as om

__all__ = [
    "inputs_unchanged",
    "external_values",
    "SecantPredictor",
    "LinePredictor",
    "SolutionMemo",
    "MemoNewtonSolver",
    "memo_newton",
    "memo_of",
    "secant_of",
    "set_secant",
    "forget",
    "input_records",
    "set_input_records",
    "UNCHANGED_RTOL",
    "NEAR_RTOL",
    "LINE_MAX_STEP",
    "LINE_MAX_OFFSET",
    "MEMO_SIZE",
]

_ATTR = "inputs"
_MASK = "mask"
_SECANT = "secant"
_MEMO = "memo"

#: the guess state of each system (its recorded inputs, input mask, secant predictor, solution memo),
#: kept here rather than as attributes stuck onto OpenMDAO objects; weak keys, so a discarded
#: Problem's systems take their state with them
_STATE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _state(system) -> dict:
    """The guess state of ``system`` (created empty)."""
    st = _STATE.get(system)
    if st is None:
        st = _STATE[system] = {}
    return st


def memo_of(system) -> SolutionMemo:
    """The :class:`SolutionMemo` :func:`memo_newton` gave ``system`` (KeyError if none)."""
    return _state(system)[_MEMO]


def secant_of(system) -> SecantPredictor | None:
    """The :class:`SecantPredictor` of ``system`` (None if it has none)."""
    return _state(system).get(_SECANT)


def set_secant(system, predictor: SecantPredictor) -> None:
    """Give ``system`` its :class:`SecantPredictor` (:func:`forget` resets it)."""
    _state(system)[_SECANT] = predictor


#: inputs that differ by at most this relative amount (element by element) count as unchanged
UNCHANGED_RTOL = 1e-12

#: ``near`` fraction used by groups solved inside an outer Newton (the cooling loops in the coupled
#: thermal group): a smaller change of their inputs keeps the state the outer step gave them
NEAR_RTOL = 0.01


def _external_mask(system, inputs, exclude: tuple[str, ...] = ()):
    """``(mask, bounds)``: boolean mask over ``inputs.asarray()`` of the inputs whose source is outside
    ``system`` (less those fed by the source of an input named in ``exclude``, relative input names:
    an excluded quantity counts out wherever it is read), and the start offsets of each
    of those variables in the masked array (computed once per system and ``exclude``; ``(None, None)``
    when the layout cannot be matched, then every input counts as one)."""
    cache = _state(system).setdefault(_MASK, {})
    lay = cache.get(exclude, False)
    if lay is not False:
        return lay
    lay = (None, None)
    try:
        path = system.pathname
        prefix = path + "." if path else ""
        parts, starts, n = [], [], 0
        skip = {system.get_source(prefix + name) for name in exclude}
        for name in inputs.keys():
            src = system.get_source(prefix + name)
            ext = not (prefix and src.startswith(prefix)) and src not in skip
            size = int(np.size(inputs[name]))
            parts.append(np.full(size, ext))
            if ext:
                starts.append(n)
                n += size
        m = np.concatenate(parts) if parts else np.zeros(0, dtype=bool)
        if m.size == inputs.asarray().size:
            lay = (m, np.array(starts, dtype=int))
    except Exception:  # pragma: no cover - a layout we cannot read: compare every input
        lay = (None, None)
    cache[exclude] = lay
    return lay


def external_values(system, inputs, exclude: tuple[str, ...] = ()) -> np.ndarray | None:
    """The real values of ``system``'s external inputs, less those fed by the source of an input named
    in ``exclude`` (relative input names), as one new float vector; None when the input layout cannot
    be read."""
    if not hasattr(inputs, "asarray"):
        return None
    mask, _starts = _external_mask(system, inputs, tuple(exclude))
    if mask is None:
        return None
    return np.array(np.real(inputs.asarray())[mask], dtype=float, copy=True)


def _same(a, b, rtol: float = UNCHANGED_RTOL) -> bool:
    """Element-wise equality up to ``rtol`` relative (NaN never equal)."""
    if a is None or b is None or a.shape != b.shape:
        return False
    with np.errstate(invalid="ignore"):
        return bool(np.all(np.abs(a - b) <= rtol * np.maximum(np.abs(a), np.abs(b))))


def _set_internal_inputs(system, inputs, kept: np.ndarray) -> bool:
    """Set the inputs of ``system`` whose source lies inside it to ``kept``'s (a whole input vector
    of a converged solve of it); False when the layout cannot be read (nothing set). A restored state
    whose solve is skipped has no transfer inside the group, so its elements would otherwise be
    linearized (a derivative, an optimizer's gradient) with the inputs of the state before."""
    mask, _starts = _external_mask(system, inputs)
    if mask is None:
        return False
    if mask.all():
        return True
    cur = np.array(np.real(inputs.asarray()), dtype=float, copy=True)
    cur[~mask] = kept[~mask]
    inputs.set_val(cur)
    return True


def inputs_unchanged(system, inputs, near: float | None = None) -> bool:
    """True when every external input of ``system`` equals its value at the previous guess call, up
    to round-off (``UNCHANGED_RTOL`` relative, element by element; the outputs then hold that solve's
    solution). Records the current inputs for the next call. NaN inputs never count as unchanged.

    ``near`` (a fraction): instead, True when no external input variable moved by more than ``near``
    of its size (max-norm per variable, so a node crossing zero does not count as a large change).
    For a group inside an outer Newton: the outer step has already moved its state consistently, and
    re-applying a computed guess after a small change of the inputs would throw that away."""
    mask, starts = (None, None)
    if hasattr(inputs, "asarray"):
        cur = np.real(inputs.asarray())
        mask, starts = _external_mask(system, inputs)
        cur = np.array(cur[mask] if mask is not None else cur, dtype=float, copy=True)
    else:  # a plain mapping (direct calls in tests)
        vals = [np.real(np.ravel(v)).astype(float) for v in inputs.values()]
        cur = np.concatenate(vals) if vals else np.zeros(0)
        starts = np.cumsum([0] + [v.size for v in vals[:-1]]).astype(int) if vals else np.zeros(0, dtype=int)
    st = _state(system)
    prev = st.get(_ATTR)
    st[_ATTR] = cur
    if prev is None or prev.shape != cur.shape:
        return False
    with np.errstate(invalid="ignore"):
        if near is None or starts is None or cur.size == 0:
            return _same(prev, cur, UNCHANGED_RTOL if near is None else near)
        if not (np.all(np.isfinite(cur)) and np.all(np.isfinite(prev))):
            return False
        dv = np.maximum.reduceat(np.abs(prev - cur), starts)
        sv = np.maximum(np.maximum.reduceat(np.abs(prev), starts), np.maximum.reduceat(np.abs(cur), starts))
        return bool(np.all(dv <= near * sv))


def forget(problem_or_system) -> None:
    """Invalidate the recorded inputs of every system of a Problem's model, or of a system and its
    subsystems (call after restoring a cold initial state): the secant predictors' histories go, and
    every :class:`SolutionMemo` treats the next solve of its group as a cold one."""
    root = getattr(problem_or_system, "model", problem_or_system)
    for s in root.system_iter(recurse=True, include_self=True):
        st = _STATE.get(s)
        if st is None:
            continue
        st.pop(_ATTR, None)
        if st.get(_SECANT) is not None:
            st[_SECANT].reset()
        if st.get(_MEMO) is not None:
            st[_MEMO].arm()


def input_records(problem_or_system) -> dict:
    """The inputs each system's guess recorded at its last call (:func:`inputs_unchanged`), copied: a
    converged solve's records, to restore with its state (:func:`set_input_records`)."""
    root = getattr(problem_or_system, "model", problem_or_system)
    out = {}
    for s in root.system_iter(recurse=True, include_self=True):
        st = _STATE.get(s)
        if st is not None and st.get(_ATTR) is not None:
            out[s.pathname] = st[_ATTR].copy()
    return out


def set_input_records(problem_or_system, records: dict) -> None:
    """Restore :func:`input_records` (after setting the state they were recorded with, following a
    :func:`forget`): each group's guess then keeps that state where its inputs equal those of the
    recorded solve (or are near them, for a guess with ``near``), instead of re-estimating it."""
    root = getattr(problem_or_system, "model", problem_or_system)
    for s in root.system_iter(recurse=True, include_self=True):
        rec = records.get(s.pathname)
        if rec is not None:
            _state(s)[_ATTR] = rec.copy()


class SecantPredictor:
    """First-order continuation of a Newton group's state along one parameter per node.

    A warm Newton solve of a reused Problem starts from the last converged state. When only one
    scalar per node changed since the two previous converged solves (the engine's matched load),
    the state is extrapolated linearly through those two solutions instead,

        u = u1 + (s - s1) (u1 - u2) / (s1 - s2),

    which leaves a residual second order in the change (measured on the warm engine point: the
    residual norm at the start of the solve 8e-4 -> 1e-6 for a 1 % change of the demanded power, and
    one Newton iteration instead of two). Everything else the group reads (the "signature", its
    other external inputs) must be unchanged across the three solves, else there is no prediction.

    A node is predicted only when both the step ``s - s1`` and the history's spacing ``s1 - s2``
    lie within ``[min_step, max_step]``: below ``min_step`` an extrapolation would land inside the
    Newton tolerance with an error proportional to the step (a finite-difference step would then
    see it); above ``max_step`` the straight line is not trusted.

    The group owns one instance (:func:`set_secant` / :func:`secant_of`; :func:`forget` resets it, so
    a cold start never inherits a history) and calls :meth:`observe` at the start of every guess and
    :meth:`predict` where it sets its guess.
    """

    def __init__(self, names, min_step: float, max_step: float):
        self.names = tuple(names)
        self.min_step = float(min_step)
        self.max_step = float(max_step)
        self.reset()

    def __len__(self) -> int:
        """The number of converged solutions in the history (0, 1 or 2)."""
        return len(self._hist)

    @property
    def pending(self):
        """The signature observed at the start of the solve under way (None: none)."""
        return self._pending

    def reset(self) -> None:
        """Forget every recorded solution (a cold start)."""
        self._hist: list = []
        self._pending = None

    def observe(self, signature, outputs, param, converged: bool) -> None:
        """Record the state ``outputs`` holds now as the solution of the previous call's signature
        and ``param`` (the parameter the state was solved at), when ``converged``; else forget the
        history. ``signature`` is this call's, kept for the next observation."""
        prev, self._pending = self._pending, signature
        if prev is None or not converged:
            self._hist.clear()
            return
        entry = (
            prev,
            np.array(np.real(param), dtype=float, copy=True),
            {n: np.array(np.real(outputs[n]), dtype=float, copy=True) for n in self.names},
        )
        if self._hist and _same(self._hist[-1][0], prev) and _same(self._hist[-1][1], entry[1]):
            self._hist[-1] = entry  # the same solution again (unchanged inputs)
        else:
            self._hist.append(entry)
            del self._hist[:-2]

    def predict(self, signature, param):
        """``(mask, states)``: the nodes to predict and the extrapolated state of every name, or None
        when the history does not allow a prediction for ``signature`` at ``param``."""
        if len(self._hist) < 2:
            return None
        (sig2, s2, u2), (sig1, s1, u1) = self._hist
        if not (_same(sig2, sig1) and _same(sig1, signature)):
            return None
        s = np.real(param)
        d, step = s1 - s2, s - s1
        ok = np.abs(d) >= self.min_step
        ok &= (np.abs(d) <= self.max_step) & (np.abs(step) >= self.min_step) & (np.abs(step) <= self.max_step)
        if not np.any(ok):
            return None
        t = np.where(ok, step / np.where(ok, d, 1.0), 0.0)
        return ok, {n: u1[n] + t * (u1[n] - u2[n]) for n in self.names}


#: a :class:`LinePredictor` extrapolates at most this multiple of its history's step
LINE_MAX_STEP = 1.0

#: ... and only when the new change of the inputs lies within this fraction of the history's line
LINE_MAX_OFFSET = 0.05


class LinePredictor:
    """First-order continuation of a Newton group's whole state along the line of its inputs.

    When a group's external inputs ``x`` move along the straight line through those of its last two
    converged solves, ``x = x1 + t (x1 - x2)`` (every element scaled by its size; off the line by at
    most :data:`LINE_MAX_OFFSET` of the change, ``0 < t <= LINE_MAX_STEP``), the group starts from

        u = u1 + t (u1 - u2),

    so its first residual is second order in the change. The gross-weight closure (issue 30) is such
    a sequence: each of its passes moves every group's inputs through the one gross weight, by
    ratios ~1e-2 to 1e-5 of the pass before, and the groups' guesses from the inputs alone would
    start each pass first order away. Any other change (a new case, a new sample) is off the line:
    no prediction, the group's own guess applies. The state is set and the group's inputs recorded
    (:func:`inputs_unchanged`) before its Newton starts, so its ``guess_nonlinear`` keeps it.
    """

    def __init__(self):
        self.reset()

    def reset(self) -> None:
        """Forget the history (a cold start)."""
        self._hist: list = []

    def observe(self, x: np.ndarray | None, u: np.ndarray) -> None:
        """Record a converged solve: external inputs ``x``, output vector ``u`` (copies kept)."""
        if x is None:
            return
        if self._hist and _same(self._hist[-1][0], x):
            self._hist[-1] = (x, u)  # the same inputs again: the newest solution of them
            return
        self._hist = [*self._hist[-1:], (x, u)]

    def predict(self, x: np.ndarray | None) -> np.ndarray | None:
        """The extrapolated output vector at inputs ``x``, or None (no history, off the line, too far)."""
        if x is None or len(self._hist) < 2:
            return None
        (x2, u2), (x1, u1) = self._hist
        if x.shape != x1.shape or u1.shape != u2.shape or not np.all(np.isfinite(x)):
            return None
        scale = np.maximum(np.abs(x1), np.abs(x2))
        scale = np.where(scale > 0.0, scale, 1.0)
        d, dx = (x1 - x2) / scale, (x - x1) / scale
        dd = float(d @ d)
        if dd == 0.0 or not np.any(dx):
            return None
        t = float(dx @ d) / dd
        if not 0.0 < t <= LINE_MAX_STEP or np.linalg.norm(dx - t * d) > LINE_MAX_OFFSET * np.linalg.norm(dx):
            return None
        return u1 + t * (u1 - u2)


#: solutions a :class:`SolutionMemo` keeps (least recently used dropped first)
MEMO_SIZE = 64


class SolutionMemo:
    """The converged solutions of a Newton group's cold solves, by the group's external inputs.

    A sweep that starts every case cold (``DesignRunner.reset``, then :func:`forget`) solves the same
    sub-problem again whenever a group's inputs repeat: in the power-sensitivity study the coupled
    thermal group, the cooling-loop designs and loops and the electrical sizing point and nodes see
    the same inputs in 27-30 of its 33 cases (they are solved at the reference size, the same for
    every hybridization of a power scale). The first solve
    of a group after a cold reset is a function of its inputs alone; the memo keeps its converged
    outputs (the whole output vector of the group, when the final residual norm is within the
    Newton's ``atol``) and, at a later cold solve whose external inputs equal those of a kept one to
    :data:`UNCHANGED_RTOL` (element by element), sets it and skips the solve (:meth:`restore`): the
    kept state, with the inputs inside the group, is a converged solution of those inputs (``hits``
    counts these). Warm solves (no :func:`forget` since the last solve) neither use nor fill it; they
    always run the Newton, even with nothing changed. Skipping those too saves 7 % more component
    evaluations in an uncertainty block, but moves the totals in the last digits (1e-16 entries over
    SLSQP's first iterations, measured), and ``optimize --problem min-fuel`` amplifies that into
    another path (2 -> 20 iterations from h = 0.5, the battery-heavy start stopping at 129.75 lbm
    instead of 57.12): a README block would change with no physics behind it. Every converged solve,
    cold or warm, is also observed by the memo's
    :class:`LinePredictor` (``line``, None for none; :meth:`predict` applies it, ``predicted`` counts
    its uses), which :func:`forget` resets with the memo.

    The group owns one instance (:func:`memo_newton` gives it, :func:`memo_of` reads it), calls
    :meth:`attach` first in its
    ``guess_nonlinear`` (the memo reads the group's vectors) and is solved by a
    :class:`MemoNewtonSolver` holding the memo. At most ``size`` solutions are kept (default
    :data:`MEMO_SIZE`, read when the memo is made; 0 keeps none).
    """

    def __init__(self, size: int | None = None):
        self.size = int(MEMO_SIZE if size is None else size)
        self._entries: OrderedDict = OrderedDict()  # key bytes -> (external inputs, outputs, all inputs)
        self._vectors = None
        self._armed = True  # the first solve after set-up is a cold one
        self.hits = 0
        self.misses = 0
        self.line: LinePredictor | None = LinePredictor()  # warm continuation (None: none)
        self.predicted = 0

    def __len__(self) -> int:
        """The number of solutions kept."""
        return len(self._entries)

    def arm(self) -> None:
        """The next solve of the group starts from the cold state (see :func:`forget`)."""
        self._armed = True
        if self.line is not None:
            self.line.reset()

    def attach(self, system, inputs, outputs, residuals) -> None:
        """Keep the group's vectors (call first in its ``guess_nonlinear``; not under complex step)."""
        if not system.under_complex_step:
            self._vectors = (system, inputs, outputs, residuals)

    def _find(self, key: np.ndarray):
        k = key.tobytes()
        hit = self._entries.get(k)
        if hit is not None:
            return k, hit
        for k, entry in reversed(self._entries.items()):
            if _same(entry[0], key):
                return k, entry
        return None, None

    def restore(self) -> bool:
        """Before a cold solve: set the kept solution of equal inputs, with the inputs inside the
        group, and return True: the solve is skipped, the next one is a warm one, and the line
        predictor sees the state as the solution of these inputs. Else nothing is set (False). The
        group's own ``inputs_unchanged`` record is set to these inputs, so its guess keeps them."""
        if not self._armed or self._vectors is None:
            return False
        system, inputs, outputs, _res = self._vectors
        if system.under_complex_step:
            return False
        key = external_values(system, inputs)
        if key is None:
            return False
        k, hit = self._find(key)
        if hit is None or not _set_internal_inputs(system, inputs, hit[2]):
            self.misses += 1
            return False
        self._entries.move_to_end(k)
        outputs.set_val(hit[1])
        inputs_unchanged(system, inputs)  # record them: the group's guess keeps this state
        self._armed = False
        self.hits += 1
        if self.line is not None:
            self.line.observe(key, hit[1])  # the kept arrays are never written in place
        return True

    def predict(self) -> bool:
        """Before a warm solve: start from the :class:`LinePredictor`'s extrapolation (True), or
        leave the state to the group's guess (False). The group's ``inputs_unchanged`` record is set
        to the current inputs, so its guess keeps the predicted state."""
        if self._vectors is None or self.line is None:
            return False
        system, inputs, outputs, _res = self._vectors
        if system.under_complex_step:
            return False
        u = self.line.predict(external_values(system, inputs))
        if u is None:
            return False
        outputs.set_val(u)
        inputs_unchanged(system, inputs)
        self.predicted += 1
        return True

    def commit(self, atol: float) -> None:
        """After a solve: keep its solution when it was a cold solve (not a restored one) whose final
        residual norm is within ``atol``; the next solve is a warm one."""
        armed, self._armed = self._armed, False
        if self._vectors is None:
            return
        system, inputs, outputs, residuals = self._vectors
        if system.under_complex_step:
            return
        key = external_values(system, inputs)
        res = np.real(residuals.asarray())
        if key is None or not np.all(np.isfinite(key)) or not np.linalg.norm(res) <= atol:
            return
        u = np.array(np.real(outputs.asarray()), dtype=float, copy=True)
        if self.line is not None:
            self.line.observe(key, u)
        if not armed:
            return
        k = key.tobytes()
        self._entries[k] = (key, u, np.array(np.real(inputs.asarray()), dtype=float, copy=True))
        self._entries.move_to_end(k)
        while len(self._entries) > self.size:
            self._entries.popitem(last=False)

    def disarm(self) -> None:
        """A solve that raised: nothing is kept, and the next solve is a warm one."""
        self._armed = False


class MemoNewtonSolver(om.NewtonSolver):
    """:class:`openmdao.api.NewtonSolver` of a group with a :class:`SolutionMemo` (``memo``): a cold
    solve of inputs equal to a kept solution's is that solution (no Newton pass), and a converged cold
    solve is kept; a warm solve whose inputs continue the line of the last two converged ones starts from the
    :class:`LinePredictor`'s extrapolation (:meth:`SolutionMemo.predict`)."""

    def __init__(self, memo: SolutionMemo | None = None, **kwargs):
        super().__init__(**kwargs)
        self.memo = memo

    def solve(self):
        """Skip the solve when a kept solution of equal inputs is restored whole; else predict the
        state along the inputs' line when it can, solve, and keep a new cold solution."""
        memo = self.memo
        if memo is None:
            return super().solve()
        if memo.restore():
            return None
        memo.predict()
        try:
            result = super().solve()
        except BaseException:
            memo.disarm()
            raise
        memo.commit(self.options["atol"])
        return result


def memo_newton(group, **options) -> MemoNewtonSolver:
    """Give ``group`` a :class:`SolutionMemo` (:func:`memo_of`; its ``guess_nonlinear`` calls
    ``memo_of(self).attach``) and a :class:`MemoNewtonSolver` holding it, with the NewtonSolver
    ``options``; returns the solver (set as the group's nonlinear solver)."""
    memo = _state(group)[_MEMO] = SolutionMemo()
    group.nonlinear_solver = MemoNewtonSolver(memo=memo, **options)
    return group.nonlinear_solver
