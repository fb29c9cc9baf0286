"""Many designs at once (issue 18): is one Problem over N designs faster than a case loop on one
reused Problem? Measured, two ways.

1. **A case dimension under one Newton** (what vectorizing the design points over cases gives the
   solver: one Newton, one block-diagonal Jacobian for N independent cases). The engine off-design
   group is already vectorized over its points (``num_nodes``), so ``EngineOffDesign(num_nodes=N)``
   fed N different demanded powers *is* N independent engine cases under one Newton. Timed: one warm
   solve of the N-point group against N warm solves of N one-point groups (the same N powers, each
   from its own last solution), N = 1, 4, 16; the results compared.
2. **N copies of the whole system in one Problem** (``QuadrotorSystem`` N times under one Group,
   each with its own nested Newton solvers): one cold ``run_model`` of the N-copy Problem against N
   cold solves of one reused single-copy Problem (the sweeps' way), N = 1, 4, 16; ranges compared.

    python benchmarks/many_designs.py [--n 1 4 16] [--skip-system]

Prints a table and the conclusion.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

os.environ.setdefault("OPENMDAO_REPORTS", "0")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def _engine_powers(n, cfg, k):
    """N demanded powers (60-100 % of cruise, shifted a little with ``k`` for a warm re-solve)."""
    base = np.linspace(0.6, 1.0, n) if n > 1 else np.ones(1)
    return cfg.power.cruise_power * base * (1.0 + 0.01 * np.sin(k + 1.0))


def engine_case_dimension(ns, repeats=20):
    """Per N: (N, one warm N-point solve, N warm one-point solves, max relative fuel-flow difference).
    Each of the N one-point cases has its own Problem (warm from its own last solution, as each
    column of the N-point solve is), so both arms solve the same N small steps."""
    from engine_point import build

    from quadrotor_eap.config import Config

    cfg = Config()
    rows = []
    for n in ns:
        _dn, vec = build(n, cfg)
        vec.run_model()
        ones = []
        for j in range(n):
            _d1, one = build(1, cfg)
            one.set_val("shaft_power", _engine_powers(n, cfg, -1)[j], units="hp")
            one.run_model()
            ones.append(one)
        t0 = time.perf_counter()
        for k in range(repeats):
            vec.set_val("shaft_power", _engine_powers(n, cfg, k), units="hp")
            vec.run_model()
        t_vec = (time.perf_counter() - t0) / repeats
        fuel_vec = vec.get_val("fuel_flow", units="lbm/h").copy()
        t0 = time.perf_counter()
        for k in range(repeats):
            for one, pw in zip(ones, _engine_powers(n, cfg, k)):
                one.set_val("shaft_power", pw, units="hp")
                one.run_model()
        t_loop = (time.perf_counter() - t0) / repeats
        fuel = np.array([float(one.get_val("fuel_flow", units="lbm/h")[0]) for one in ones])
        err = float(np.max(np.abs(fuel - fuel_vec) / np.abs(fuel_vec)))
        rows.append((n, t_vec, t_loop, err))
    return rows


def _system_problem(n, cfg):
    import openmdao.api as om

    from quadrotor_eap.system import QuadrotorSystem

    p = om.Problem(reports=False)
    for i in range(n):
        p.model.add_subsystem(f"c{i}", QuadrotorSystem(config=cfg))
    p.setup()
    p.final_setup()
    return p


def system_copies(ns):
    from quadrotor_eap.app.runner import QuadrotorModel
    from quadrotor_eap.config import Config
    from quadrotor_eap.configurations import hybrid
    from quadrotor_eap.system import set_architecture

    cfg = Config()
    hs = [0.2, 0.5, 0.8, 1.0]
    rows = []
    m = QuadrotorModel(cfg)
    m.run("h=0.5")  # set up outside the timing
    for n in ns:
        cases = [
            (hybrid(hs[i % len(hs)], cfg), 0.9 + 0.2 * (i // len(hs)) / max(1, (n - 1) // len(hs))) for i in range(n)
        ]
        t0 = time.perf_counter()
        p = _system_problem(n, cfg)
        t_setup = time.perf_counter() - t0
        for i, (arch, s) in enumerate(cases):
            set_architecture(p, arch, prefix=f"c{i}.")
            p.set_val(f"c{i}.power_scale", s)
        t0 = time.perf_counter()
        p.run_model()
        t_one = time.perf_counter() - t0
        r_one = [float(p.get_val(f"c{i}.range.range", units="nmi")[0]) for i in range(n)]
        t0 = time.perf_counter()
        r_loop = [m.run(arch, power_scale=s, cold=True).range_nmi for arch, s in cases]
        t_loop = time.perf_counter() - t0
        err = float(np.max(np.abs(np.array(r_loop) - r_one) / np.abs(r_one)))
        rows.append((n, t_setup, t_one, t_loop, err))
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=[1, 4, 16])
    ap.add_argument("--skip-system", action="store_true")
    a = ap.parse_args(argv)
    print("1. engine off-design, N independent points under one Newton (a case dimension)")
    print("| N | one N-point solve | N one-point solves | per case: vectorized / loop | speed-up | max rel. diff |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: |")
    for n, tv, tl, err in engine_case_dimension(a.n):
        print(
            f"| {n} | {tv * 1e3:.1f} ms | {tl * 1e3:.1f} ms | {tv / n * 1e3:.2f} / {tl / n * 1e3:.2f} ms "
            f"| {tl / tv:.1f}x | {err:.1e} |"
        )
    if not a.skip_system:
        print("\n2. N copies of QuadrotorSystem in one Problem (own nested Newtons) vs a case loop, cold")
        print(
            "| N | setup of the N-copy Problem | one run_model | N cold solves, one Problem | max rel. diff (range) |"
        )
        print("| ---: | ---: | ---: | ---: | ---: |")
        for n, ts, t1, tl, err in system_copies(a.n):
            print(f"| {n} | {ts:.2f} s | {t1:.2f} s | {tl:.2f} s | {err:.1e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
