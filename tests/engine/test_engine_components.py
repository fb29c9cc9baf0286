"""Every engine element: complex-step partials and bad-input errors."""
import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from quadrotor_eap.engine import (Combustor, Compressor, CompressorMap, EngineWeight, Inlet, LoadMatch, Nozzle,
                                  Shaft, SizeEffect, Turbine, TurbineMap)

NN = 3

# non-trivial inputs for each component (vectors vary node to node)
CASES = {
    Inlet: dict(T_amb=[480.0, 510.0, 540.0], P_amb=[8.0, 10.1, 14.0], V=[0.0, 92.2, 130.0],
                ram_recovery=[0.97, 0.99, 1.0]),
    Compressor: dict(Tt_in=[500.0, 515.0, 540.0], Pt_in=[9.0, 10.5, 14.0], PR=[6.0, 8.5, 9.5],
                     eff=[0.7, 0.78, 0.85]),
    Combustor: dict(Tt_in=[950.0, 1050.0, 1150.0], Pt_in=[70.0, 85.0, 100.0], far=[0.012, 0.018, 0.024],
                    eff=[0.97, 0.99, 1.0], dPqP=[0.03, 0.04, 0.05], LHV=[18300.0, 18400.0, 18500.0],
                    T4_max=[2100.0, 2200.0, 2300.0]),
    Turbine: dict(Tt_in=[1800.0, 2200.0, 2400.0], Pt_in=[60.0, 80.0, 95.0], far=[0.012, 0.018, 0.024],
                  P_back=[8.0, 10.1, 14.0], exhaust_pressure_ratio=[1.02, 1.04, 1.08], eff=[0.8, 0.85, 0.9]),
    Nozzle: dict(Tt_in=[1300.0, 1450.0, 1600.0], Pt_in=[8.5, 10.6, 15.0], far=[0.012, 0.018, 0.024],
                 P_amb=[8.0, 10.1, 14.0]),
    Shaft: dict(work_c=[110.0, 130.0, 150.0], work_t=[210.0, 230.0, 260.0], far=[0.012, 0.018, 0.024],
                eff_mech=[0.97, 0.98, 0.99], shaft_power=[0.0, 325.0, 607.0]),
    SizeEffect: dict(W=[0.0, 2.9, 5.8], Tt_in=[500.0, 515.0, 540.0], Pt_in=[9.0, 10.5, 14.0],
                     T_std=518.67, P_std=14.696, Wc_ref=[8.0, 10.0, 12.0], Wc_floor=[0.05, 0.1, 0.2],
                     exponent=[0.1, 0.125, 0.2], eff_c_ref=[0.76, 0.78, 0.8], eff_t_ref=[0.84, 0.85, 0.88]),
    CompressorMap: dict(Tt_in=[500.0, 515.0, 540.0], Pt_in=[9.0, 10.5, 14.0], PR=[7.0, 8.0, 8.4],
                        Tt_in_des=[505.0, 510.0, 512.0], Pt_in_des=[10.0, 10.3, 10.6], PR_des=[8.0, 8.5, 9.0],
                        eff_des=[0.75, 0.78, 0.8], N_rel=[0.98, 1.0, 1.01], speedline_slope=[0.05, 0.1, 0.2],
                        speed_exponent=[1.8, 2.0, 2.2], loss_flow=[0.3, 0.5, 0.7], loss_speed=[0.2, 0.5, 1.0]),
    TurbineMap: dict(Tt_in=[1800.0, 2000.0, 2150.0], Pt_in=[60.0, 75.0, 85.0], far=[0.012, 0.015, 0.018],
                     W_rel=[0.95, 1.0, 1.05], P_back=[8.0, 10.1, 14.0], exhaust_pressure_ratio=[1.02, 1.04, 1.08],
                     Tt_in_des=[2200.0, 2200.0, 2250.0], Pt_in_des=[80.0, 82.0, 84.0],
                     far_des=[0.017, 0.018, 0.019], dh_is_des=[200.0, 215.0, 230.0], eff_des=[0.84, 0.85, 0.88],
                     N_rel=[0.98, 1.0, 1.02], loss_velocity_ratio=[0.5, 1.0, 1.5]),
    LoadMatch: dict(W_rel=[0.95, 1.0, 1.05], specific_power=[80.0, 100.0, 110.0],
                    specific_power_des=[110.0, 115.0, 120.0], shaft_power=[0.0, 200.0, 600.0],
                    shaft_power_des=[0.0, 300.0, 607.0], power_floor=[1e-6, 1e-3, 1.0],
                    min_load=[0.03, 0.05, 0.8]),
    EngineWeight: dict(W_des=[0.0, 2.9, 5.8], weight_per_flow=[55.0, 60.0, 65.0]),
}


def _problem(cls, values):
    p = om.Problem(reports=False)
    p.model.add_subsystem("c", cls(num_nodes=NN), promotes=["*"])
    p.setup(force_alloc_complex=True)
    for k, v in values.items():
        p.set_val(k, np.broadcast_to(np.asarray(v, dtype=float), (NN,)).copy())
    return p


@pytest.mark.parametrize("cls", list(CASES), ids=lambda c: c.__name__)
def test_partials_complex_step(cls):
    p = _problem(cls, CASES[cls])
    p.run_model()
    for name, val in p.model.c.list_outputs(out_stream=None):
        assert np.all(np.isfinite(val["val"])), f"{cls.__name__}.{name} not finite"
    data = p.check_partials(method="cs", compact_print=True, out_stream=None)
    assert_check_partials(data, atol=1e-8, rtol=1e-8)


@pytest.mark.parametrize("cls, name, bad", [
    (Compressor, "PR", 0.9), (Compressor, "eff", 1.2), (Combustor, "eff", 0.0), (Combustor, "dPqP", 1.0),
    (Turbine, "eff", 1.5), (Turbine, "exhaust_pressure_ratio", 10.0), (Inlet, "ram_recovery", 1.1),
    (Nozzle, "P_amb", 20.0), (CompressorMap, "PR", 1.0), (Shaft, "eff_mech", -0.1),
])
def test_bad_input_names_it(cls, name, bad):
    vals = dict(CASES[cls])
    vals[name] = bad
    p = _problem(cls, vals)
    with pytest.raises(om.AnalysisError, match=name if name != "exhaust_pressure_ratio" else "exit pressure"):
        p.run_model()


def test_shaft_rejects_negative_net_work():
    vals = dict(CASES[Shaft])
    vals["work_c"] = 400.0
    p = _problem(Shaft, vals)
    with pytest.raises(om.AnalysisError, match="turbine work does not exceed"):
        p.run_model()


def test_gas_range_error_becomes_analysis_error():
    vals = dict(CASES[Combustor])
    vals["far"] = 0.2          # beyond stoichiometric: gas properties refuse it
    p = _problem(Combustor, vals)
    with pytest.raises(om.AnalysisError, match="fuel-air ratio"):
        p.run_model()
