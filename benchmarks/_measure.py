"""One measure of benchmarks/run_all.py, run in a fresh process against whichever quadrotor_eap
is first on PYTHONPATH (the working tree, or a baseline checkout); prints one JSON line.

    python benchmarks/_measure.py warm|switching|engine_point|design|study NAME OUT_DIR
"""
from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time

os.environ.setdefault("OPENMDAO_REPORTS", "0")


def warm(repeats: int = 7) -> dict:
    from quadrotor_eap.model import QuadrotorModel
    m = QuadrotorModel()
    out = {}
    t0 = time.perf_counter()
    r = m.run("all-electric")
    out["cold_s"] = time.perf_counter() - t0
    assert r.converged, r.reason
    for name in ("all-electric", "h=0.5"):
        m.run(name)
        ts = []
        for _ in range(repeats):
            t = time.perf_counter()
            res = m.run(name)
            ts.append(time.perf_counter() - t)
            assert res.converged, res.reason
        out[name] = statistics.median(ts)
    # a warm re-solve after a small change of the inputs (a sweep's or an optimizer's next point)
    ts = []
    for k in range(repeats):
        t = time.perf_counter()
        res = m.run("all-electric", power_scale=1.0 + 0.002 * (1 + k % 3))
        ts.append(time.perf_counter() - t)
        assert res.converged, res.reason
    out["perturbed"] = statistics.median(ts)
    return out


def switching() -> dict:
    from quadrotor_eap.model import QuadrotorModel
    m = QuadrotorModel()
    m.run("all-electric")
    seq = ["h=0.2", "peaker-electric", "h=0.8", "backup-engine", "all-electric", "peaker-engine"] * 2
    ts = []
    for name in seq:
        t = time.perf_counter()
        res = m.run(name)
        ts.append(time.perf_counter() - t)
        assert res.converged, res.reason
    return {"switching": statistics.median(ts)}


def _engine_point(n_warm: int, num_nodes: int) -> float:
    import numpy as np
    import openmdao.api as om
    from quadrotor_eap.config import Config
    from quadrotor_eap.engine import DESIGN_INPUTS, DESIGN_SOURCES, EngineDesign, EngineOffDesign
    cfg = Config()
    t_isa = 518.67 - 0.00356616 * cfg.design.altitude
    T, P = t_isa + cfg.design.powertrain_delta_isa, 14.696 * (t_isa / 518.67) ** 5.2559
    des = om.Problem(reports=False)
    des.model.add_subsystem("eng", EngineDesign(config=cfg), promotes=["*"])
    des.setup()
    des.set_val("T_amb", T, units="degR")
    des.set_val("P_amb", P, units="psi")
    des.run_model()
    off = om.Problem(reports=False)
    off.model.add_subsystem("eng", EngineOffDesign(num_nodes=num_nodes, config=cfg), promotes=["*"])
    off.setup()
    for name, units in DESIGN_INPUTS:
        off.set_val(name, des.get_val(DESIGN_SOURCES[name], units=units), units=units)
    off.set_val("T_amb", T, units="degR")
    off.set_val("P_amb", P, units="psi")
    off.set_val("V", cfg.power.cruise_speed, units="kn")
    spread = np.linspace(0.6, 1.0, num_nodes) if num_nodes > 1 else np.ones(1)
    off.set_val("shaft_power", cfg.power.cruise_power * spread, units="hp")
    off.run_model()
    powers = cfg.power.cruise_power * (1.0 + 0.01 * np.sin(np.arange(n_warm)))
    t0 = time.perf_counter()
    for pw in powers:
        off.set_val("shaft_power", pw * spread, units="hp")
        off.run_model()
    return (time.perf_counter() - t0) / n_warm


def engine_point(n_warm: int = 50) -> dict:
    """Warm off-design engine point (EngineOffDesign alone, as benchmarks/engine_point.py); also per
    point of a 20-node vectorized solve."""
    return {"engine_point": _engine_point(n_warm, 1),
            "engine_point_nn20_per_point": _engine_point(n_warm // 2, 20) / 20}


def _tree() -> str:
    import quadrotor_eap
    return os.path.dirname(os.path.dirname(os.path.abspath(quadrotor_eap.__file__)))


def _cli(args: list[str], env_drop=("MPLBACKEND",)) -> float:
    """Wall time of ``python -m quadrotor_eap ARGS``, run in the tree this process imported (``-m``
    puts the working directory first on sys.path, before PYTHONPATH)."""
    env = {k: v for k, v in os.environ.items() if k not in env_drop}
    tree = _tree()
    env["PYTHONPATH"] = tree
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", "import sys, quadrotor_eap; print(quadrotor_eap.__file__)"],
                       env=env, cwd=tree, capture_output=True, text=True, check=True)
    if not os.path.abspath(r.stdout.strip()).startswith(tree + os.sep):
        raise RuntimeError(f"the CLI would import {r.stdout.strip()}, not the tree {tree}")
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "quadrotor_eap", *args], check=True, env=env, cwd=tree,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def design(repeats: int = 3) -> dict:
    return {"design": min(_cli(["design"]) for _ in range(repeats))}


def study(name: str, out: str) -> dict:
    return {f"study_{name}": _cli(["study", name, "--out", out, "--quiet"])}


if __name__ == "__main__":
    what = sys.argv[1]
    fn = {"warm": warm, "switching": switching, "engine_point": engine_point, "design": design,
          "study": study}[what]
    res = fn(*sys.argv[2:])
    res["tree"] = _tree()
    print(json.dumps(res))
