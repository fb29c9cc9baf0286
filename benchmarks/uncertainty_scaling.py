"""Cost of ``study uncertainty`` (issue 31): throughput in a warm process, warm-started AB rows against
cold ones, the closed gross weight's extra cost, growth with the sample size, and ``mpiexec -n 2``
against serial (this study and ``study grid``). Every table's rows come from one run of this script,
interleaved where two variants are compared, so their ratios see the same machine load.

    python benchmarks/uncertainty_scaling.py throughput [N ...]   (default N = 2 4 8: 192, 384, 768 designs)
    python benchmarks/uncertainty_scaling.py warm [BLOCKS]        (default 2 blocks: 2 x 96 designs per variant)
    python benchmarks/uncertainty_scaling.py closed [BLOCKS]      (default 1 block: 96 fixed + 96 closed designs)
    python benchmarks/uncertainty_scaling.py mpi [N]              (default N = 8: 768 designs; needs the mpi extra)
    python benchmarks/uncertainty_scaling.py all                  (each of the above at its default)

``throughput`` runs the study's sweep in this process on one core (the shipped declaration, 14
assumptions: N (D + 2) x 6 designs) and prints designs per second, with the one-off cost of finding
the model inputs of each key (a set-up Problem per key) apart, and the ratio to the smallest N.
``warm`` runs the same Saltelli blocks with the AB rows warm-started (the study's way) and all cold,
alternating which goes first. ``closed`` runs a block's fixed-weight designs and its closed ones
(``--gross-weight``). ``mpi`` times the CLI end to end in subprocesses (imports and set-up included),
serial and on two ranks. The machine these rows come from is shared: quote the load (printed) with
every row.

``mpi`` runs the study at a Saltelli base of 8 by default: each process pays ~5 s of imports, set-up and
input discovery whatever the size, which at base 4 (384 designs, ~40 s serial) caps two ranks near
1.5x; the default study (base 256) amortizes it further. Measured 2026-12-18 on a quiet machine
(whole processes, paired A B A B medians): ``study uncertainty --base-samples 8`` 75.9 s serial,
42.8 s on two ranks (1.77x; 10.1 designs/s serial all in, 9.0 per core on two ranks); ``study grid``
28.0 s serial, 17.6 s on two ranks (1.63x; the two ranks' CPU 1.17x the serial, 1.56x before the grid's
cases were dealt by sharing key, ``grid.grid_sharing``). After a kept solution restored whole skips
its solve (``guess.SolutionMemo``), the same day: ``--base-samples 8`` 64.5 s serial, 38.1 s on two
ranks (1.69x, one pair; 11.9 designs/s serial all in); ``study grid`` 19.5 s serial, 13.6 s on two
ranks (1.43x, median of 4 pairs: the serial gained most, 264 cases a rank now take ~10 s, and the
~3 s of imports, set-up and figures each process pays caps two ranks near 1.6x); ``warm``: 8.53
Newton iterations per design against 10.74 all cold, 66 ms per design (15.1 designs/s on one core).
"""

import dataclasses
import os
import shutil
import sys
import tempfile
import time


def _setup(cfg=None):
    from quadrotor_eap.app.uncertain import load_uncertainty
    from quadrotor_eap.app.uncertainty import config_inputs
    from quadrotor_eap.config import Config

    cfg, unc = cfg or Config(), load_uncertainty()
    t = time.perf_counter()
    binding = config_inputs(unc, cfg)
    return cfg, unc, binding, time.perf_counter() - t


def _sweep(cases, cfg, n_vars, n_conf):
    from quadrotor_eap.app.designs import sweep_designs
    from quadrotor_eap.app.uncertainty import sweep_group

    with tempfile.TemporaryDirectory() as d:
        t = time.perf_counter()
        rows = sweep_designs(
            cases, d, "uncertainty", cfg, progress=False, cold=True, record=True, group=sweep_group(n_vars, n_conf)
        )
        dt = time.perf_counter() - t
    solve = sum(float(r["solve_time_s"]) for r in rows)
    its = sum(int(r["newton_iterations"]) for r in rows)
    return {"designs": len(rows), "wall_s": dt, "solve_s": solve, "newton": its, "rows": rows}


def _values(unc, n):
    from quadrotor_eap.app.sensitivity import saltelli_design
    from quadrotor_eap.app.uncertainty import SEED

    return unc.scale(saltelli_design(unc.problem(), n, SEED))


def throughput(sizes=(2, 4, 8)) -> list[dict]:
    """Designs per second at each Saltelli base (one process, one core)."""
    from quadrotor_eap.app.uncertainty import uncertainty_cases

    cfg, unc, binding, t_bind = _setup()
    rows = []
    for n in sizes:
        r = _sweep(uncertainty_cases(unc, _values(unc, n), cfg, binding), cfg, len(unc.keys), 6)
        rows.append({"base_samples": n, **{k: v for k, v in r.items() if k != "rows"}})
        base = rows[0]
        print(
            f"N = {n:4d}: {r['designs']:6d} designs in {r['wall_s']:7.1f} s = {r['designs'] / r['wall_s']:5.2f} "
            f"designs/s on one core ({1e3 * r['wall_s'] / r['designs']:.0f} ms per design; time x"
            f"{r['wall_s'] / base['wall_s']:.2f} for designs x{r['designs'] / base['designs']:.2f}); "
            f"input discovery {t_bind:.1f} s once per process",
            flush=True,
        )
    print(f"load: {os.getloadavg()}")
    return rows


def warm(blocks: int = 2) -> dict:
    """Warm-started AB rows (the study) against every design cold, the same blocks, interleaved."""
    from quadrotor_eap.app.uncertainty import block_size, uncertainty_cases

    cfg, unc, binding, _t = _setup()
    per = block_size(len(unc.keys))
    values = _values(unc, max(2, blocks))
    tot = {True: [0, 0.0, 0], False: [0, 0.0, 0]}
    dev = 0.0
    for b in range(blocks):
        blk = values[b * per : (b + 1) * per]
        cases = uncertainty_cases(unc, blk, cfg, binding, warm_start=True)
        got = {}
        for w in (True, False) if b % 2 else (False, True):
            run = cases if w else [dataclasses.replace(c, warm_from=None) for c in cases]
            got[w] = _sweep(run, cfg, len(unc.keys), 6)
            t = tot[w]
            t[0], t[1], t[2] = t[0] + got[w]["designs"], t[1] + got[w]["solve_s"], t[2] + got[w]["newton"]
        for a, c in zip(got[True]["rows"], got[False]["rows"]):
            x, y = float(a["range_nmi"]), float(c["range_nmi"])
            if x == x and y == y:
                dev = max(dev, abs(x - y) / max(1.0, abs(y)))
    for w in (False, True):
        n, s, it = tot[w]
        print(
            f"{'warm AB rows' if w else 'all cold    '}: {n} designs, {s:6.1f} s of solves = {n / s:5.2f} designs/s "
            f"({1e3 * s / n:.0f} ms per design), {it / n:.2f} Newton iterations per design"
        )
    print(f"warm / cold: time x{tot[True][1] / tot[False][1]:.2f}; largest range deviation {dev:.1e} (relative)")
    print(f"load: {os.getloadavg()}")
    return tot


def closed(blocks: int = 1) -> dict:
    """The extra cost of the closed gross weight: a block's fixed and closed designs, interleaved."""
    from quadrotor_eap.app.uncertainty import block_size, config_inputs, uncertainty_cases
    from quadrotor_eap.vehicle.vehicle import closed_config

    cfg, unc, binding, _t = _setup()
    ccfg = closed_config(cfg)
    cbinding = config_inputs(unc, ccfg)
    per = block_size(len(unc.keys))
    values = _values(unc, max(2, blocks))
    tot = {"fixed": [0, 0.0, 0], "closed": [0, 0.0, 0]}
    for b in range(blocks):
        blk = values[b * per : (b + 1) * per]
        for kind in ("fixed", "closed") if b % 2 == 0 else ("closed", "fixed"):
            c, bd = (cfg, binding) if kind == "fixed" else (ccfg, cbinding)
            r = _sweep(uncertainty_cases(unc, blk, c, bd), c, len(unc.keys), 6)
            fails = sum(1 for x in r["rows"] if not x["converged"])
            t = tot[kind]
            t[0], t[1], t[2] = t[0] + r["designs"], t[1] + r["solve_s"], t[2] + fails
    for kind, (n, s, f) in tot.items():
        print(f"{kind:6s}: {n} designs, {s:6.1f} s of solves = {1e3 * s / n:.0f} ms per design, {f} failed")
    ratio = tot["closed"][1] / tot["fixed"][1]
    print(f"closed / fixed per design: x{ratio:.2f}; --gross-weight multiplies the study's cost by {1 + ratio:.2f}")
    print(f"load: {os.getloadavg()}")
    return tot


def _time(cmd):
    import subprocess

    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=dict(os.environ, OPENMDAO_REPORTS="0"))
    return time.perf_counter() - t


def mpi(n: int = 8) -> dict:
    """The CLI end to end, serial and ``mpiexec -n 2`` (interleaved per study)."""
    py = sys.executable
    mpiexec = shutil.which("mpiexec", path=os.path.dirname(py) + os.pathsep + os.environ.get("PATH", ""))
    if not mpiexec:
        print("mpiexec not found: pip install -e '.[mpi]'")
        return {}
    out = {}
    studies = (("uncertainty", ["--base-samples", str(n)]), ("grid", []))
    with tempfile.TemporaryDirectory() as d:
        for study, extra in studies:
            cli = [py, "-m", "quadrotor_eap", "study", study, *extra, "--quiet"]
            s = _time([*cli, "--out", f"{d}/{study}-s"])
            p = _time([mpiexec, "-n", "2", *cli, "--out", f"{d}/{study}-p"])
            out[study] = {"serial_s": s, "mpi2_s": p, "speedup": s / p}
            print(f"{study:<12s} 1 rank {s:7.1f} s   mpiexec -n 2 {p:7.1f} s   speed-up {s / p:.2f}x", flush=True)
    print(f"load: {os.getloadavg()}")
    return out


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "throughput"
    args = [int(a) for a in sys.argv[2:]]
    if what == "throughput":
        throughput(tuple(args) or (2, 4, 8))
    elif what == "warm":
        warm(*args)
    elif what == "closed":
        closed(*args)
    elif what == "mpi":
        mpi(*args)
    elif what == "all":
        throughput()
        warm()
        closed()
        mpi()
    else:
        raise SystemExit(f"usage: {sys.argv[0]} throughput [N ...] | warm [BLOCKS] | closed [BLOCKS] | mpi [N] | all")
