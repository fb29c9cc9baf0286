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
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from engine_point import build, warm_time  # the same set-up as benchmarks/engine_point.py

    _des, off = build(num_nodes)
    off.run_model()
    return warm_time(off, n_warm, num_nodes)


def engine_point(n_warm: int = 50) -> dict:
    """Warm off-design engine point (EngineOffDesign alone, as benchmarks/engine_point.py); also per
    point of a 20-node vectorized solve."""
    return {
        "engine_point": _engine_point(n_warm, 1),
        "engine_point_nn20_per_point": _engine_point(n_warm // 2, 20) / 20,
    }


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
    r = subprocess.run(
        [sys.executable, "-c", "import sys, quadrotor_eap; print(quadrotor_eap.__file__)"],
        env=env,
        cwd=tree,
        capture_output=True,
        text=True,
        check=True,
    )
    if not os.path.abspath(r.stdout.strip()).startswith(tree + os.sep):
        raise RuntimeError(f"the CLI would import {r.stdout.strip()}, not the tree {tree}")
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "quadrotor_eap", *args],
        check=True,
        env=env,
        cwd=tree,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    return time.perf_counter() - t0


def design(repeats: int = 3) -> dict:
    """The design process as this environment runs it, and as a default Python runs it: this
    machine's environment sets PYTHONDONTWRITEBYTECODE=1, so every process compiles the package's
    ~270 modules again; a default Python caches their bytecode in ``__pycache__`` (git-ignored) at
    the first run, which the second measure does once, untimed, before its repeats."""
    res = {"design": min(_cli(["design"]) for _ in range(repeats))}
    drop = ("MPLBACKEND", "PYTHONDONTWRITEBYTECODE")
    _cli(["design"], env_drop=drop)  # writes the bytecode cache
    res["design_cached"] = min(_cli(["design"], env_drop=drop) for _ in range(repeats))
    return res


def study(name: str, out: str) -> dict:
    return {f"study_{name}": _cli(["study", name, "--out", out, "--quiet"])}


if __name__ == "__main__":
    what = sys.argv[1]
    fn = {"warm": warm, "switching": switching, "engine_point": engine_point, "design": design, "study": study}[what]
    res = fn(*sys.argv[2:])
    res["tree"] = _tree()
    print(json.dumps(res))
