"""Sweeps of designs on one reused Problem: a :class:`Case` is one design (a configuration, a power
scale, extra labelled inputs); :func:`sweep_designs` runs a list of them with
:class:`quadrotor_eap.app.sweep.SweepDriver` (an OpenMDAO DOE driver with a ListGenerator), recording
to ``DIR/NAME.db`` and writing one row per case to ``DIR/NAME.csv``: the case inputs, a ``converged``
column with its ``reason``, and the keys of ``quadrotor-eap design --json`` as columns. A failed case
is recorded as failed and the sweep goes on.

Every sweep builds **one Problem** (every configuration is data written into its inputs; the
all-engine case included: the electrical chain and its cooling loops are solved at the reference size
and scaled to zero, ``quadrotor_eap.electrical.size_scaling``).
"""

from __future__ import annotations

import csv
import math
import sys
import time
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import openmdao.api as om

from ..config import Config, ConfigError
from ..configurations import Architecture
from ..guess import input_records, set_input_records
from ..inputs import check_input
from ..system import QuadrotorSystem
from . import parallel
from .paths import C_RATE_MAX, HARDWARE_MASS, RANGE
from .result import RESULT_KEYS
from .runner import DesignRunner
from .sweep import Column, SweepDriver, run_sweep, write_rows_atomic

__all__ = ["Case", "sweep_designs", "SweepSession", "read_csv", "write_csv", "CASE_INPUTS", "RESULT_COLUMNS"]

CASE_INPUTS = (
    "engine_sizing_fraction",
    "electrical_sizing_fraction",
    "battery_share",
    "fuel_reserve_at_rated_power",
    "battery_reserve_at_rated_power",
    "power_scale",
    "tms_weight_factor",
    "tms_power_factor",
)
#: CSV columns read from each converged case (the design JSON keys)
RESULT_COLUMNS = tuple(k for k in RESULT_KEYS if k not in ("converged", "reason"))
#: the paper's hybridization grid h = 0, 0.1, ..., 1 and power scales of the power-sensitivity study
HYBRIDIZATION_GRID = tuple(round(0.1 * i, 10) for i in range(11))
POWER_SCALES = (0.9, 1.0, 1.1)


@dataclass(frozen=True)
class Case:
    """One design of a sweep: a configuration, a power scale and extra labelled inputs."""

    arch: Architecture
    power_scale: float = 1.0
    tms_weight_factor: float = 1.0
    tms_power_factor: float = 1.0
    label: str = ""
    extra: tuple = ()  # ((promoted input, value), ...) set on top of the configuration
    #: a cold sweep: the index of an earlier case of the same sweep whose converged state this case
    #: starts from (a case of nearly the same inputs; a failed warm start is retried cold), None: cold
    warm_from: int | None = None

    def inputs(self) -> dict[str, Any]:
        """The model inputs this case sets (architecture, power scale, TMS factors, extra inputs)."""
        d = {
            "engine_sizing_fraction": self.arch.engine_sizing_fraction,
            "electrical_sizing_fraction": self.arch.electrical_sizing_fraction,
            "battery_share": np.asarray(self.arch.battery_shares(), dtype=float),
            "fuel_reserve_at_rated_power": self.arch.fuel_reserve_at_rated_power,
            "battery_reserve_at_rated_power": self.arch.battery_reserve_at_rated_power,
            "power_scale": float(self.power_scale),
        }
        d["tms_weight_factor"] = float(self.tms_weight_factor)
        d["tms_power_factor"] = float(self.tms_power_factor)
        d.update(dict(self.extra))
        return d

    def labels(self) -> dict[str, Any]:
        """The case's label columns of a sweep's CSV row (``label``, ``configuration``, ``case_*``)."""
        lab = {
            "label": self.label or self.arch.name,
            "configuration": self.arch.name,
            "case_hybridization": "" if self.arch.hybridization is None else self.arch.hybridization,
            "case_power_scale": self.power_scale,
            "case_tms_weight_factor": self.tms_weight_factor,
            "case_tms_power_factor": self.tms_power_factor,
        }
        for k, v in self.extra:  # extra inputs: the value (the first entry of a uniform array)
            a = np.atleast_1d(np.asarray(v, dtype=float))
            lab[f"case_{k}"] = float(a[0]) if np.all(a == a[0]) else " ".join(repr(float(x)) for x in a)
        return lab


def sweep_designs(
    cases: list[Case],
    out_dir: str | Path,
    name: str,
    cfg: Config | None = None,
    progress: bool = True,
    resume: bool = False,
    cold: bool = True,
    record: bool = True,
    session: SweepSession | None = None,
    group: int | Sequence[Hashable] = 1,
) -> list[dict[str, Any]] | None:
    """Run ``cases`` on one reused Problem and write ``DIR/NAME.csv``; returns the rows in case order.

    The rows go to ``DIR/NAME.part.csv`` as they finish (flushed per case), so
    an interrupted sweep keeps its finished cases; ``resume`` runs only the missing ones (nothing at
    all when ``NAME.csv`` already holds these cases). After a complete run the part files are
    removed. ``cold`` (default): every case starts from the default initial state, and each Newton
    group from a solution of equal inputs that an earlier cold case of the process kept
    (:class:`~quadrotor_eap.guess.SolutionMemo`: that solution, no Newton pass), so a case's result does not
    depend, beyond round-off (1e-12 relative, tests/app/test_mpi.py; measured 1e-13), on its neighbours,
    on the case order or on the MPI rank that runs it; ``cold=False`` starts from the previous case's
    solution, with a cold retry of a failed attempt. ``record``: also write the SQLite case file ``DIR/NAME.db``.
    ``session``: reuse its set-up Problem when it fits (see :class:`SweepSession`). ``group``: blocks
    of that many consecutive cases, or the cases of one key (a key per case), run on one MPI rank
    (:func:`~quadrotor_eap.app.parallel.my_cases`).

    Under ``mpiexec -n N`` (see :mod:`quadrotor_eap.parallel`) each rank runs the blocks of ``group``
    cases ``(i // group) % N == rank`` on its own serial Problem (``MPI.COMM_SELF``), with its own ``.rank<r>`` part CSV and case
    file; rank 0 gathers the rows and writes ``NAME.csv`` (other ranks return None)."""
    cfg = cfg or Config()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    final = out / f"{name}.csv"
    if resume and final.is_file():
        rows = _complete_rows(final, cases)
        if rows is not None:  # a finished sweep of these cases: nothing to do
            _tidy(out, name)
            if progress:
                sys.stderr.write(f"{name}: all {len(rows)} cases already in {final}; nothing to run\n")
            return rows
    for c in cases:
        if not isinstance(c, Case):
            raise ConfigError(f"{name}: cases must be studies.Case objects, got {type(c).__name__}")
        check_input("power_scale", c.power_scale)
        for k, v in (("tms_weight_factor", c.tms_weight_factor), ("tms_power_factor", c.tms_power_factor), *c.extra):
            check_input(k, v)
    rank, size = parallel.rank_size()
    mine = set(parallel.my_cases(len(cases), group))
    tag = f".rank{rank}" if size > 1 else ""
    idx = [i for i in range(len(cases)) if i in mine]
    rows: dict[int, dict[str, Any]] = {}
    t_start = time.perf_counter()
    try:
        if idx:
            _run_cases(idx, cases, rows, cfg, out, name, tag, rank, size, progress, resume, cold, record, session)
    except Exception as exc:  # never leave the other ranks waiting in the gather
        if size == 1:
            raise
        sys.stderr.write(f"{name}: rank {rank} stopped: {type(exc).__name__}: {exc}\n")
    gathered, missing = parallel.gather_rows(rows, len(cases))
    if gathered is None:  # not rank 0
        return None
    if missing:
        raise RuntimeError(
            f"{name}: cases {missing} produced no row (a rank stopped; see its message); the "
            f"finished cases are in {out}/{name}*.part.csv, rerun with --resume"
        )
    ordered = gathered
    write_csv(ordered, final)
    _tidy(out, name)  # every case is in NAME.csv: the part files go
    if progress:
        nf = sum(1 for r in ordered if not _truthy(r["converged"]))
        ni = sum(1 for r in ordered if _truthy(r["converged"]) and r.get("status") == "infeasible")
        sys.stderr.write(
            f"{name}: {len(ordered)} cases in {time.perf_counter() - t_start:.1f} s, {nf} failed"
            f"{f', {ni} infeasible' if ni else ''}"
            f"{f' on {size} ranks' if size > 1 else ''} -> {out / (name + '.csv')}\n"
        )
    return ordered


def _run_cases(idx, cases, rows, cfg, out, name, tag, rank, size, progress, resume, cold, record, session):
    """Run this rank's cases on one Problem (see :func:`sweep_designs`). In a serial cold sweep with a
    session, a case the session has already solved (same Config, same inputs) is not solved again:
    its row is reused with this sweep's labels (a cold case's numbers do not depend on what ran
    before beyond round-off, see :class:`SweepSession`), and the case file records the cases solved."""
    memo = session is not None and size == 1 and cold and not resume
    reused = []
    if memo:
        reused = [i for i in idx if session.solved_row(cfg, cases[i]) is not None]
        for i in reused:
            row = dict(session.solved_row(cfg, cases[i]))
            row.update(cases[i].labels())
            row["case"] = i
            rows[i] = row
        idx = [i for i in idx if i not in set(reused)]
        if not idx:
            if progress and rank == 0:
                sys.stderr.write(f"{name}{tag}: {len(reused)} cases, every one solved earlier in this session\n")
            return
    sub = [cases[i] for i in idx]
    names = {k for c in sub for k in c.inputs()}
    runner = session.runner_for(cfg, names) if (session is not None and size == 1) else None
    if runner is None:
        comm = parallel.self_comm() if size > 1 else None
        prob = om.Problem(QuadrotorSystem(config=cfg), comm=comm, reports=False)
        prob.driver = SweepDriver(prob)  # in place at the setup (its MPI communicator)
        for n in sorted(names):
            prob.model.add_design_var(n)
        prob.setup()
        runner = DesignRunner(prob, cfg)
        if session is not None and size == 1:
            session.keep(cfg, runner)
    prob = runner.problem
    t_case = {}
    warm = _WarmStates(idx, cases, runner) if cold else None

    def row_fn(p, k, ok, reason, sub=sub, t_case=t_case):
        c = sub[k]
        runner.attempts = p.driver.attempts
        r = runner.result(c.arch, c.power_scale, ok, reason, time.perf_counter() - t_case.get(k, 0.0))
        if warm is not None and ok:
            warm.keep(k)
        return r.flat()

    def before(p, k, t_case=t_case):
        t_case[k] = time.perf_counter()
        runner.start_case()
        if cold:
            runner.reset()
            warm.start(k)

    runner.reset()  # a reused Problem: start from its default state
    show = progress and rank == 0
    if show:
        again = f" ({len(reused)} solved earlier in this session, {len(sub)} to solve)" if reused else ""
        sys.stderr.write(
            f"{name}{tag}: {len(sub) + len(reused)} cases{again}{f' (rank 0 of {size})' if size > 1 else ''}\n"
        )
    res = run_sweep(
        prob,
        [c.inputs() for c in sub],
        [c.labels() for c in sub],
        [Column(k, k) for k in RESULT_COLUMNS],
        out / f"{name}{tag}.part.csv",
        case_file=out / f"{name}{tag}.db" if record else None,
        check=runner.check,
        before_case=before,
        progress=show,
        resume=resume,
        row_fn=row_fn,
        # a cold case is not retried from the same start; a warm-started one is retried cold
        reset=None if cold and not warm.any else (lambda p: runner.reset()),
        warm_start=warm.started if cold and warm.any else None,
        record_includes=[RANGE.name, HARDWARE_MASS.name, "storage.*", C_RATE_MAX.name],
        set_up=True,
        name=f"{name}{tag}",
    )
    for k, row in zip(idx, res.rows):
        row = dict(row)
        row["case"] = k
        rows[k] = row
        if memo and session.runner is runner:
            session.remember(cfg, cases[k], row)


class _WarmStates:
    """The converged states a cold sweep's cases start from (:attr:`Case.warm_from`): kept after
    their case converged with the groups' guess records (:func:`~quadrotor_eap.guess.input_records`),
    set after the cold reset of each case that names them (so every Newton group starts from that
    state or its memo, and a group whose inputs did not change keeps it), dropped after their last
    use. A case whose source did not converge, or ran on another rank or in an earlier run
    (``--resume``), starts cold."""

    def __init__(self, idx: list[int], cases: list[Case], runner: DesignRunner):
        self.idx, self.cases, self.runner = idx, cases, runner
        self.uses: dict[int, int] = {}
        for i in idx:
            src = cases[i].warm_from
            if src is not None:
                self.uses[src] = self.uses.get(src, 0) + 1
        self.any = bool(self.uses)
        self.states: dict[int, np.ndarray] = {}
        self.warm: set[int] = set()

    def keep(self, k: int) -> None:
        """Case ``k`` (of this rank's list) converged: keep its state if a later case starts there."""
        if self.uses.get(self.idx[k]):
            model = self.runner.problem.model
            self.states[self.idx[k]] = (model.get_nonlinear_vectors()[1].asarray().copy(), input_records(model))

    def start(self, k: int) -> None:
        """After the cold reset of case ``k``: set the state it starts from, if kept."""
        src = self.cases[self.idx[k]].warm_from
        self.warm.discard(k)
        if src is None:
            return
        kept = self.states.get(src)
        if kept is not None:
            model = self.runner.problem.model
            model.get_nonlinear_vectors()[1].set_val(kept[0])
            set_input_records(model, kept[1])  # the groups' guesses keep it where their inputs allow
            self.warm.add(k)
        self.uses[src] -= 1
        if self.uses[src] == 0:
            self.states.pop(src, None)

    def started(self, k: int) -> bool:
        """Case ``k`` started from a kept state (a failure gets a cold retry)."""
        return k in self.warm


class SweepSession:
    """The set-up sweep Problem (its :class:`~quadrotor_eap.app.runner.DesignRunner`) shared by the
    sweeps of one run: ``study all`` runs five sweeps and tms-points on one set-up Problem instead of
    six. A sweep reuses it when it has the same Config object and design variables covering the
    sweep's case inputs; every case starts from the state captured after its setup, so a case's
    numbers are those of a fresh Problem."""

    def __init__(self):
        self.config: Config | None = None
        self.runner: DesignRunner | None = None
        self._rows: dict[tuple, dict[str, Any]] = {}  # rows of the cold cases solved on ``runner``

    def runner_for(self, cfg: Config, names: set[str]) -> DesignRunner | None:
        """The kept runner when it fits ``cfg`` and the case inputs ``names``, else None."""
        if self.runner is None or self.config is not cfg:
            return None
        if names <= set(self.runner.problem.model.get_design_vars(recurse=True, use_prom_ivc=True)):
            return self.runner
        return None

    def keep(self, cfg: Config, runner: DesignRunner) -> None:
        """Keep ``cfg`` and its runner for the next sweep of the session."""
        self.config, self.runner = cfg, runner
        self._rows = {}

    @staticmethod
    def _key(case: Case) -> tuple:
        return tuple(
            (k, tuple(np.ravel(np.asarray(v, dtype=float)).tolist())) for k, v in sorted(case.inputs().items())
        )

    def solved_row(self, cfg: Config, case: Case) -> dict[str, Any] | None:
        """The row of ``case`` if it was solved cold on the kept Problem of ``cfg``, else None."""
        return self._rows.get(self._key(case)) if cfg is self.config else None

    def remember(self, cfg: Config, case: Case, row: dict[str, Any]) -> None:
        """Keep the row of a case just solved cold on the kept Problem of ``cfg``."""
        if cfg is self.config:
            self._rows[self._key(case)] = dict(row)


def _truthy(v) -> bool:
    return v is True or str(v).strip().lower() in ("true", "1")


def write_csv(rows: list[dict[str, Any]], path: Path) -> None:
    """Write rows (dicts; the header is every key in first-seen order), atomically: a temporary file
    renamed over ``path``."""
    header = list(dict.fromkeys(k for r in rows for k in r)) if rows else []
    write_rows_atomic(path, header, rows)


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
