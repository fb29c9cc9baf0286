"""Bad input gives a clear error naming the element, never a NaN."""

import numpy as np
import openmdao.api as om
import pytest

from quadrotor_eap.electrical import Battery, Breaker, ElectricalSystem, Motor


def _system(design_hp, shaft_hp, **sets):
    p = om.Problem(reports=False)
    p.model.add_subsystem("es", ElectricalSystem(num_nodes=len(shaft_hp)), promotes=["*"])
    p.setup()
    p.set_val("design_shaft_power", design_hp, units="hp")
    p.set_val("shaft_power", np.asarray(shaft_hp, dtype=float), units="hp")
    for k, v in sets.items():
        p.set_val(k, v)
    return p


def test_voltage_collapse_names_the_battery():
    p = _system(607.0, [607.0, 3000.0])
    with pytest.raises(om.AnalysisError, match=r"(?s)voltage collapse.*battery.*kW"):
        p.run_model()


def test_battery_past_max_power_point():
    p = om.Problem(reports=False)
    p.model.add_subsystem("bat", Battery(num_nodes=2))
    p.setup()
    p.set_val("bat.current_fraction", [1.0, 12.0])  # u* = 1 / (2 * 0.056) = 8.9
    p.set_val("bat.rated_power", 500.0)
    with pytest.raises(om.AnalysisError, match=r"Battery 'bat'.*voltage collapse.*maximum is V0\^2/\(4R\)"):
        p.run_model()


def test_negative_design_power():
    p = _system(-10.0, [0.0])
    with pytest.raises(ValueError, match=r"ElectricalRatings .*design_shaft_power.*>= 0"):
        p.run_model()


def test_negative_efficiency_names_component():
    p = _system(607.0, [300.0], motor_efficiency=-0.96)
    with pytest.raises(ValueError, match=r"ElectricalRatings .*motor_efficiency.*\(0, 1\]"):
        p.run_model()
    p = om.Problem(reports=False)
    p.model.add_subsystem("m", Motor(num_nodes=1))
    p.setup()
    p.set_val("m.efficiency", -0.5)
    with pytest.raises(ValueError, match=r"Motor 'm'.*efficiency.*\(0, 1\]"):
        p.run_model()


def test_load_on_zero_rating():
    p = _system(0.0, [100.0])
    with pytest.raises(om.AnalysisError, match=r"Motor .*rated_power' is zero.*shaft_power"):
        p.run_model()


def test_negative_rating_and_negative_load():
    p = om.Problem(reports=False)
    p.model.add_subsystem("b", Breaker(num_nodes=1))
    p.setup()
    p.set_val("b.rated_current", -1.0)
    with pytest.raises(ValueError, match=r"Breaker 'b'.*rated_current.*>= 0"):
        p.run_model()
    p = _system(607.0, [-5.0])
    with pytest.raises(om.AnalysisError, match=r"Motor .*shaft_power.*>= 0"):
        p.run_model()


def test_battery_efficiency_of_one_rejected():
    p = _system(607.0, [300.0], battery_efficiency=1.0)
    with pytest.raises(ValueError, match=r"Battery .*design_efficiency.*\(0, 1\)"):
        p.run_model()
