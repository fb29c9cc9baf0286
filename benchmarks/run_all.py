"""The one benchmark entry point: every measure of issue 18, before (a baseline checkout) and after
(this tree), interleaved on the same machine, as one table with the issue's "today" numbers, the
speed-up and the target.

    python benchmarks/run_all.py [--before DIR] [--grid] [--skip-before] [--out DIR]

``--before DIR``: a checkout of the baseline commit (default /tmp/speed2-before, made with
``mkdir /tmp/speed2-before && git archive 084599d | tar -x -C /tmp/speed2-before``;
``--before-label`` names it in the table); measured with ``PYTHONPATH=DIR`` so it needs no venv of
its own. Each measure runs in a fresh process, the baseline first, then this tree. ``--grid`` also
times ``study grid`` (495 designs; minutes). The profiles (warm solves, switches, cold solves,
engine points, a short sweep) are printed by ``benchmarks/profile_solve.py --what ...``; many
designs at once are measured by ``benchmarks/many_designs.py``; the frozen-output comparison is
``benchmarks/compare_outputs.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
TREE = HERE.parent

#: (key, label, issue's "today" (s), target (s))
MEASURES = (
    ("all-electric", "one design, warm re-solve (all-electric)", 0.28, 0.08),
    ("h=0.5", "one design, warm re-solve (h = 0.5)", 0.31, 0.08),
    ("perturbed", "warm solve after a small input change", None, None),
    ("switching", "switching configuration", 0.60, 0.15),
    ("cold_s", "cold start (build + setup + first solve)", 1.76, None),
    ("design", "`quadrotor-eap design` whole process", 3.0, 1.5),
    ("design_cached", "  the same with bytecode caching (a default Python; see _measure.design)", None, 1.5),
    ("engine_point", "warm off-design engine point", 0.057, 0.010),
    ("engine_point_nn20_per_point", "  per point of a 20-node vectorized solve", None, None),
    ("study_all", "`study all` incl. figures", 43.0, 15.0),
    ("study_power-sensitivity", "power-sensitivity (33 designs), serial", 27.0, 6.0),
    ("study_grid", "`study grid` (495 designs), serial", None, 120.0),
)


def _run(tree: Path, args: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree), OPENMDAO_REPORTS="0")
    env.pop("MPLBACKEND", None)
    r = subprocess.run(
        [sys.executable, str(HERE / "_measure.py"), *args], env=env, capture_output=True, text=True, check=False
    )
    if r.returncode != 0:
        raise RuntimeError(f"{args} in {tree} failed:\n{r.stderr[-2000:]}")
    res = json.loads(r.stdout.strip().splitlines()[-1])
    if Path(res.pop("tree")).resolve() != tree.resolve():
        raise RuntimeError(f"{args}: imported quadrotor_eap from the wrong tree")
    return res


def _fmt(v, ms=False):
    if v is None:
        return "-"
    return f"{v * 1e3:.1f} ms" if ms else (f"{v:.3f} s" if v < 10 else f"{v:.1f} s")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", default="/tmp/speed2-before")
    ap.add_argument("--before-label", default="084599d", help="the baseline's name in the table")
    ap.add_argument("--skip-before", action="store_true")
    ap.add_argument("--grid", action="store_true", help="also time `study grid` (this tree)")
    ap.add_argument("--grid-before", action="store_true", help="and on the baseline too (minutes)")
    ap.add_argument("--out", default=None, help="keep the study outputs here (default: a temporary folder)")
    ap.add_argument("--json", default=None, help="write the numbers here")
    a = ap.parse_args(argv)
    before = None if a.skip_before else Path(a.before)
    if before is not None and not (before / "quadrotor_eap").is_dir():
        sys.exit(
            f"no baseline checkout in {before} (git archive {a.before_label} | tar -x -C {before}), or --skip-before"
        )
    work = Path(a.out).resolve() if a.out else Path(tempfile.mkdtemp(prefix="qe_bench_"))
    jobs = [["warm"], ["switching"], ["engine_point"], ["design"], ["study", "all"], ["study", "power-sensitivity"]] + (
        [["study", "grid"]] if a.grid else []
    )
    after_only = set() if a.grid_before else {("study", "grid")}
    res = {"before": {}, "after": {}}
    for job in jobs:
        for tag, tree in (("before", before), ("after", TREE)):
            if tree is None or (tag == "before" and tuple(job) in after_only):
                continue
            args = list(job)
            if job[0] == "study":
                args.append(str(work / tag / job[1]))
            sys.stderr.write(f"  {tag:<6s} {' '.join(job)} ...\n")
            sys.stderr.flush()
            res[tag].update(_run(tree, args))
    rows = [
        f"| measure | issue: today | before ({a.before_label}, this machine) | after | speed-up | target | met |",
        "| --- | ---: | ---: | ---: | ---: | ---: | :---: |",
    ]
    for key, label, today, target in MEASURES:
        b, t = res["before"].get(key), res["after"].get(key)
        if t is None and b is None:
            continue
        ms = key.startswith("engine_point")
        sp = f"{b / t:.1f}x" if (b and t) else "-"
        met = "-" if (target is None or t is None) else ("yes" if t <= target else "no")
        rows.append(
            f"| {label} | {_fmt(today, ms)} | {_fmt(b, ms)} | {_fmt(t, ms)} | {sp} | {_fmt(target, ms)} | {met} |"
        )
    print("\n".join(rows))
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=2) + "\n")
    if not a.out:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
