"""Design-point ratings of the electrical chain (the pyCycle 'design' calculation)."""

import numpy as np
import openmdao.api as om

from ._perunit import KW_PER_W, check_efficiency, check_positive, who
from .cable import cable_rated_drop

#: Ratings passed from the design instance (``ElectricalSizing``) to off-design instances
#: (``ElectricalPerformance``), explicitly connected, pyCycle style.
RATING_NAMES = (
    "motor_rated_power",
    "driver_rated_power",
    "branch_rated_current",
    "branch_breaker_rated_power",
    "branch_breaker_rated_drop",
    "main_breaker_rated_current",
    "main_breaker_rated_power",
    "main_breaker_rated_drop",
    "battery_rated_power",
    "rated_load_power",
    "rated_load_voltage",
    "rated_series_drop",
)

_UNITS = {
    "motor_rated_power": "kW",
    "driver_rated_power": "kW",
    "branch_rated_current": "A",
    "branch_breaker_rated_power": "kW",
    "branch_breaker_rated_drop": "V",
    "main_breaker_rated_current": "A",
    "main_breaker_rated_power": "kW",
    "main_breaker_rated_drop": "V",
    "battery_rated_power": "kW",
    "rated_load_power": "kW",
    "rated_load_voltage": "V",
    "rated_series_drop": "V",
}

_DOC = {
    "motor_rated_power": "rated shaft power per motor",
    "driver_rated_power": "rated AC output power per driver (= rated motor input)",
    "branch_rated_current": "design current of each rotor branch (branch breaker and cable)",
    "branch_breaker_rated_power": "design input power per branch breaker",
    "branch_breaker_rated_drop": "branch breaker voltage drop at its rated current",
    "main_breaker_rated_current": "design current of the battery breaker (= bus current)",
    "main_breaker_rated_power": "design input power of the battery breaker",
    "main_breaker_rated_drop": "battery breaker voltage drop at its rated current",
    "battery_rated_power": "battery chemical power at the design discharge (V0 I_r)",
    "rated_load_power": "DC power of all drivers at design",
    "rated_load_voltage": "voltage at the drivers at design",
    "rated_series_drop": "total drop battery -> drivers at rated current",
}

_INPUTS = (
    ("design_shaft_power", "kW", 452.6),
    ("motor_efficiency", None, 0.96),
    ("driver_efficiency", None, 0.95),
    ("breaker_efficiency", None, 0.995),
    ("battery_efficiency", None, 0.944),
    ("battery_voltage", "V", 1000.0),
    ("cable_length", "m", 5.0),
    ("cable_resistivity", "ohm*m", 2.0e-8),
    ("cable_current_density", "A/m**2", 4.0e6),
    ("cable_conductors", None, 2.0),
)


class _Q:
    """A value with its gradient w.r.t. the component's inputs (hand chain rule, complex-step safe)."""

    def __init__(self, v, g):
        self.v, self.g = v, g

    def __add__(self, o):
        return _Q(self.v + o.v, self.g + o.g)

    def __sub__(self, o):
        return _Q(self.v - o.v, self.g - o.g)

    def __mul__(self, o):
        if isinstance(o, _Q):
            return _Q(self.v * o.v, self.v * o.g + o.v * self.g)
        return _Q(self.v * o, self.g * o)

    __rmul__ = __mul__

    def __truediv__(self, o):
        if isinstance(o, _Q):
            return _Q(self.v / o.v, self.g / o.v - self.v * o.g / o.v**2)
        return _Q(self.v / o, self.g / o)


class ElectricalRatings(om.ExplicitComponent):
    """Ratings of every element from the electrical share of the design shaft power (top of climb).

    The chain is explicit at the design point because each element is sized to run exactly at its
    Table 3 efficiency there (per branch, ``n`` branches)::

        P_m = P / n                  motor rating (shaft)         P_d = P_m / eta_m   driver rating (AC out)
        P_di = P_d / eta_d           driver DC input
        V_t = eta_bat V0             battery terminal (eta = terminal / chemical = V_t / V0)
        V_bus = eta_br V_t           after the battery breaker    V_c = eta_br V_bus  after a branch breaker
        V_load = V_c - rho N L J     at the drivers (cable drop at rated current, see Cable)
        I_b = P_di / V_load          branch current;  bus / battery current n I_b
        battery rated (chemical) power V0 n I_b;  breakers' rated powers V_t n I_b, V_bus I_b;
        breaker rated drops (1 - eta_br) V_t, (1 - eta_br) V_bus;
        rated_series_drop = V0 - V_load.

    Architecture (our reading of paper Fig. 6): battery -> battery breaker -> DC bus -> per rotor:
    breaker -> 5 m cable -> driver -> motor -> gearbox. A breaker at the bus end of each feeder lets a
    failed branch be isolated (the paper's rotor-to-rotor redundancy).

    Every rating is proportional to ``design_shaft_power``; zero gives zero ratings (no electrical
    system) while the voltages stay defined. Negative power or efficiencies outside (0, 1] raise a
    ValueError naming this component.

    Options: ``num_branches`` (rotors).

    Inputs: ``design_shaft_power`` (kW, electrical share of the design shaft power);
    ``motor_efficiency``, ``driver_efficiency``, ``breaker_efficiency``, ``battery_efficiency`` (-);
    ``battery_voltage`` (V, open circuit); ``cable_length`` (m); ``cable_resistivity`` (ohm*m);
    ``cable_current_density`` (A/m**2); ``cable_conductors`` (-).

    Outputs: see ``RATING_NAMES`` (kW, A, V as named).
    """

    def initialize(self):
        self.options.declare("num_branches", default=4, types=int, lower=1, desc="rotor branches")

    def setup(self):
        for name, units, val in _INPUTS:
            self.add_input(name, val=val, units=units)
        for name in RATING_NAMES:
            self.add_output(name, val=1.0, units=_UNITS[name], desc=_DOC[name])
        self._declared = set()
        # sparsity: the structural pattern of the chain at the default (nonzero) inputs
        ref = {name: np.array([val]) for name, _, val in _INPUTS}
        for name, q in self._chain(ref).items():
            wrt = [iname for (iname, _, _), gi in zip(_INPUTS, q.g) if gi != 0.0]
            if wrt:
                self.declare_partials(name, wrt)
            self._declared.update((name, w) for w in wrt)

    def _chain(self, inputs):
        n_in = len(_INPUTS)
        x = {}
        for i, (name, _, _) in enumerate(_INPUTS):
            g = np.zeros(n_in, dtype=inputs[name].dtype)
            g[i] = 1.0
            x[name] = _Q(inputs[name][0], g)
        n = self.options["num_branches"]
        one = _Q(1.0, np.zeros(n_in))
        p_m = x["design_shaft_power"] / n
        p_d = p_m / x["motor_efficiency"]
        p_di = p_d / x["driver_efficiency"]
        v0 = x["battery_voltage"]
        v_t = x["battery_efficiency"] * v0
        eb = x["breaker_efficiency"]
        v_bus = eb * v_t
        v_c = eb * v_bus
        drop, ddrop = cable_rated_drop(
            x["cable_resistivity"].v, x["cable_conductors"].v, x["cable_length"].v, x["cable_current_density"].v
        )
        g = np.zeros(n_in, dtype=v_c.g.dtype)
        for name, dd in zip(("cable_resistivity", "cable_conductors", "cable_length", "cable_current_density"), ddrop):
            g[[k for k, (nm, _, _) in enumerate(_INPUTS) if nm == name][0]] = dd
        v_load = v_c - _Q(drop, g)
        if not np.real(v_load.v) > 0.0:
            raise ValueError(
                f"{who(self)}: the cable drop ({np.real(drop):.4g} V at rated current) leaves no "
                f"voltage at the drivers; check cable_resistivity / cable_current_density / "
                f"cable_length"
            )
        i_b = p_di / v_load / KW_PER_W
        out = {
            "motor_rated_power": p_m,
            "driver_rated_power": p_d,
            "branch_rated_current": i_b,
            "branch_breaker_rated_power": v_bus * i_b * KW_PER_W,
            "branch_breaker_rated_drop": (one - eb) * v_bus,
            "main_breaker_rated_current": i_b * n,
            "main_breaker_rated_power": v_t * i_b * (n * KW_PER_W),
            "main_breaker_rated_drop": (one - eb) * v_t,
            "battery_rated_power": v0 * i_b * (n * KW_PER_W),
            "rated_load_power": p_di * n,
            "rated_load_voltage": v_load,
            "rated_series_drop": v0 - v_load,
        }
        return out

    def _check(self, inputs):
        if not np.real(inputs["design_shaft_power"][0]) >= 0.0:
            raise ValueError(
                f"{who(self)}: input 'design_shaft_power' must be >= 0 kW (0: no electrical "
                f"system), got {np.real(inputs['design_shaft_power'][0]):g}"
            )
        for name in ("motor_efficiency", "driver_efficiency", "breaker_efficiency", "battery_efficiency"):
            check_efficiency(self, name, inputs[name])
        for name in (
            "battery_voltage",
            "cable_length",
            "cable_resistivity",
            "cable_current_density",
            "cable_conductors",
        ):
            check_positive(self, name, inputs[name])

    def compute(self, inputs, outputs):
        self._check(inputs)
        for name, q in self._chain(inputs).items():
            outputs[name] = q.v

    def compute_partials(self, inputs, J):
        for name, q in self._chain(inputs).items():
            for i, (iname, _, _) in enumerate(_INPUTS):
                if (name, iname) in self._declared:
                    J[name, iname] = q.g[i]
