"""Where the `quadrotor-eap design` process spends its time (issue 18), before and after, interleaved.

    python benchmarks/startup.py [--before DIR] [--repeats 5]

Prints, for the baseline checkout ``DIR`` (optional; measured with ``PYTHONPATH=DIR`` as
``benchmarks/run_all.py`` does) and this tree: the wall time of ``python -m quadrotor_eap design``
(median and minimum of ``--repeats`` fresh processes, the trees alternating), then one in-process
breakdown of the same steps (the imports of the command line and of the model, ``om.Problem()``,
``setup``, ``final_setup``, the cold solve, the interpreter's exit) with the time Python's cyclic
garbage collector took in each (``gc.callbacks``). The breakdown runs the steps itself with the
collector as the tree's command line leaves it (paused for ``design`` where ``cli.run`` exists).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

TREE = Path(__file__).resolve().parent.parent

#: the child: the design command's steps, timed (perf_counter) with the GC time of each step
_CHILD = r"""
import gc, json, os, sys, time
t_start = time.perf_counter()
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("OPENMDAO_REPORTS", "0")
GC = {}
_phase = ["imports (command line)"]
_t = {}
def _cb(event, info):
    if event == "start":
        _t["t"] = time.perf_counter()
    else:
        GC[_phase[0]] = GC.get(_phase[0], 0.0) + time.perf_counter() - _t["t"]
gc.callbacks.append(_cb)
T = {}
def step(name):
    now = time.perf_counter()
    T[_phase[0]] = now - step.t
    step.t = now
    _phase[0] = name
step.t = t_start
from quadrotor_eap.app import cli
if hasattr(cli, "run"):  # this tree's command line pauses the collector for `design`
    gc.disable()
cli.build_parser().parse_args(["design"])
step("imports (model, runner)")
import openmdao.api as om
from quadrotor_eap.app.runner import DesignRunner, QuadrotorModel, serial_comm
from quadrotor_eap.config import load_config
from quadrotor_eap.system import QuadrotorSystem
cfg = load_config(None)
step("om.Problem() (report plugins: pyplot)")
p = om.Problem(QuadrotorSystem(config=cfg), comm=serial_comm(), reports=False)
step("Problem.setup")
p.setup()
step("final_setup")
r = DesignRunner(p, cfg)
step("cold solve + result")
m = QuadrotorModel(cfg)
m.adopt(r)
res = m.run("h=1.0")
res.summary()
step("end")
if hasattr(cli, "run"):
    gc.freeze()
print(json.dumps({"phases": T, "gc": GC, "newton": res.newton_iterations, "t_end": time.perf_counter()}))
"""


def _env(tree: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "OPENMDAO_REPORTS")}
    env["PYTHONPATH"] = str(tree)
    return env


def _design_wall(tree: Path) -> float:
    t = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "quadrotor_eap", "design"],
        cwd=tree,
        env=_env(tree),
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return time.perf_counter() - t


def _breakdown(tree: Path) -> dict:
    t = time.perf_counter()
    r = subprocess.run(
        [sys.executable, "-c", _CHILD], cwd=tree, env=_env(tree), capture_output=True, text=True, check=True
    )
    end = time.perf_counter()
    out = json.loads(r.stdout.strip().splitlines()[-1])
    out["phases"]["interpreter start"] = 0.0
    out["phases"]["exit (finalization)"] = end - out.pop("t_end")
    out["wall"] = end - t
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", default=None, help="a baseline checkout (git archive COMMIT | tar -x -C DIR)")
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args(argv)
    trees = ([("before", Path(a.before))] if a.before else []) + [("after", TREE)]
    walls = {tag: [] for tag, _ in trees}
    for _ in range(a.repeats):
        for tag, tree in trees:
            walls[tag].append(_design_wall(tree))
    print("`python -m quadrotor_eap design`, wall time of the whole process")
    for tag, v in walls.items():
        print(
            f"  {tag:<6s} median {statistics.median(v):.3f} s  min {min(v):.3f} s  ({' '.join(f'{x:.2f}' for x in v)})"
        )
    br = {tag: _breakdown(tree) for tag, tree in trees}
    names = list(br["after"]["phases"])
    names = [n for n in names if n != "interpreter start"]
    head = "  ".join(f"{tag:>16s}" for tag, _ in trees)
    print(f"\none process, step by step (s; in brackets the cyclic GC's share)\n  {'step':<40s}{head}")
    for n in names:
        cells = "  ".join(
            f"{br[tag]['phases'].get(n, float('nan')):8.3f} [{br[tag]['gc'].get(n, 0.0):5.3f}]" for tag, _ in trees
        )
        print(f"  {n:<40s}{cells}")
    tot = "  ".join(f"{br[tag]['wall']:8.3f}        " for tag, _ in trees)
    print(f"  {'whole process (wall)':<40s}{tot}")
    print("  Newton iterations: " + ", ".join(f"{tag} {br[tag]['newton']}" for tag, _ in trees))
    return 0


if __name__ == "__main__":
    sys.exit(main())
