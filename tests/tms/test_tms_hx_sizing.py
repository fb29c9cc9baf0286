"""Paper Fig. 3: AU and weight linear in volume over 25-275 hp."""

from pathlib import Path

from quadrotor_eap.app.hx_sizing import hx_sizing_study


def test_hx_sizing_study(tmp_path):
    res = hx_sizing_study(tmp_path)
    assert res["r2_AU"] > 0.999 and res["r2_weight"] > 0.999
    assert abs(res["AUqV_deviation"]).max() < 5e-4  # paper: < 0.05 %
    assert res["Q_hp"][0] == 25.0 and res["Q_hp"][-1] == 275.0
    for p in res["paths"]:
        assert Path(p).stat().st_size > 0
    # rejected heat = load + pump work, so slightly above the load
    assert all(q >= h for q, h in zip(res["Q_rejected_hp"], res["Q_hp"]))
