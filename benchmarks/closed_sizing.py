"""One closed design (``mission.sizing = "closed"``, issue 30) against one fixed-weight design, in one run.

    python benchmarks/closed_sizing.py [--repeats N]

Measures, for the all-electric and the h = 0.5 hybrid, each in a fresh Problem:

* ``first``: the first solve of a set-up Problem (default initial state; the closed design sized for
  the design mission, 2 x 37.5 nmi, from the paper's gross weight), median over N fresh Problems;
* ``warm``: a re-solve after a small input change (battery specific energy +0.5 %: the closed design
  re-closes its gross weight, the fixed one re-fills its stores), median of N. Not like for like: the
  fixed design's change reaches only its stores (every sub-system's memo hits), while the closed
  design's gross weight moves every power, so each closure iteration re-solves every sub-system;
* ``warm-powers``: the same closed re-solve against a fixed re-solve whose change moves every power
  too (power scale +0.5 %): both re-solve the engine, the electrical chain and the TMS, median of N;
* ``command``: the whole ``quadrotor-eap design --config NAME`` process, fixed against closed
  (``--config-file`` with ``[mission] sizing = "closed"``): what a user waits for one design, imports
  and set-up included, median of N interleaved pairs.

and prints each time with the closed / fixed ratio (issue 30's target: within 2x) as a table and
a JSON line. Solver statistics: the closure's outer iterations (each a warm solve of the system at a
new gross weight and one linear solve of the whole system).

Profile (cProfile and per-group Newton counts, one first and one warm solve of each configuration,
closed vs fixed; measured 2026-12-18 on a loaded shared machine, so shares and counts, not seconds):

* the closure converges quadratically, residual r -> ~0.025 r**2 per iteration (all-electric first
  solve 1.5e-1, 6.2e-4, 9.7e-9, 8.8e-11; h = 0.5 7.7e-1, 1.2e-2, 4.4e-6, 2.5e-11; warm 8.6e-3,
  1.9e-6, 4.8e-11; atol 1e-10 on the whole model's residual, whose sub-groups alone leave 4e-12 to 8e-11).
  One iteration fewer needs a start below ~6e-5: ~140x better than a 0.5 % input change gives warm,
  ~2500x (all-electric) and ~13000x (h = 0.5) better than the paper's gross weight gives first;
* a warm closed solve: ~57 % in the sub-groups' Newton re-solves, ~15 % in the closure's Jacobian
  (a linearization of the whole system and its LU, once per iteration), the rest the top-level
  residual evaluations. Newton iterations (all groups) per pass, all-electric: first 29 (the cold
  pass at the paper's weight, as the fixed design's 30) + 19 + 13 + 7; warm 5 + 17 + 9 (a fixed
  warm-powers re-solve: 14); h = 0.5: first 31 + 25 + 19 + 11, warm 2 + 17 + 11;
* the last pass moves the gross weight by ~1e-6 relative yet costs 9-11 Newton iterations (each
  group at least one): where a faster closure is. A tangent predictor (every non-independent output
  moved along the closure's own linear solve, d outputs / d W) was tried and changed no Newton
  count: the ``guess_nonlinear`` of the engine and cooling-loop design groups and of the DC bus
  re-applies an estimate from the inputs once they move at all (only the off-design cooling loops
  keep their state below a 1 % change). Those guesses are shared with the fixed-weight path;
* reusing the Jacobian (``update_broyden`` with ``converge_limit`` 1e-4 or 1e-3) was tried and
  rejected: the secant step lands at 1e-10 to 4e-10, just above atol, and costs one pass more;
* the closure's solver had BroydenSolver's default line search (BoundsEnforceLS): the gross weight
  has no bounds, so it only evaluated the whole system's residuals twice per iteration (before and
  after the step, both superseded by the pass that follows). Removed: the same iterates and Newton
  counts to the bit; what it cost, timed inside the solve: ~0.027 s of a ~0.7 s first closed solve
  (~4 %) and ~0.017 s of a ~0.3 s warm one (~6 %). Interleaved before/after runs on the loaded
  machine scatter by more than that, so the ratios above move within their noise.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time

os.environ.setdefault("OPENMDAO_REPORTS", "0")


def _measure(closed: bool, name: str, repeats: int) -> dict:
    from quadrotor_eap.app.vehicle_sizing import closed_config
    from quadrotor_eap.config import Config
    from quadrotor_eap.model import QuadrotorModel

    cfg = closed_config(Config()) if closed else Config()
    tf = []
    for _k in range(repeats):  # the first solve of a fresh Problem, median of N
        m = QuadrotorModel(cfg)
        m.problem()  # build and set up outside the timing
        t = time.perf_counter()
        r = m.run(name)
        tf.append(time.perf_counter() - t)
        assert r.converged, r.reason
    first = statistics.median(tf)
    ts = []
    for k in range(repeats):
        e = 400.0 * (1.0 + 0.005 * (1 + k % 2))
        t = time.perf_counter()
        r = m.run(name, inputs={"battery_specific_energy": e})
        ts.append(time.perf_counter() - t)
        assert r.converged, r.reason
    tp = []
    for k in range(repeats):  # a change that moves every power (fixed: power scale; closed: as above)
        e = 400.0 * (1.0 + 0.005 * (1 + k % 2))
        t = time.perf_counter()
        r = (
            m.run(name, inputs={"battery_specific_energy": e})
            if closed
            else m.run(name, power_scale=1.0 + 0.005 * (1 + k % 2))
        )
        tp.append(time.perf_counter() - t)
        assert r.converged, r.reason
    return dict(first=first, warm=statistics.median(ts), **{"warm-powers": statistics.median(tp)})


def _command(closed: bool, name: str) -> float:
    """Wall time of the whole ``quadrotor-eap design --config NAME`` process (imports, set-up, one
    solve and its report), fixed or with ``[mission] sizing = "closed"`` from a config file."""
    import subprocess
    import sys
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        cmd = [sys.executable, "-m", "quadrotor_eap", "design", "--config", name]
        if closed:
            path = os.path.join(d, "closed.toml")
            with open(path, "w") as fh:
                fh.write('[mission]\nsizing = "closed"\n')
            cmd += ["--config-file", path]
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True, env=dict(os.environ, OPENMDAO_REPORTS="0"))
        return time.perf_counter() - t


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args(argv)
    rows = {}
    for name in ("all-electric", "h=0.5"):
        fixed = _measure(False, name, args.repeats)
        closed = _measure(True, name, args.repeats)
        cmd_t = {False: [], True: []}
        for k in range(args.repeats):  # the command, fixed and closed interleaved
            for c in (False, True) if k % 2 == 0 else (True, False):
                cmd_t[c].append(_command(c, name))
        fixed["command"], closed["command"] = statistics.median(cmd_t[False]), statistics.median(cmd_t[True])
        rows[name] = dict(fixed=fixed, closed=closed, ratio={k: closed[k] / fixed[k] for k in fixed})
    print(f"{'configuration':<14} {'measure':<11} {'fixed (s)':>10} {'closed (s)':>11} {'ratio':>7}  target")
    for name, r in rows.items():
        for k in ("first", "warm", "warm-powers", "command"):
            print(f"{name:<14} {k:<11} {r['fixed'][k]:>10.3f} {r['closed'][k]:>11.3f} {r['ratio'][k]:>7.2f}  <= 2")
    print(json.dumps(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
