"""The model's own outputs, frozen (issue 14): every configuration's headline numbers and the
power-sensitivity grid, compared with ``tests/data/regression.json`` at a relative 1e-6.

A change of any default assumption by a fraction of a percent (the headwind 10 -> 10.2 kt, say)
fails here on its own. When a change of the numbers is intended, regenerate the file explicitly
(``python tests/regression_data.py --update``) so the change shows in the diff.
"""

import json

import pytest
from regression_data import DATA, collect, differences


@pytest.fixture(scope="module")
def frozen_and_now():
    return json.loads(DATA.read_text()), json.loads(json.dumps(collect()))


def test_every_frozen_output_is_reproduced(frozen_and_now):
    frozen, now = frozen_and_now
    diff = differences(frozen, now)
    assert not diff, (
        f"{len(diff)} outputs differ from {DATA.name} (if intended: python "
        "tests/regression_data.py --update):\n" + "\n".join(diff[:40])
    )


def test_the_frozen_file_covers_every_configuration(frozen_and_now):
    frozen, _ = frozen_and_now
    d = frozen["designs"]
    assert len(d) == 15 and len(frozen["power_sensitivity"]) == 33
    # each design record holds the weights, the TMS design values and the node temperatures
    ae = d["h=1.0"]
    assert ae["weight_tms_lbm"] > 0 and ae["tms"] and "cruise" in ae["nodes"]
    assert any("T_" in k or "degF" in k for k in ae["nodes"]["cruise"])


def test_a_small_assumption_change_is_caught():
    """The comparison is tight enough: a 2 % headwind change (10 -> 10.2 kt, 0.3 % of the range)
    moves the frozen ranges far beyond the tolerance."""
    from quadrotor_eap.config import Config
    from quadrotor_eap.model import QuadrotorModel

    frozen = json.loads(DATA.read_text())["designs"]
    r = QuadrotorModel(Config().with_overrides({"mission.headwind": 10.2})).run("h=0.5", cold=True)
    d = differences({"range_nmi": frozen["h=0.5"]["range_nmi"]}, {"range_nmi": r.range_nmi})
    assert d and "range_nmi" in d[0]
