"""SegmentEnergy (energy accounting) and Range."""

import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from quadrotor_eap.mission import Range, SegmentEnergy, build_profile


def _segment_problem(prof, fuel_flow, battery_power, cruise_time, eta):
    p = om.Problem(reports=False)
    p.model.add_subsystem(
        "e",
        SegmentEnergy(num_nodes=prof.num_nodes, segment_nodes=prof.segment_nodes, cruise_segments=prof.cruise_mask),
        promotes=["*"],
    )
    p.setup(force_alloc_complex=True)
    p.set_val("fuel_flow", fuel_flow, units="lbm/h")
    p.set_val("battery_power", battery_power, units="kW")
    p.set_val("segment_fixed_time", prof.segment_fixed_time, units="s")
    p.set_val("cruise_time", cruise_time, units="s")
    p.set_val("battery_accounting_efficiency", eta)
    p.run_model()
    return p


def test_segment_energy_partials():
    prof = build_profile()
    p = _segment_problem(prof, [20.0, 180.0, 260.0, 150.0, 140.0], [30.0, 200.0, 310.0, 160.0, 170.0], 777.0, 0.944)
    assert_check_partials(p.check_partials(method="cs", compact_print=True, out_stream=None), atol=1e-9, rtol=1e-8)


def test_energy_accounting_by_hand():
    """Sum the segment energies outside the model, walking the Table 1 profile by hand."""
    prof = build_profile()
    wf = {"taxi": 20.0, "hover": 180.0, "climb": 260.0, "cruise": 150.0, "reserve": 140.0}  # lbm/h
    pb = {"taxi": 30.0, "hover": 200.0, "climb": 310.0, "cruise": 160.0, "reserve": 170.0}  # kW
    t_cruise, eta = 1011.0, 0.944
    p = _segment_problem(prof, [wf[n] for n in prof.node_names], [pb[n] for n in prof.node_names], t_cruise, eta)
    t_climb = 3950.0 / 900.0 * 60.0
    flight = [
        ("taxi", 15.0),
        ("hover", 30.0),
        ("hover", 10.0),
        ("climb", t_climb),
        ("cruise", t_cruise),
        ("hover", 10.0),
        ("hover", 30.0),
        ("hover", 30.0),
        ("taxi", 15.0),
    ]
    legs = flight + flight + [("reserve", 1200.0)]
    fuel = sum(wf[n] * t / 3600.0 for n, t in legs)
    ebat = sum(pb[n] * t / 3600.0 / eta for n, t in legs)
    assert_near_equal(p.get_val("fuel_used", "lbm"), fuel, 1e-12)
    assert_near_equal(p.get_val("battery_energy_used", "kW*h"), ebat, 1e-12)
    assert_near_equal(p.get_val("segment_fuel", "lbm"), [wf[n] * t / 3600.0 for n, t in legs], 1e-12)
    assert_near_equal(p.get_val("segment_time", "s"), [t for _, t in legs], 1e-12)


def test_segment_energy_bad_options():
    with pytest.raises(ValueError, match="segment_nodes"):
        p = om.Problem(reports=False)
        p.model.add_subsystem("e", SegmentEnergy(num_nodes=2, segment_nodes=[0, 2], cruise_segments=[False, True]))
        p.setup()


def _range_problem(**vals):
    p = om.Problem(reports=False)
    p.model.add_subsystem("r", Range(), promotes=["*"])
    p.setup(force_alloc_complex=True)
    for k, v in vals.items():
        p.set_val(k, v)
    p.run_model()
    return p


def test_range_hand_check_and_partials():
    t_climb = 3950.0 / 900.0 * 60.0
    p = _range_problem(climb_time=t_climb, cruise_time=1000.0, climb_speed=111.4, cruise_speed=92.2, headwind=10.0)
    d_climb = (111.4 - 10.0) * t_climb / 3600.0
    d_cruise = (92.2 - 10.0) * 1000.0 / 3600.0
    assert_near_equal(p.get_val("climb_distance", "nmi"), d_climb, 1e-12)
    assert_near_equal(p.get_val("range", "nmi"), d_climb + d_cruise, 1e-12)
    assert_check_partials(p.check_partials(method="cs", compact_print=True, out_stream=None), atol=1e-10, rtol=1e-8)
    with pytest.raises(om.AnalysisError, match="headwind"):
        _range_problem(headwind=100.0)
