"""Mission profile (Table 1) and the ISA model used for its nodes."""

import numpy as np
import pytest

from quadrotor_eap.config import Config
from quadrotor_eap.mission import NODE_NAMES, MissionProfile, build_profile
from quadrotor_eap.mission.atmosphere import isa


def test_isa_reference_values():
    # US Standard Atmosphere 1976 table values
    a0 = isa(0.0)
    assert a0.density_slug_ft3 == pytest.approx(0.0023769, rel=1e-4)
    assert a0.temperature_degR == pytest.approx(518.67, rel=1e-6)
    a10 = isa(10000.0)
    assert a10.density_slug_ft3 == pytest.approx(0.0017556, rel=2e-4)
    assert a10.pressure_psi == pytest.approx(10.108, rel=1e-3)
    hot = isa(10000.0, 27.0)
    assert hot.pressure_psi == pytest.approx(a10.pressure_psi)
    assert hot.density_slug_ft3 == pytest.approx(
        a10.density_slug_ft3 * a10.temperature_degR / (a10.temperature_degR + 27.0)
    )
    with pytest.raises(ValueError, match="troposphere"):
        isa(40000.0)


def test_segments_and_nodes():
    prof = build_profile()
    assert isinstance(prof, MissionProfile)
    assert prof.node_names == NODE_NAMES
    assert prof.num_segments == 2 * 9 + 1
    assert prof.climb_time_s == pytest.approx((10000.0 - 6050.0) / 900.0 * 60.0)
    assert [s.number for s in prof.segments] == list(range(1, 10)) * 2 + [10]
    assert prof.cruise_mask.sum() == 2
    fixed = prof.segment_fixed_time
    one_flight = 15 + 30 + 10 + prof.climb_time_s + 10 + 30 + 30 + 15
    assert fixed.sum() == pytest.approx(2 * one_flight + 1200.0)
    assert prof.segment_durations(600.0).sum() == pytest.approx(2 * one_flight + 1200.0 + 2 * 600.0)
    # nodes: Table 2 powers, taxi 10 % hover, ISA + 27 degF everywhere
    assert prof.node_array("power_hp").tolist() == pytest.approx([43.2, 432.0, 607.0, 325.4, 325.4])
    assert set(prof.node_array("delta_isa_degR")) == {27.0}
    assert prof.node("climb").altitude_ft == pytest.approx(8025.0)
    assert prof.node("reserve").kind == "cruise"
    for s in prof.segments:
        assert s.node_index == prof.node_index(s.node)
        if s.node in ("climb", "cruise", "reserve"):
            assert s.ground_speed_kn == pytest.approx(s.airspeed_kn - 10.0)
        else:
            assert s.ground_speed_kn == 0.0
        assert s.counts_for_range == (s.flight > 0 and s.node in ("climb", "cruise"))
    assert "reserve" in prof.table(500.0)


def test_profile_follows_config_and_validates():
    cfg = Config().with_overrides({"mission.headwind": 0.0, "mission.climb_rate": 1000.0, "mission.n_flights": 3.0})
    prof = build_profile(cfg)
    assert prof.num_segments == 28
    assert prof.climb_time_s == pytest.approx(3950.0 / 1000.0 * 60.0)
    assert all(s.ground_speed_kn == s.airspeed_kn for s in prof.segments)
    with pytest.raises(ValueError, match="n_flights"):
        build_profile(Config().with_overrides({"mission.n_flights": 1.5}))
    with pytest.raises(ValueError, match="headwind"):
        build_profile(Config().with_overrides({"mission.headwind": 95.0}))
    with pytest.raises(ValueError, match="unknown node"):
        prof.node_index("loiter")
    assert np.all(prof.segment_nodes < prof.num_nodes)
