"""RotorPower (momentum theory, energy approach) and RotorCalibration."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from quadrotor_eap.config import Config
from quadrotor_eap.mission.atmosphere import isa
from quadrotor_eap.vehicle import RotorCalibration, RotorPower, calibration_conditions, rotor_disk_area

HP = om.convert_units(1.0, "hp", "ft*lbf/s")  # OpenMDAO: 1 hp = 745.7 W (550 ft*lbf/s to 2e-7)
KT = 1852.0 / 0.3048 / 3600.0  # ft/s per knot (1 nmi = 1852 m)


def _rotor_problem(nn, **vals):
    p = om.Problem(reports=False)
    p.model.add_subsystem("r", RotorPower(num_nodes=nn, n_rotors=4), promotes=["*"])
    p.setup(force_alloc_complex=True)
    for k, v in vals.items():
        p.set_val(k, v)
    p.run_model()
    return p


def test_rotor_power_partials():
    p = _rotor_problem(
        5,
        thrust=[1462.0, 1564.0, 1400.0, 1500.0, 1462.0],
        airspeed=[0.0, 111.4, 92.2, 20.0, 0.0],
        climb_rate=[0.0, 900.0, 0.0, -100.0, 600.0],
        rho=[0.0019, 0.0018, 0.0017, 0.00185, 0.0019],
        efficiency=[0.66, 0.4, 0.2, 0.5, 0.6],
        power_scale=1.07,
        disk_area=539.0,
    )
    data = p.check_partials(method="cs", compact_print=True, out_stream=None)
    assert_check_partials(data, atol=1e-8, rtol=1e-8)


def test_hover_and_axial_climb_limits():
    T, rho, A, eta = 1462.0, 0.00188, 539.0, 0.66
    vz_fpm = 600.0
    p = _rotor_problem(
        2,
        thrust=[T, T],
        airspeed=[0.0, 0.0],
        climb_rate=[0.0, vz_fpm],
        rho=[rho, rho],
        efficiency=[eta, eta],
        disk_area=A,
        power_scale=1.0,
    )
    vh = np.sqrt(T / (2 * rho * A))
    vz = vz_fpm / 60.0
    v_climb = -vz / 2 + np.sqrt((vz / 2) ** 2 + vh**2)  # classical axial-climb momentum theory
    assert_near_equal(p.get_val("induced_velocity", "ft/s"), [vh, v_climb], 1e-12)
    ideal = 4 * T * np.array([vh, v_climb + vz]) / HP
    assert_near_equal(p.get_val("ideal_power", "hp"), ideal, 1e-12)
    assert_near_equal(p.get_val("shaft_power", "hp"), ideal / eta, 1e-12)


def test_edgewise_flight_satisfies_glauert():
    T, rho, A = 1564.0, 0.00166, 539.0
    p = _rotor_problem(1, thrust=T, airspeed=111.4, climb_rate=900.0, rho=rho, disk_area=A, efficiency=0.4)
    v = p.get_val("induced_velocity", "ft/s")[0]
    vx, vz = 111.4 * KT, 15.0
    assert v * np.sqrt(vx**2 + (vz + v) ** 2) == pytest.approx(T / (2 * rho * A), rel=1e-10)
    assert v == pytest.approx(T / (2 * rho * A) / np.hypot(vx, vz), rel=0.05)  # high-speed limit


def test_bad_input_raises():
    p = om.Problem(reports=False)
    p.model.add_subsystem("r", RotorPower(num_nodes=1), promotes=["*"])
    p.setup()
    p.set_val("thrust", -5.0)
    with pytest.raises(om.AnalysisError, match="thrust"):
        p.run_model()


def test_calibration_hits_table2_powers():
    """The Table 2 powers are the calibration's targets (README, calibrated constants): the power
    assertion is circular; the hand calculation of the factors is the independent check."""
    cfg = Config()
    p = om.Problem(reports=False)
    p.model.add_subsystem("cal", RotorCalibration(config=cfg), promotes=["*"])
    p.setup()
    p.run_model()
    target = np.array([432.0, 607.0, 325.4])
    # circular: calibration target, checks the calibration machinery only (the BalanceComp solves the
    # factors so that these powers are the Table 2 targets)
    assert_near_equal(p.get_val("shaft_power", "hp"), target, 1e-10)
    # independent hand calculation of the factors: ideal power / target power
    c = calibration_conditions(cfg)
    A = np.pi * 13.1**2
    assert rotor_disk_area(cfg) == pytest.approx(A)
    eta = []
    for T, V, roc, rho, P in zip(c["thrust"], c["airspeed"], c["climb_rate"], c["rho"], target):
        vx, vz, q = V * KT, roc / 60.0, T / (2 * rho * A)
        v = np.sqrt(q)
        for _ in range(100):  # fixed point on v = q / sqrt(vx^2 + (vz + v)^2)
            v = q / np.sqrt(vx**2 + (vz + v) ** 2)
        eta.append(4 * T * (v + vz) / HP / P)
    eff = p.get_val("efficiency")
    assert_near_equal(eff, eta, 1e-8)
    # hover factor is a figure of merit of a plausible size; forward-flight factors absorb profile and
    # parasite power, so one factor cannot reproduce all three powers
    assert 0.55 < eff[0] < 0.8
    assert eff[2] < eff[1] < eff[0]
    # the hover point is at ISA+27 degF, 6,025 ft
    assert c["rho"][0] == pytest.approx(isa(6025.0, 27.0).density_slug_ft3)


def test_calibration_power_scale_independent_and_follows_thrust():
    cfg = Config().with_overrides({"power.hover_thrust": 1500.0})
    p = om.Problem(reports=False)
    p.model.add_subsystem("cal", RotorCalibration(config=cfg), promotes=["*"])
    p.setup()
    p.run_model()
    # circular: calibration target, checks the calibration machinery only (it still closes at
    # another thrust)
    assert_near_equal(p.get_val("shaft_power", "hp"), [432.0, 607.0, 325.4], 1e-10)
    # more thrust for the same power: a higher hover figure of merit than the baseline's
    base = om.Problem(reports=False)
    base.model.add_subsystem("cal", RotorCalibration(), promotes=["*"])
    base.setup()
    base.run_model()
    assert p.get_val("efficiency")[0] > base.get_val("efficiency")[0]


def test_openmdao_horsepower_convention():
    """README: "OpenMDAO's hp is 745.7 W (mechanical horsepower is 745.69987 W; 2e-7 relative)"."""
    mech = 550.0 * 0.3048 * 0.45359237 * 9.80665  # W: 550 ft*lbf/s
    assert mech == pytest.approx(745.69987, abs=5e-6)
    assert om.convert_units(1.0, "hp", "W") == pytest.approx(745.7, rel=1e-12)
    assert om.convert_units(1.0, "hp", "W") / mech - 1.0 == pytest.approx(1.72e-7, abs=0.01e-7)  # "2e-7"
