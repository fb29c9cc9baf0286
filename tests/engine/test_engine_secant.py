"""The warm-start predictor of the off-design engine (guess.SecantPredictor): a warm point converges
in one Newton iteration, to the cold solution, and nothing is predicted when anything but the load
changed, for a tiny load change, or after a cold restart."""

import numpy as np
import openmdao.api as om
import pytest

from quadrotor_eap.app.runner import NewtonCounter
from quadrotor_eap.config import Config
from quadrotor_eap.engine import EngineDesign, EngineOffDesign, connect_design
from quadrotor_eap.engine.engine_off_design import TINY_LOAD_CHANGE, WARM_FALL
from quadrotor_eap.guess import SecantPredictor, forget, memo_of, secant_of, set_secant

T_DES = 518.67 - 0.00356616 * 10000.0 + 27.0  # 10,000 ft, ISA + 27 degR (as test_engine_cycle)
P_DES = 14.696 * ((518.67 - 0.00356616 * 10000.0) / 518.67) ** 5.2559
V_DES = 111.4
NN = 3


def _problem(arch, counter=False, nn=NN):
    cfg = Config().with_overrides({"engine.architecture": arch})
    p = om.Problem(reports=False)
    m = p.model
    m.add_subsystem("des", EngineDesign(config=cfg), promotes_inputs=[("shaft_power", "P_des"), ("PR", "PR")])
    m.add_subsystem(
        "off",
        EngineOffDesign(num_nodes=nn, config=cfg),
        promotes_inputs=[("des_PR", "PR"), ("des_shaft_power", "P_des"), "T_amb", "P_amb", "V"],
    )
    connect_design(m, "des", "off")
    p.setup()
    c = NewtonCounter.attach(p) if counter else None
    p.set_val("des.T_amb", T_DES, units="degR")
    p.set_val("des.P_amb", P_DES, units="psi")
    p.set_val("des.V", V_DES, units="kn")
    p.set_val("P_des", 607.0, units="hp")
    p.set_val("T_amb", T_DES * np.ones(nn), units="degR")
    p.set_val("P_amb", P_DES * np.ones(nn), units="psi")
    p.set_val("V", V_DES * np.ones(nn), units="kn")
    return p, c


def _powers(k, nn=NN):
    """Demanded powers of warm step k: 60-100 % of the design power (the design power for one
    point), moved by about 1 % a step."""
    return 607.0 * (np.linspace(0.6, 1.0, nn) if nn > 1 else np.ones(1)) * (1.0 + 0.01 * np.sin(k))


OUT = ("psfc", "fuel_flow", "far", "Rline", "eff_c", "choke_margin")


def _warm_iterations(arch, predict=True, check_cold=False, nn=NN):
    """Newton iterations of each warm step 1..6 (each ~1 % change of the demanded powers), with or
    without the predictors (a secant predictor that never predicts: ``max_step`` 0, and no line
    predictor, guess.LinePredictor, which continues such a sequence too); optionally each warm
    solution compared with the cold solve of the same powers (relative 1e-9)."""
    p, counter = _problem(arch, counter=True, nn=nn)
    if not predict:
        set_secant(p.model.off, SecantPredictor(("far",), min_step=1.0, max_step=0.0))
        memo_of(p.model.off).line = None
    p.set_val("off.shaft_power", _powers(0, nn), units="hp")
    p.run_model()
    iters = []
    for k in range(1, 7):
        p.set_val("off.shaft_power", _powers(k, nn), units="hp")
        counter.reset()
        p.run_model()
        iters.append(counter.count)
        if check_cold:
            cold, _ = _problem(arch, nn=nn)
            cold.set_val("off.shaft_power", _powers(k, nn), units="hp")
            cold.run_model()
            for name in OUT:
                assert p.get_val(f"off.{name}") == pytest.approx(cold.get_val(f"off.{name}"), rel=1e-9), (k, name)
    return iters


@pytest.mark.parametrize("arch", ("single-spool", "free-turbine"))
def test_predictor_saves_newton_iterations_and_converges_to_the_cold_solution(arch):
    """From the second warm solve on (two solutions in the history: the first solve and the first
    warm one) no step takes more Newton iterations than without the predictor, and together at least
    a quarter fewer (measured over steps 2-6: 6 against 12 single spool, 8 against 11 free turbine, at
    three points 60-100 % of the design power); every warm solution equals the cold one."""
    with_p = _warm_iterations(arch, predict=True, check_cold=True)
    without = _warm_iterations(arch, predict=False)
    assert with_p[0] == without[0]  # no line yet: the same start
    assert all(a <= b for a, b in zip(with_p, without, strict=True)), (with_p, without)
    assert sum(with_p[1:]) <= 0.75 * sum(without[1:]), (with_p, without)


def test_no_prediction_after_forget_or_another_input_change():
    """A cold restart (``forget``) empties the history; a change of the ambient temperature besides the
    load starts from the last state (two or more Newton iterations again, one with the prediction)."""
    p, counter = _problem("single-spool", counter=True)
    for k in range(4):
        p.set_val("off.shaft_power", _powers(k), units="hp")
        p.run_model()
    pred = secant_of(p.model.off)
    assert len(pred) == 2
    forget(p)
    assert len(pred) == 0 and pred.pending is None
    for k in range(4, 7):
        p.set_val("off.shaft_power", _powers(k), units="hp")
        p.run_model()
    p.set_val("off.shaft_power", _powers(7), units="hp")
    p.set_val("T_amb", (T_DES + 0.5) * np.ones(NN), units="degR")
    counter.reset()
    p.run_model()
    assert counter.count >= 2


def test_secant_predictor_is_exact_on_a_line_and_guarded():
    """Unit behaviour: exact for a state linear in the parameter; None for a changed signature, for
    a step outside [min_step, max_step], and for an unconverged history."""
    sp = SecantPredictor(("a", "b"), min_step=TINY_LOAD_CHANGE, max_step=WARM_FALL)
    sig = np.array([1.0, 2.0])

    def state(s):
        return {"a": 3.0 + 2.0 * s, "b": -1.0 + 0.5 * s}

    s1, s2 = np.array([0.50, 0.70]), np.array([0.51, 0.72])
    sp.observe(sig, None, None, converged=True)  # the first call: nothing solved yet
    sp.observe(sig, state(s1), s1, converged=True)
    assert sp.predict(sig, s2 + 0.01) is None  # one solution is no line
    sp.observe(sig, state(s2), s2, converged=True)
    s3 = np.array([0.53, 0.70])
    mask, u = sp.predict(sig, s3)
    assert mask.all()
    for n in ("a", "b"):
        assert u[n] == pytest.approx(state(s3)[n], rel=1e-12)
    assert sp.predict(sig * (1.0 + 1e-9), s3) is None  # another input changed
    assert sp.predict(sig, np.array([0.51 + 0.5 * TINY_LOAD_CHANGE, 0.72 + 2 * WARM_FALL])) is None
    mask, _u = sp.predict(sig, np.array([0.51 + 0.5 * TINY_LOAD_CHANGE, 0.73]))
    assert mask.tolist() == [False, True]
    sp.observe(sig, state(s3), s3, converged=False)  # a failed solve forgets
    assert sp.predict(sig, s3 + 0.01) is None
