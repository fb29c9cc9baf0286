"""The integrated multipoint system: every configuration converges cold, energy accounting closes,
the paper's headline ranges are reproduced within the stated tolerances."""
import numpy as np
import pytest

from quadrotor_eap.mission.profile import build_profile
from quadrotor_eap.model import QuadrotorModel
from quadrotor_eap.paper import PAPER

CONFIGS = ["all-engine", "all-electric", "h=0.5", "peaker-electric", "peaker-engine", "backup-electric",
           "backup-engine"]


@pytest.fixture(scope="module")
def model():
    return QuadrotorModel()


@pytest.fixture(scope="module")
def results(model):
    return {c: model.run(c, cold=True) for c in CONFIGS}


@pytest.mark.parametrize("name", CONFIGS)
def test_every_configuration_converges_from_the_default_state(results, name):
    r = results[name]
    assert r.converged, r.reason
    assert np.isfinite(r.range_nmi) and r.range_nmi > 0
    # the fixed powertrain weight is filled exactly
    assert r.weight_powertrain_lbm == pytest.approx(2524.0, rel=1e-9)


@pytest.mark.parametrize("name", CONFIGS)
def test_energy_accounting_closes(results, name):
    """Segment fuel and battery energy summed outside the model = stored fuel and battery energy."""
    r = results[name]
    prof = build_profile()
    t = prof.segment_durations(r.cruise_time_min * 60.0)
    nodes = prof.node_names
    ff = np.array([r.nodes[n]["fuel_flow_lbm_h"] for n in nodes])
    pb = np.array([r.nodes[n]["battery_power_kW"] for n in nodes])
    fuel = float(np.sum(ff[prof.segment_nodes] * t) / 3600.0)
    energy_kwh = float(np.sum(pb[prof.segment_nodes] * t) / 3600.0)
    assert fuel == pytest.approx(r.weight_fuel_lbm, rel=1e-12, abs=1e-9)
    # the battery carries at least the energy drawn; exactly when it is energy-limited
    cap = r.battery_capacity_kwh
    if r.c_rate_max < 4.99:   # below the power limit of 2 kW/kg at 400 Wh/kg (C = 5/h)
        assert energy_kwh == pytest.approx(cap, rel=1e-12, abs=1e-9)
    else:
        assert energy_kwh <= cap * (1 + 1e-12)


def test_headline_ranges_within_ten_percent(results):
    assert results["all-engine"].range_nmi == pytest.approx(PAPER["range_all_engine"].value, rel=0.10)
    assert results["all-electric"].range_nmi == pytest.approx(PAPER["range_all_electric"].value, rel=0.10)
    assert results["peaker-engine"].range_nmi == pytest.approx(PAPER["range_peaker_engine"].value, rel=0.10)
    assert results["backup-engine"].range_nmi == pytest.approx(PAPER["range_backup_engine"].value, rel=0.10)


def test_missing_subsystems_weigh_nothing(results):
    e = results["all-engine"]
    assert e.weight_electrical_lbm == 0.0 and e.weight_tms_lbm == 0.0 and e.weight_battery_lbm == 0.0
    a = results["all-electric"]
    assert a.weight_engine_lbm == 0.0 and a.weight_fuel_lbm == pytest.approx(0.0, abs=1e-9)


def test_reused_problem_gives_the_same_answer_warm_and_cold(model):
    warm = model.run("h=0.3")
    cold = model.run("h=0.3", cold=True)
    assert warm.converged and cold.converged
    assert warm.range_nmi == pytest.approx(cold.range_nmi, rel=1e-8)


def test_a_repeated_solve_keeps_the_converged_state(model):
    """The computed initial guesses are not re-applied when nothing changed: re-solving the same
    design costs far fewer Newton iterations than a cold start and gives the same numbers."""
    cold = model.run("h=0.4", cold=True)
    again = model.run("h=0.4")
    assert again.converged and cold.converged
    assert again.newton_iterations < 0.7 * cold.newton_iterations
    assert again.range_nmi == pytest.approx(cold.range_nmi, rel=1e-9)


def test_reference_size_scaling_equals_an_actual_size_electrical_system(model):
    """The chain solved at the reference size and scaled (size_scaling) equals the same chain sized
    and run at its actual size: battery power, every heat load, the electrical mass. README: "checks
    it to 1e-8"; measured 8e-16 relative, asserted 1e-12."""
    import openmdao.api as om

    from quadrotor_eap.electrical.system import ElectricalSystem
    r = model.run("h=0.3")
    sysp = model.problem()
    nn = len(r.nodes)
    p = om.Problem(reports=False)
    p.model.add_subsystem("el", ElectricalSystem(num_nodes=nn), promotes=["*"])
    p.setup()
    p.set_val("design_shaft_power", r.electrical_design_power_hp, units="hp")
    p.set_val("shaft_power", [r.nodes[n]["electric_power_hp"] for n in r.nodes], units="hp")
    p.run_model()
    size = sysp.get_val("electric_share.size_fraction")[0]
    for q in ("battery_chem_power", "battery_heat", "motor_heat", "driver_heat"):
        assert p.get_val(q, units="kW") == pytest.approx(size * sysp.get_val(f"electrical.{q}", units="kW"),
                                                         rel=1e-12, abs=1e-12), q
    assert p.get_val("mass", units="lbm")[0] == pytest.approx(r.weight_electrical_lbm, rel=1e-12)


def test_backup_electric_range_follows_the_all_engine_fuel_economy(results):
    """README, "Electrical backup (164 vs 83 nmi)": hardware 917 lbm leaves a 511 lbm reserve battery
    (C = 2.97) and 1096 lbm of fuel, flown with the all-engine fuel economy. The paper's 83 nmi is not
    the target (the README explains why it is not recoverable); the README's own figures are, at
    tolerances that can fail, and the range is recomputed by hand from the all-engine design."""
    b, e = results["backup-electric"], results["all-engine"]
    assert b.converged and e.converged
    assert b.range_nmi == pytest.approx(164.0, abs=0.5)
    assert b.weight_hardware_lbm == pytest.approx(917.0, abs=0.5)
    assert b.weight_battery_lbm == pytest.approx(511.0, abs=0.5)
    assert b.weight_fuel_lbm == pytest.approx(1096.0, abs=0.5)
    assert b.c_rate_max == pytest.approx(2.97, abs=0.005)
    # the same engine at the same node powers: the all-engine fuel flow at every node of the flights;
    # the reserve is flown on the backup battery
    for n in b.nodes:
        want = 0.0 if n == "reserve" else e.nodes[n]["fuel_flow_lbm_h"]
        assert b.nodes[n]["fuel_flow_lbm_h"] == pytest.approx(want, rel=1e-9, abs=1e-9), n
    # so the range difference is the fuel difference, less the all-engine reserve fuel, burnt in the
    # cruises (one per flight) at the cruise ground speed:
    # R_e - R_b = V_ground (F_e - F_b - ff_reserve t_reserve) / (n_flights ff_cruise)
    prof = build_profile()
    v_ground = [s.ground_speed_kn for s in prof.segments if s.is_cruise][0]
    t_reserve_h = sum(s.time_s for s in prof.segments if s.node == "reserve") / 3600.0
    ff = e.nodes["cruise"]["fuel_flow_lbm_h"]
    reserve_fuel = e.nodes["reserve"]["fuel_flow_lbm_h"] * t_reserve_h
    d_range = v_ground * (e.weight_fuel_lbm - b.weight_fuel_lbm - reserve_fuel) / (prof.n_flights * ff)
    assert b.range_nmi == pytest.approx(e.range_nmi - d_range, rel=1e-8)


def test_all_electric_weights_term_by_term(results, model):
    """README, "Electrical weight (238 vs 265 lbm), term by term" and "TMS weight (52.9 vs 55 lbm),
    term by term", and "our hardware is 23 lbm lighter (547 vs 570 lbm)": the README's own figures
    (not the paper's), at the precision it prints them."""
    from quadrotor_eap.npss_map import read_map
    r = results["all-electric"]
    assert r.converged
    model.run("all-electric")
    p = model.problem()
    parts = {q: p.get_val(f"electrical.{q}_mass", units="lbm")[0] for q in ("motor", "driver", "cable", "breaker")}
    for q, readme in (("motor", 76.8), ("driver", 115.5), ("cable", 36.5), ("breaker", 8.8)):
        assert parts[q] == pytest.approx(readme, abs=0.05), q
    assert r.weight_electrical_lbm == pytest.approx(sum(parts.values()), rel=1e-12)
    assert r.weight_electrical_lbm == pytest.approx(238.0, abs=0.5)
    # TMS: 4 motor loops x (HX 4.08 + pump 3.14) = 28.9 lbm, battery loop HX 15.3 + pump 8.7 = 24.0 lbm
    s_weight = read_map("hx_air_pgw30.map").scalars["sWeight"]
    hx_m, hx_b = (s_weight * r.tms[f"{lp}_loop_hx_volume_ft3"] for lp in ("motor", "battery"))
    pump_m, pump_b = r.tms["motor_loop_pump_mass_lbm"], r.tms["battery_loop_pump_mass_lbm"]
    assert (hx_m, pump_m, hx_b, pump_b) == pytest.approx((4.08, 3.14, 15.3, 8.7), abs=0.05)
    assert 4 * (hx_m + pump_m) == pytest.approx(28.9, abs=0.05) and hx_b + pump_b == pytest.approx(24.0, abs=0.05)
    assert r.weight_tms_lbm == pytest.approx(4 * (hx_m + pump_m) + hx_b + pump_b, rel=1e-12)
    assert r.weight_tms_lbm == pytest.approx(52.9, abs=0.05)
    assert r.weight_hardware_lbm == pytest.approx(547.0, abs=0.5)
    assert r.range_nmi == pytest.approx(32.05, abs=0.005)        # the conventions table's baseline
