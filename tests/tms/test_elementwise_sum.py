"""ElementwiseSum (the cooling loop's pressure, power and mass sums) gives AddSubtractComp's numbers
bit for bit, with exact sparse partials (complex step)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.assert_utils import assert_check_partials

from quadrotor_eap.tms.elementwise_sum import ElementwiseSum


def _problem(comp, vals):
    p = om.Problem(reports=False)
    p.model.add_subsystem("s", comp, promotes=["*"])
    p.setup(force_alloc_complex=True)
    for k, v in vals.items():
        p.set_val(k, v)
    p.run_model()
    return p


def test_equals_add_subtract_comp_bitwise_and_partials():
    rng = np.random.default_rng(7)
    names = ["a", "b", "c", "d"]
    vals = {k: rng.normal(size=5) * 10.0 ** rng.integers(-3, 4) for k in names}
    ours = _problem(ElementwiseSum(output="y", inputs=names, vec_size=5, units="psi"), vals)
    ref = _problem(om.AddSubtractComp("y", names, vec_size=5, units="psi"), vals)
    np.testing.assert_array_equal(ours.get_val("y"), ref.get_val("y"))
    np.testing.assert_array_equal(ours.get_val("y"), ((vals["a"] + vals["b"]) + vals["c"]) + vals["d"])
    data = ours.check_partials(method="cs", out_stream=None)
    assert_check_partials(data, atol=1e-12, rtol=1e-12)


def test_scalar_default_size():
    p = _problem(ElementwiseSum(output="T", inputs=["T_amb", "dT"], units="degR"), {"T_amb": 500.0, "dT": 27.0})
    assert p.get_val("T").shape == (1,) and p.get_val("T")[0] == 527.0
