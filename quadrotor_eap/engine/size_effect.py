"""SizeEffect: component efficiencies fall as the engine (its corrected flow) gets smaller."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


class SizeEffect(th.CachedState, om.ExplicitComponent):
    """Size (scale) effect on turbomachinery efficiency (paper Sec. IV.B: "engines of this size are
    inefficient"; PSFC rises as the engine is sized smaller).

    Correlation: the Moody scale-up formula for geometrically similar turbomachines,
    ``(1 - eta) / (1 - eta_ref) = (D_ref / D) ** n`` (L. F. Moody, "The propeller type turbine",
    Trans. ASCE 89, 1926; quoted for scale effects in S. L. Dixon & C. A. Hall, *Fluid Mechanics and
    Thermodynamics of Turbomachinery*, ch. 2, and the basis of the Reynolds/size corrections of
    Wiesner 1979 and Casey 1985 for centrifugal compressors). At the same tip speed and inlet state
    the flow scales with ``D**2``, so ``D ~ sqrt(Wc)`` and::

        eta = 1 - (1 - eta_ref) * (Wc_ref / Wc_eff) ** exponent,   exponent = n / 2
        Wc = W * sqrt(Tt_in / T_std) / (Pt_in / P_std)                 (corrected flow)
        Wc_eff = sqrt(Wc**2 + Wc_floor**2)                              (smooth floor)

    The smooth floor keeps the correlation finite (and its derivative zero) for an engine of zero
    size (h = 1); it changes ``Wc_eff`` by less than ``Wc_floor**2 / (2 Wc**2)`` relative. With
    ``exponent = 0`` (EngineConfig ``size_effects = false``) the efficiencies are the reference ones.
    The same form is applied to compressor and turbine, each with its own reference efficiency.

    Inputs
    ------
    W : air mass flow (lbm/s)
    Tt_in, Pt_in : compressor-face total temperature (degR) and pressure (psi)
    T_std, P_std : standard-day reference for corrected flow (degR, psi)
    Wc_ref : corrected flow at which the reference efficiencies hold (lbm/s)
    Wc_floor : smooth floor on corrected flow (lbm/s)
    exponent : size exponent on corrected flow (dimensionless)
    eff_c_ref, eff_t_ref : compressor / turbine efficiency at Wc_ref

    Outputs
    -------
    Wc : corrected air flow (lbm/s)
    eff_c, eff_t : size-corrected compressor / turbine efficiencies

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("W", val=np.ones(nn), units="lbm/s")
        self.add_input("Tt_in", val=518.67 * np.ones(nn), units="degR")
        self.add_input("Pt_in", val=14.696 * np.ones(nn), units="psi")
        self.add_input("T_std", val=518.67 * np.ones(nn), units="degR")
        self.add_input("P_std", val=14.696 * np.ones(nn), units="psi")
        self.add_input("Wc_ref", val=10.0 * np.ones(nn), units="lbm/s")
        self.add_input("Wc_floor", val=0.1 * np.ones(nn), units="lbm/s")
        self.add_input("exponent", val=0.125 * np.ones(nn))
        self.add_input("eff_c_ref", val=0.8 * np.ones(nn))
        self.add_input("eff_t_ref", val=0.88 * np.ones(nn))
        self.add_output("Wc", val=np.ones(nn), units="lbm/s")
        self.add_output("eff_c", val=0.8 * np.ones(nn))
        self.add_output("eff_t", val=0.88 * np.ones(nn))
        base = ["W", "Tt_in", "Pt_in", "T_std", "P_std"]
        th.declare_diag(self, "Wc", base, nn)
        th.declare_diag(self, "eff_c", base + ["Wc_ref", "Wc_floor", "exponent", "eff_c_ref"], nn)
        th.declare_diag(self, "eff_t", base + ["Wc_ref", "Wc_floor", "exponent", "eff_t_ref"], nn)

    def _state(self, i):
        if np.any(th.real(i["W"]) < 0.0):
            raise om.AnalysisError(f"{self.pathname}: input W = {th.real(i['W'])} lbm/s must be >= 0")
        if np.any(th.real(i["Wc_floor"]) <= 0.0) or np.any(th.real(i["Wc_ref"]) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: inputs Wc_floor and Wc_ref must be > 0")
        a = np.sqrt(i["Tt_in"] / i["T_std"]) * i["P_std"] / i["Pt_in"]
        Wc = i["W"] * a
        We = np.sqrt(Wc**2 + i["Wc_floor"] ** 2)
        s = (i["Wc_ref"] / We) ** i["exponent"]
        return a, Wc, We, s

    def compute(self, inputs, outputs):
        a, Wc, We, s = self._cached_state(inputs)
        outputs["Wc"] = Wc
        outputs["eff_c"] = 1.0 - (1.0 - inputs["eff_c_ref"]) * s
        outputs["eff_t"] = 1.0 - (1.0 - inputs["eff_t_ref"]) * s

    def compute_partials(self, inputs, J):
        i = inputs
        a, Wc, We, s = self._cached_state(i)
        dWc = {
            "W": a,
            "Tt_in": Wc / (2.0 * i["Tt_in"]),
            "T_std": -Wc / (2.0 * i["T_std"]),
            "P_std": Wc / i["P_std"],
            "Pt_in": -Wc / i["Pt_in"],
        }
        n = i["exponent"]
        ds_dWe = -n * s / We
        ds = {k: ds_dWe * Wc / We * v for k, v in dWc.items()}
        ds["Wc_floor"] = ds_dWe * i["Wc_floor"] / We
        ds["Wc_ref"] = n * s / i["Wc_ref"]
        ds["exponent"] = s * np.log(i["Wc_ref"] / We)
        for k, v in dWc.items():
            J["Wc", k] = v
        for e in ("c", "t"):
            loss = 1.0 - i[f"eff_{e}_ref"]
            for k, v in ds.items():
                J[f"eff_{e}", k] = -loss * v
            J[f"eff_{e}", f"eff_{e}_ref"] = s
