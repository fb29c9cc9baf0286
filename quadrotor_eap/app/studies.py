"""The paper's studies (Sec. IV, Table 5) as sweeps on reused Problems, with CSV, SQLite and figures.

Every sweep builds **one Problem** (every configuration is data written into its inputs; the
all-engine case included: the electrical chain and its cooling loops are solved at the reference size
and scaled to zero, ``quadrotor_eap.electrical.size_scaling``) and drives it with
:class:`quadrotor_eap.sweep.SweepDriver` (an OpenMDAO DOE driver with a ListGenerator) over its case
list, recording to ``DIR/NAME.db`` and writing one row per case to ``DIR/NAME.csv``: the case inputs,
a ``converged`` column with its ``reason``, and the keys of ``quadrotor-eap design --json`` as
columns. A failed case is recorded as failed and the sweep goes on.

``run_study(name, out_dir)`` runs one study; ``STUDIES`` lists them.
"""
from __future__ import annotations

import csv
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import openmdao.api as om

from ._guess import forget
from .config import Config, ConfigError
from .configurations import Architecture, by_name, hybrid
from .model import RESULT_KEYS, QuadrotorModel, check_input, check_solution, count_newton_iterations
from . import parallel
from .sweep import Column, _write_rows_atomic, run_sweep
from .system import QuadrotorSystem

__all__ = ["STUDIES", "run_study", "sweep_designs", "Case", "read_csv"]

HYBRIDIZATION_GRID = tuple(round(0.1 * i, 10) for i in range(11))
POWER_SCALES = (0.9, 1.0, 1.1)
CASE_INPUTS = ("engine_sizing_fraction", "electrical_sizing_fraction", "battery_share",
               "fuel_reserve_at_rated_power", "battery_reserve_at_rated_power", "power_scale",
               "tms_weight_factor", "tms_power_factor")
#: CSV columns read from each converged case (the design JSON keys)
RESULT_COLUMNS = tuple(k for k in RESULT_KEYS if k not in ("converged", "reason"))


@dataclass(frozen=True)
class Case:
    """One design of a sweep: a configuration, a power scale and extra labelled inputs."""
    arch: Architecture
    power_scale: float = 1.0
    tms_weight_factor: float = 1.0
    tms_power_factor: float = 1.0
    label: str = ""
    extra: tuple = ()          # ((promoted input, value), ...) set on top of the configuration


    def inputs(self) -> dict[str, Any]:
        d = {"engine_sizing_fraction": self.arch.engine_sizing_fraction,
             "electrical_sizing_fraction": self.arch.electrical_sizing_fraction,
             "battery_share": np.asarray(self.arch.battery_shares(), dtype=float),
             "fuel_reserve_at_rated_power": self.arch.fuel_reserve_at_rated_power,
             "battery_reserve_at_rated_power": self.arch.battery_reserve_at_rated_power,
             "power_scale": float(self.power_scale)}
        d["tms_weight_factor"] = float(self.tms_weight_factor)
        d["tms_power_factor"] = float(self.tms_power_factor)
        d.update(dict(self.extra))
        return d

    def labels(self) -> dict[str, Any]:
        lab = {"label": self.label or self.arch.name, "configuration": self.arch.name,
               "case_hybridization": "" if self.arch.hybridization is None else self.arch.hybridization,
               "case_power_scale": self.power_scale, "case_tms_weight_factor": self.tms_weight_factor,
               "case_tms_power_factor": self.tms_power_factor}
        for k, v in self.extra:      # extra inputs: the value (the first entry of a uniform array)
            a = np.atleast_1d(np.asarray(v, dtype=float))
            lab[f"case_{k}"] = float(a[0]) if np.all(a == a[0]) else " ".join(repr(float(x)) for x in a)
        return lab


def sweep_designs(cases: list[Case], out_dir: str | Path, name: str, cfg: Config | None = None,
                  progress: bool = True, resume: bool = False, cold: bool = True,
                  record: bool = True) -> list[dict[str, Any]] | None:
    """Run ``cases`` on one reused Problem and write ``DIR/NAME.csv``; returns the rows in case order.

    The rows go to ``DIR/NAME.part.csv`` as they finish (flushed per case), so
    an interrupted sweep keeps its finished cases; ``resume`` runs only the missing ones (nothing at
    all when ``NAME.csv`` already holds these cases). After a complete run the part files are
    removed. ``cold`` (default): every case starts from the default initial state, so a case's
    result does not depend on its neighbours, on the case order or on the MPI rank that runs it (9 %
    slower than warm starts); ``cold=False`` starts from the previous case's solution, with a cold
    retry of a failed attempt. ``record``: also write the SQLite case file ``DIR/NAME.db``.

    Under ``mpiexec -n N`` (see :mod:`quadrotor_eap.parallel`) each rank runs the cases ``i % N ==
    rank`` on its own serial Problem (``MPI.COMM_SELF``), with its own ``.rank<r>`` part CSV and case
    file; rank 0 gathers the rows and writes ``NAME.csv`` (other ranks return None)."""
    cfg = cfg or Config()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    final = out / f"{name}.csv"
    if resume and final.is_file():
        rows = _complete_rows(final, cases)
        if rows is not None:       # a finished sweep of these cases: nothing to do
            _tidy(out, name)
            if progress:
                sys.stderr.write(f"{name}: all {len(rows)} cases already in {final}; nothing to run\n")
            return rows
    for c in cases:
        if not isinstance(c, Case):
            raise ConfigError(f"{name}: cases must be studies.Case objects, got {type(c).__name__}")
        check_input("power_scale", c.power_scale)
        for k, v in (("tms_weight_factor", c.tms_weight_factor), ("tms_power_factor", c.tms_power_factor),
                     *c.extra):
            check_input(k, v)
    model = QuadrotorModel(cfg)   # result extraction only; its own Problems are not built
    rank, size = parallel.rank_size()
    mine = set(parallel.my_cases(len(cases)))
    tag = f".rank{rank}" if size > 1 else ""
    idx = [i for i in range(len(cases)) if i in mine]
    rows: dict[int, dict[str, Any]] = {}
    t_start = time.perf_counter()
    try:
        if idx:
            _run_cases(idx, cases, rows, model, cfg, out, name, tag, rank, size, progress, resume, cold, record)
    except Exception as exc:   # never leave the other ranks waiting in the gather
        if size == 1:
            raise
        sys.stderr.write(f"{name}: rank {rank} stopped: {type(exc).__name__}: {exc}\n")
    gathered, missing = parallel.gather_rows(rows, len(cases))
    if gathered is None:       # not rank 0
        return None
    if missing:
        raise RuntimeError(f"{name}: cases {missing} produced no row (a rank stopped; see its message); the "
                           f"finished cases are in {out}/{name}*.part.csv, rerun with --resume")
    ordered = gathered
    _write_csv(ordered, final)
    _tidy(out, name)           # every case is in NAME.csv: the part files go
    if progress:
        nf = sum(1 for r in ordered if not _truthy(r["converged"]))
        sys.stderr.write(f"{name}: {len(ordered)} cases in {time.perf_counter() - t_start:.1f} s, {nf} failed"
                         f"{f' on {size} ranks' if size > 1 else ''} -> {out / (name + '.csv')}\n")
    return ordered


def _run_cases(idx, cases, rows, model, cfg, out, name, tag, rank, size, progress, resume, cold, record):
    """Run this rank's cases on one Problem (see :func:`sweep_designs`)."""
    comm = parallel.self_comm() if size > 1 else None
    suffix = tag
    sub = [cases[i] for i in idx]
    if size == 1:
        prob = _sweep_problem(cfg, {k for c in sub for k in c.inputs()})
    else:
        prob = om.Problem(QuadrotorSystem(config=cfg), comm=comm, reports=False)
    t_case = {}

    def row_fn(p, k, ok, reason, sub=sub, t_case=t_case):
        c = sub[k]
        r = model.result(p, c.arch, c.power_scale, ok, reason, time.perf_counter() - t_case.get(k, 0.0))
        return r.flat()

    def before(p, k, t_case=t_case):
        t_case[k] = time.perf_counter()
        p._qe_newton_count = 0
        p._qe_residual_norm = float("nan")   # a failed case must not report the previous case's
        if cold:
            p.model._outputs.set_val(p._qe_cold)
            forget(p)

    def after_setup(p):
        if not hasattr(p, "_qe_cold"):     # a reused Problem keeps the state captured after its setup
            p._qe_cold = p.model._outputs.asarray().copy()
        count_newton_iterations(p)

    def reset(p):
        p.model._outputs.set_val(p._qe_cold)
        forget(p)

    if hasattr(prob, "_qe_cold"):          # a reused Problem: start from its default state
        reset(prob)
    show = progress and rank == 0
    if show:
        sys.stderr.write(f"{name}{suffix}: {len(sub)} cases{f' (rank 0 of {size})' if size > 1 else ''}\n")
    res = run_sweep(prob, [c.inputs() for c in sub], [c.labels() for c in sub],
                    [Column(k, k) for k in RESULT_COLUMNS], out / f"{name}{suffix}.part.csv",
                    case_file=out / f"{name}{suffix}.db" if record else None, check=check_solution,
                    before_case=before,
                    progress=show, resume=resume, row_fn=row_fn,
                    reset=None if cold else reset,   # a cold case is not retried from the same start
                    record_includes=["range.range", "hardware_mass", "storage.*", "c_rate.c_rate_max"],
                    after_setup=after_setup)
    for k, row in zip(idx, res.rows):
        row = dict(row)
        row["case"] = k
        rows[k] = row


#: the serial sweep Problem of the last Config used, reused by the next sweep with the same Config
#: object (``study all`` runs five sweeps and tms-points on one set-up Problem instead of six);
#: every case starts from the state captured after its setup, so a case's numbers are those of a
#: fresh Problem
_SWEEP_PROBLEM: list = []


def _sweep_problem(cfg: Config, names: set[str]) -> om.Problem:
    """The cached serial sweep Problem when it has this Config and was set up with design variables
    covering ``names`` (the case inputs); else a new Problem, which becomes the cached one."""
    if _SWEEP_PROBLEM and _SWEEP_PROBLEM[0] is cfg:
        p = _SWEEP_PROBLEM[1]
        if p._metadata is None or p._metadata.get("setup_status", 0) == 0:
            return p
        if names <= set(p.model.get_design_vars(recurse=True, use_prom_ivc=True)):
            return p
    prob = om.Problem(QuadrotorSystem(config=cfg), reports=False)
    _SWEEP_PROBLEM[:] = [cfg, prob]
    return prob


def _truthy(v) -> bool:
    return v is True or str(v).strip().lower() in ("true", "1")


def _write_csv(rows: list[dict[str, Any]], path: Path) -> None:
    """Write rows (atomically: a temporary file renamed over ``path``)."""
    header = list(dict.fromkeys(k for r in rows for k in r)) if rows else []
    _write_rows_atomic(path, header, rows)


def _tidy(out: Path, name: str) -> None:
    for pat in (f"{name}.part.csv", f"{name}.part.csv.tmp", f"{name}.rank*.part.csv", f"{name}.rank*.part.csv.tmp"):
        for f in out.glob(pat):
            f.unlink()


def _complete_rows(path: Path, cases: list[Case]) -> list[dict[str, Any]] | None:
    """The rows of ``path`` if it holds exactly these cases (same labels, in order), else None."""
    try:
        rows = read_csv(path)
    except (OSError, ValueError, csv.Error):
        return None
    if len(rows) != len(cases):
        return None
    for r, c in zip(rows, cases):
        for k, v in c.labels().items():
            got = r.get(k)
            if isinstance(v, str) and v == "":
                same = isinstance(got, float) and math.isnan(got)
            elif isinstance(v, str) or isinstance(got, str):
                same = str(got) == str(v)
            else:
                same = isinstance(got, float) and got == float(v)
            if not same:
                return None
    return rows


def read_csv(path: str | Path) -> list[dict[str, Any]]:
    """Rows of a study CSV with numbers as floats (empty -> NaN) and ``converged`` as bool."""
    out = []
    with Path(path).open(newline="") as fh:
        for row in csv.DictReader(fh):
            r: dict[str, Any] = {}
            for k, v in row.items():
                if k == "converged":
                    r[k] = _truthy(v)
                    continue
                try:
                    r[k] = float(v) if v != "" else float("nan")
                except ValueError:
                    r[k] = v
            out.append(r)
    return out


# ---------------------------------------------------------------------------------------------------
# the studies
# ---------------------------------------------------------------------------------------------------
def study_hybridization(out, cfg, progress=True, resume=False):
    cases = [Case(hybrid(h, cfg), label=f"h={h:g}") for h in HYBRIDIZATION_GRID]
    return sweep_designs(cases, out, "hybridization", cfg, progress, resume)


def study_peaker(out, cfg, progress=True, resume=False):
    cases = [Case(by_name(n, cfg)) for n in ("peaker-electric", "peaker-engine")]
    return sweep_designs(cases, out, "peaker", cfg, progress, resume)


def study_backup(out, cfg, progress=True, resume=False):
    cases = [Case(by_name(n, cfg)) for n in ("backup-electric", "backup-engine")]
    return sweep_designs(cases, out, "backup", cfg, progress, resume)


def study_power_sensitivity(out, cfg, progress=True, resume=False):
    cases = [Case(hybrid(h, cfg), power_scale=s, label=f"h={h:g} x{s:g}")
             for s in POWER_SCALES for h in HYBRIDIZATION_GRID]
    return sweep_designs(cases, out, "power-sensitivity", cfg, progress, resume)


def study_tms_effect(out, cfg, progress=True, resume=False):
    a = by_name("all-electric", cfg)
    cases = [Case(a, label="TMS as modelled"),
             Case(a, tms_weight_factor=0.0, label="TMS weight neglected"),
             Case(a, tms_weight_factor=0.0, tms_power_factor=0.0, label="TMS neglected")]
    return sweep_designs(cases, out, "tms-effect", cfg, progress, resume)


#: Fig. 9 quantities of the all-electric motor loop: (column, variable, units)
FIG9_VARS = (("coolant_flow_lbm_s", "W_coolant", "lbm/s"), ("air_flow_lbm_s", "W_air", "lbm/s"),
             ("T_pump_in_degF", "T_pump_in", "degF"), ("T_driver_out_degF", "T_driver_out", "degF"),
             ("T_motor_out_degF", "T_motor_out", "degF"), ("T_air_out_degF", "T_air_out", "degF"))


def study_tms_points(out, cfg, progress=True, resume=False):
    """Paper Fig. 9: the all-electric motor loop at the design point, hover, climb and cruise."""
    if not parallel.is_root():   # one design: rank 0 alone
        return None
    m = QuadrotorModel(cfg)
    if _SWEEP_PROBLEM and _SWEEP_PROBLEM[0] is cfg and hasattr(_SWEEP_PROBLEM[1], "_qe_cold"):
        m.adopt(_SWEEP_PROBLEM[1])         # the sweeps' set-up Problem (study all): no new setup
    r = m.run("all-electric")
    if not r.converged:
        raise ConfigError(f"tms-points: the all-electric design did not converge ({r.reason})")
    p = m.problem(True)
    names = p.model.profile.node_names
    rows = []
    row = {"point": "design", "converged": True}
    for col, var, u in FIG9_VARS:
        name = "T_pump_in_motor_design" if var == "T_pump_in" else f"tms.motor_design.{var}"   # an input
        row[col] = float(np.atleast_1d(p.get_val(name, units=u))[0])
    rows.append(row)
    for node in ("hover", "climb", "cruise"):
        i = names.index(node)
        row = {"point": node, "converged": True}
        for col, var, u in FIG9_VARS:
            v = np.atleast_1d(p.get_val(f"tms.motor_loop.{var}", units=u))
            row[col] = float(v[i] if v.size > 1 else v[0])
        rows.append(row)
    Path(out).mkdir(parents=True, exist_ok=True)
    _write_csv(rows, Path(out) / "tms-points.csv")
    return rows


def study_hx_sizing(out, cfg, progress=True, resume=False):
    if not parallel.is_root():
        return None
    from .tms.hx_sizing import hx_sizing_study
    res = hx_sizing_study(out, cfg=cfg)
    return res


def study_envelope(out, cfg, progress=True, resume=False):
    """Robustness: hybridization x power scale x ISA offset x battery specific energy, each cold."""
    from .envelope import envelope_study
    return envelope_study(out, cfg, progress=progress, resume=resume)


def study_grid(out, cfg, progress=True, resume=False):
    """495 designs: hybridization x power scale x mission-day ISA offset x battery specific energy."""
    from .grid import grid_study
    return grid_study(out, cfg, progress=progress, resume=resume)


def study_dynamic(out, cfg, progress=True, resume=False):
    """Time-domain thermal mission (Eq. 8 thermal masses), hot and cold day, with a coolant bypass."""
    from .dynamic import dynamic_study
    if not parallel.is_root():
        return None
    return dynamic_study(out, cfg=cfg)


def study_conventions(out, cfg, progress=True, resume=False):
    """Headline ranges under the conventions the paper leaves open (headwind, battery loss, usable window)."""
    from .conventions import conventions_study
    if not parallel.is_root():
        return None
    return conventions_study(out, cfg, progress=progress)


def study_assumptions(out, cfg, progress=True, resume=False):
    """Declared assumptions with their leverage: battery specific power, engine calibration, fuel LHV."""
    from .assumptions import assumptions_study
    if not parallel.is_root():
        return None
    return assumptions_study(out, cfg, progress=progress)


def study_all(out, cfg, progress=True, resume=False):
    from . import figures
    t0 = time.perf_counter()
    res = {}
    for name in ("hybridization", "peaker", "backup", "power-sensitivity", "tms-effect", "tms-points",
                 "hx-sizing"):
        res[name] = STUDIES[name][0](out, cfg, progress, resume)
    if not parallel.is_root():
        return None
    figures.plot_all(out)
    from .report import write_comparison
    write_comparison(out)
    if progress:
        sys.stderr.write(f"study all: {time.perf_counter() - t0:.1f} s\n")
    return res


def study_readme(out, cfg, progress=True, resume=False):
    """Every study the README reports on, then ``designs.json`` (see :mod:`quadrotor_eap.report`)."""
    from .optimize import run_optimization
    from .report import write_comparison, write_designs
    t0 = time.perf_counter()
    study_all(out, cfg, progress, resume)
    for name in ("conventions", "assumptions", "dynamic", "envelope"):
        if progress:
            sys.stderr.write(f"study readme: {name}\n")
        run_study(name, out, cfg=cfg, progress=progress, resume=resume)
    if not parallel.is_root():
        return None
    for prob in ("max-range", "min-tms-weight"):
        if progress:
            sys.stderr.write(f"study readme: optimize {prob}\n")
        run_optimization(prob, cfg=cfg, json_path=Path(out) / f"optimize-{prob}.json", out_dir=out, verbose=False)
    write_designs(out, cfg)
    write_comparison(out)
    if progress:
        sys.stderr.write(f"study readme: {time.perf_counter() - t0:.1f} s\n")
    return None


STUDIES: dict[str, tuple[Callable, str]] = {
    "hybridization": (study_hybridization, "h = 0, 0.1, ..., 1 (Figs. 10-12)"),
    "peaker": (study_peaker, "peaker electrical and peaker engine"),
    "backup": (study_backup, "electrical backup and engine backup"),
    "power-sensitivity": (study_power_sensitivity, "power scale 0.9, 1.0, 1.1 x the hybridization grid "
                                                    "(Figs. 13-14)"),
    "tms-points": (study_tms_points, "all-electric motor loop at design, hover, climb, cruise (Fig. 9)"),
    "hx-sizing": (study_hx_sizing, "HX volume, AU, weight vs rejected heat 25-275 hp (Fig. 3)"),
    "tms-effect": (study_tms_effect, "all-electric range with the TMS, without its weight, without it"),
    "envelope": (study_envelope, "robustness: h 0-1, power scale 0.7-1.3, ISA -40..+60 degF, battery "
                                 "250-600 Wh/kg, 144 cold-started cases (convergence summary)"),
    "grid": (study_grid, "495 designs: h x power scale (0.9-1.1) x mission ISA offset (0, 27, 49 degF) x "
                         "battery 300-500 Wh/kg, heat map of range (made for mpiexec)"),
    "dynamic": (study_dynamic, "time-domain thermal mission, hot and cold day, thermal masses (Eq. 8)"),
    "conventions": (study_conventions, "headline ranges under the paper's open conventions"),
    "assumptions": (study_assumptions, "leverage of our assumptions: battery specific power, engine calibration, "
                                       "fuel heating value"),
    "all": (study_all, "the paper's studies (hybridization ... tms-effect), all figures, the comparison table"),
    "readme": (study_readme, "every study the README reports on (all, conventions, assumptions, dynamic, envelope, "
                             "optimization) and designs.json; then `quadrotor-eap report --readme README.md`"),
}


def run_study(name: str, out_dir: str | Path, cfg: Config | None = None, progress: bool = True,
              resume: bool = False, plot: bool = True):
    """Run study ``name`` into ``out_dir`` (and its figures)."""
    if name not in STUDIES:
        raise ConfigError(f"study: unknown study {name!r} (known: {', '.join(STUDIES)})")
    cfg = cfg or Config()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    res = STUDIES[name][0](out, cfg, progress, resume)
    if plot and name != "all" and parallel.is_root():
        from . import figures
        figures.plot_for_study(name, out)
    return res
