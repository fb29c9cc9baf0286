"""guess.SolutionMemo / MemoNewtonSolver: a Newton group's cold solve of inputs it has solved cold
before is the kept solution (no Newton pass); warm solves neither use nor fill
the memo; other inputs, a failed solve or a full memo behave as without it; a sweep gives the numbers
of a sweep without memo to 1e-12. What the memo saves (hits, Newton iterations) is measured by
``benchmarks/solution_memo.py``, not asserted here."""

import numpy as np
import openmdao.api as om
import pytest

from quadrotor_eap.app.runner import NewtonCounter
from quadrotor_eap.config import Config
from quadrotor_eap.engine import EngineDesign
from quadrotor_eap.guess import MemoNewtonSolver, SolutionMemo, forget, memo_of

T_DES = 518.67 - 0.00356616 * 10000.0 + 27.0  # 10,000 ft, ISA + 27 degR (as tests/engine)
P_DES = 14.696 * ((518.67 - 0.00356616 * 10000.0) / 518.67) ** 5.2559


def _engine(power=607.0):
    p = om.Problem(reports=False)
    p.model.add_subsystem("eng", EngineDesign(config=Config()), promotes=["*"])
    p.setup()
    counter = NewtonCounter.attach(p)
    p.final_setup()
    cold = p.model.get_nonlinear_vectors()[1].asarray().copy()
    p.set_val("T_amb", T_DES, units="degR")
    p.set_val("P_amb", P_DES, units="psi")
    p.set_val("V", 111.4, units="kn")
    p.set_val("shaft_power", power, units="hp")
    return p, counter, cold


def _cold_run(p, counter, cold, power):
    """Restore the default state (inputs set again afterwards, as the runner does), forget, solve."""
    p.model.get_nonlinear_vectors()[1].set_val(cold)
    forget(p)
    p.set_val("T_amb", T_DES, units="degR")
    p.set_val("P_amb", P_DES, units="psi")
    p.set_val("V", 111.4, units="kn")
    p.set_val("shaft_power", power, units="hp")
    counter.reset()
    p.run_model()
    return counter.count, p.get_val("psfc")[0], p.get_val("W")[0]


def test_a_repeated_cold_solve_gives_the_same_solution():
    p, counter, cold = _engine()
    memo = memo_of(p.model.eng)
    assert isinstance(p.model.eng.nonlinear_solver, MemoNewtonSolver)
    n1, psfc1, w1 = _cold_run(p, counter, cold, 607.0)
    assert n1 >= 2 and len(memo) == 1
    n2, psfc2, w2 = _cold_run(p, counter, cold, 500.0)  # other inputs: solved, and kept too
    assert n2 >= 2 and len(memo) == 2 and psfc2 != psfc1
    hits = memo.hits
    n3, psfc3, w3 = _cold_run(p, counter, cold, 607.0)  # the first inputs again: restored, not solved
    assert len(memo) == 2 and n3 == 0 and memo.hits == hits + 1
    assert psfc3 == psfc1 and w3 == w1  # the kept solution itself
    # a warm solve (no forget) neither uses nor fills the memo
    p.set_val("shaft_power", 550.0, units="hp")
    counter.reset()
    p.run_model()
    assert counter.count >= 1 and len(memo) == 2
    # and its answer is the cold one of the same inputs
    fresh, c2, cold2 = _engine()
    _n, psfc_fresh, _w = _cold_run(fresh, c2, cold2, 550.0)
    assert p.get_val("psfc")[0] == pytest.approx(psfc_fresh, rel=1e-12)


def test_memo_keeps_at_most_its_size_and_a_failed_solve_keeps_nothing():
    memo = SolutionMemo(size=2)

    class _Sys:  # the attributes the memo reads of a group
        under_complex_step = False
        pathname = ""

        def get_source(self, name):
            return "ivc." + name

    class _Vec(dict):
        def asarray(self):
            return np.concatenate([np.ravel(v) for v in self.values()])

        def set_val(self, arr):
            self["y"] = np.array(arr, dtype=float)

    s, res = _Sys(), _Vec(r=np.zeros(1))
    for x in (1.0, 2.0, 3.0):
        ins, outs = _Vec(x=np.array([x])), _Vec(y=np.array([10.0 * x]))
        memo.arm()
        memo.attach(s, ins, outs, res)
        assert not memo.restore()
        memo.commit(atol=1e-10)
    assert len(memo) == 2  # the oldest (x = 1) dropped
    outs = _Vec(y=np.array([0.0]))
    memo.arm()
    memo.attach(s, _Vec(x=np.array([3.0 * (1.0 + 1e-14)])), outs, res)  # equal to round-off
    assert memo.restore() and outs["y"][0] == 30.0
    memo.commit(atol=1e-10)
    memo.arm()
    memo.attach(s, _Vec(x=np.array([4.0])), _Vec(y=np.array([40.0])), _Vec(r=np.ones(1)))
    assert not memo.restore()
    memo.commit(atol=1e-10)  # residual above atol: not kept
    memo.arm()
    memo.attach(s, _Vec(x=np.array([5.0])), _Vec(y=np.array([50.0])), res)
    memo.restore()
    memo.disarm()  # the solve raised
    memo.commit(atol=1e-10)
    assert len(memo) == 2 and not memo.restore()


def test_a_sweep_with_memo_gives_the_numbers_without_it(tmp_path, monkeypatch):
    """Six designs (two power scales x three hybridizations): the sub-problems solved at the reference
    size repeat across the hybridizations. With memos that keep nothing (``MEMO_SIZE`` 0) every group
    solves every case; both sweeps agree to 1e-12 on every number (measured 1e-14)."""
    from quadrotor_eap import guess
    from quadrotor_eap.app.designs import Case, SweepSession, sweep_designs
    from quadrotor_eap.configurations import hybrid

    cfg = Config()
    cases = [Case(hybrid(h, cfg), power_scale=s, label=f"{h} {s}") for s in (0.9, 1.1) for h in (0.2, 0.5, 0.8)]
    session = SweepSession()
    rows = {"memo": sweep_designs(cases, tmp_path / "memo", "memo", cfg, progress=False, record=False, session=session)}
    # the coupled thermal group (all at the reference size) keeps one solution per power scale
    assert len(memo_of(session.runner.problem.model.thermal)) == 2
    monkeypatch.setattr(guess, "MEMO_SIZE", 0)
    rows["none"] = sweep_designs(cases, tmp_path / "none", "none", cfg, progress=False, record=False)
    for a, b in zip(rows["memo"], rows["none"], strict=True):
        assert a["converged"] and b["converged"]
        for k, v in a.items():
            if k in ("solve_time_s", "newton_iterations", "residual_norm") or not isinstance(v, float):
                continue
            assert v == pytest.approx(b[k], rel=1e-12, abs=1e-12), (a["label"], k)


def test_line_predictor_extrapolates_along_the_inputs_line_only():
    from quadrotor_eap.guess import LINE_MAX_STEP, LinePredictor

    lp = LinePredictor()
    x0, x1 = np.array([1.0, 2.0, 0.0]), np.array([1.1, 2.2, 0.0])
    lp.observe(x0, np.array([10.0, -1.0]))
    assert lp.predict(np.array([1.15, 2.3, 0.0])) is None  # one solution: no line yet
    lp.observe(x1, np.array([11.0, -1.5]))
    u = lp.predict(np.array([1.15, 2.3, 0.0]))  # half the history's step along it
    np.testing.assert_allclose(u, [11.5, -1.75], rtol=1e-12)
    assert lp.predict(np.array([1.15, 2.2, 0.0])) is None  # off the line (one input only)
    assert lp.predict(np.array([1.1 + 0.1 * (LINE_MAX_STEP + 0.5), 2.2 + 0.2 * (LINE_MAX_STEP + 0.5), 0.0])) is None
    assert lp.predict(np.array([1.05, 2.1, 0.0])) is None  # backwards
    assert lp.predict(x1.copy()) is None  # unchanged inputs: the state is the solution already
    lp.observe(x1.copy(), np.array([11.0, -1.5]))  # the same inputs again replace the newest entry
    np.testing.assert_allclose(lp.predict(np.array([1.15, 2.3, 0.0])), [11.5, -1.75], rtol=1e-12)
    lp.reset()
    assert lp.predict(np.array([1.15, 2.3, 0.0])) is None


def test_a_predicted_warm_solve_gives_the_cold_solution():
    """Warm solves along a line of shaft powers: the third starts from the extrapolated state, and
    converges to the answer of a cold solve of its inputs (Newton tolerance 1e-10 on residuals of
    order 1: 1e-9 relative has the headroom)."""
    p, counter, _cold = _engine(600.0)
    memo = memo_of(p.model.eng)
    for power in (600.0, 603.0, 606.0):
        p.set_val("shaft_power", power, units="hp")
        p.run_model()
    assert memo.predicted == 1
    fresh, c2, cold2 = _engine()
    _n, psfc_cold, w_cold = _cold_run(fresh, c2, cold2, 606.0)
    assert p.get_val("psfc")[0] == pytest.approx(psfc_cold, rel=1e-9)
    assert p.get_val("W")[0] == pytest.approx(w_cold, rel=1e-9)
    forget(p)  # a cold start forgets the line
    p.set_val("shaft_power", 609.0, units="hp")
    p.run_model()
    assert memo.predicted == 1


def test_input_records_survive_a_forget_when_restored():
    """A converged solve's guess records, restored after a cold reset with its state (a warm start
    from another case): the group's guess sees its inputs unchanged and keeps that state, so the
    re-solve of the same inputs takes no Newton iteration; a forget alone drops the records."""
    from quadrotor_eap.guess import input_records, set_input_records

    p, counter, _cold = _engine(600.0)
    p.run_model()
    state = p.model.get_nonlinear_vectors()[1].asarray().copy()
    recs = input_records(p)
    assert "eng" in recs
    forget(p)
    assert "eng" not in input_records(p)
    p.model.get_nonlinear_vectors()[1].set_val(state)
    set_input_records(p, recs)
    np.testing.assert_array_equal(input_records(p)["eng"], recs["eng"])
    counter.reset()
    p.run_model()
    assert counter.count == 0


def test_a_restored_solution_is_set_with_the_inputs_inside_the_group():
    """A kept solution restored after a cold reset (its solve skipped) brings the group's internal
    inputs with it: the elements are linearized at the kept state, not at the state before."""
    p, counter, cold = _engine(600.0)
    p.run_model()
    ins = p.model.eng.get_nonlinear_vectors()[0]
    kept = ins.asarray().copy()
    _cold_run(p, counter, cold, 500.0)  # another solution in between
    assert not np.allclose(ins.asarray(), kept)
    n, _psfc, _w = _cold_run(p, counter, cold, 600.0)  # restored whole, not solved
    assert n == 0
    np.testing.assert_allclose(ins.asarray(), kept, rtol=1e-12)
