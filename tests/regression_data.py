"""The model's own numbers, frozen: collect them, or rewrite the frozen file.

``collect()`` solves every configuration of the paper (the hybridization grid h = 0 ... 1, both
peakers, both backups; each from the default initial state) and the power-sensitivity grid (power
scale 0.9, 1.0, 1.1 x the hybridization grid), and returns their headline outputs: the ranges, every
weight, PSFC, C-rate, battery power, the TMS design values, and the mission-node powers and
temperatures. ``tests/test_regression.py`` compares them with ``tests/data/regression.json`` at a
relative 1e-6.

The frozen file changes only by running this script explicitly, and the change shows in the diff::

    python tests/regression_data.py --update      # rewrite tests/data/regression.json
    python tests/regression_data.py               # print what differs from the frozen file
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

DATA = Path(__file__).with_name("data") / "regression.json"

#: configurations frozen with every output (names as ``quadrotor-eap design --config``)
CONFIGURATIONS = tuple(f"h={0.1 * i:.1f}" for i in range(11)) + (
    "peaker-electric",
    "peaker-engine",
    "backup-electric",
    "backup-engine",
)
POWER_SCALES = (0.9, 1.0, 1.1)
#: scalar result fields that are not model outputs (timings, solver statistics)
NOT_FROZEN = ("solve_time_s", "residual_norm", "newton_iterations", "attempts")
#: the outputs frozen for every power-sensitivity design
POWER_FIELDS = (
    "range_nmi",
    "weight_hardware_lbm",
    "weight_battery_lbm",
    "weight_fuel_lbm",
    "c_rate_max",
    "psfc_design_lbm_per_hp_hr",
)
#: relative tolerance of the comparison; absolute floor for values that are zero
RTOL, ATOL = 1e-6, 1e-9


def _clean(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None if math.isnan(v) else ("inf" if v > 0 else "-inf")
    return v


def _design_record(r) -> dict:
    rec = {k: _clean(v) for k, v in r.flat().items() if k not in NOT_FROZEN}
    rec["tms"] = {k: _clean(v) for k, v in r.tms.items()}
    rec["nodes"] = {n: {k: _clean(v) for k, v in d.items()} for n, d in r.nodes.items()}
    return rec


def collect() -> dict:
    """Headline outputs of every configuration and of the power-sensitivity grid (cold starts)."""
    from quadrotor_eap.model import QuadrotorModel

    m = QuadrotorModel()
    designs = {name: _design_record(m.run(name, cold=True)) for name in CONFIGURATIONS}
    power = {}
    for s in POWER_SCALES:
        for i in range(11):
            r = m.run(f"h={0.1 * i:.1f}", power_scale=s, cold=True)
            power[f"h={0.1 * i:.1f} x{s:g}"] = {k: _clean(getattr(r, k)) for k in POWER_FIELDS + ("status",)}
    return {
        "about": "quadrotor-eap frozen outputs; regenerate with: python tests/regression_data.py --update",
        "rtol": RTOL,
        "designs": designs,
        "power_sensitivity": power,
    }


def differences(frozen, now, path="", rtol=RTOL, atol=ATOL) -> list[str]:
    """Every leaf of ``now`` that differs from ``frozen`` (numbers beyond rtol/atol, anything else
    unequal), as ``path: frozen -> now`` lines; keys present in one only are differences too."""
    out = []
    if isinstance(frozen, dict) and isinstance(now, dict):
        for k in sorted(set(frozen) | set(now)):
            p = f"{path}.{k}" if path else k
            if k not in frozen or k not in now:
                out.append(f"{p}: {'missing in the frozen file' if k not in frozen else 'no longer produced'}")
            else:
                out += differences(frozen[k], now[k], p, rtol, atol)
        return out
    num = (int, float)
    if isinstance(frozen, num) and isinstance(now, num) and not isinstance(frozen, bool) and not isinstance(now, bool):
        if abs(now - frozen) > max(atol, rtol * abs(frozen)):
            rel = (now - frozen) / frozen if frozen else math.inf
            out.append(f"{path}: {frozen!r} -> {now!r} ({rel:+.3g} relative)")
        return out
    if frozen != now:
        out.append(f"{path}: {frozen!r} -> {now!r}")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--update", action="store_true", help="rewrite the frozen file with the model's outputs")
    args = ap.parse_args(argv)
    now = collect()
    if args.update:
        DATA.parent.mkdir(parents=True, exist_ok=True)
        DATA.write_text(json.dumps(now, indent=1, sort_keys=True) + "\n")
        print(f"wrote {DATA}")
        return 0
    diff = differences(json.loads(DATA.read_text()), json.loads(json.dumps(now)))
    print("\n".join(diff) if diff else "no differences")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())
