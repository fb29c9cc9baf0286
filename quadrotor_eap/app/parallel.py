"""Case-parallel sweeps under MPI (``mpiexec -n N quadrotor-eap study NAME --out DIR``).

Why not ``DOEDriver(run_parallel=True)``: it needs petsc4py (no wheel; a ~16-minute source build) and
distributes through OpenMDAO's parallel machinery, which a sweep of independent serial solves does not
need. Instead each rank builds its **own serial Problem on ``MPI.COMM_SELF``** and runs the cases
in blocks of ``group`` consecutive cases, ``(i // group) % size == rank`` (round robin: neighbouring
blocks cost about the same, so the load balances; a block keeps the cases that share memoized
sub-solutions on one rank), or by the sweep's sharing keys (:func:`my_cases`), records to its own case file ``DIR/NAME.rank<r>.db`` and writes its rows to its own part
CSV; rank 0 gathers every rank's rows (``comm.gather``) and writes the one ``DIR/NAME.csv``, in case
order, identical to the serial file. A case that fails is a row with ``converged = False`` on its
rank, never an exception, so no rank leaves the collective early and nothing hangs; a rank that dies
outright is reported by rank 0 (its cases are missing from the gathered rows and are listed).

mpi4py comes from the optional extra ``mpi`` (``pip install -e '.[mpi]'``: mpi4py + the MPICH wheels
from PyPI). Without it, or under a single process, everything runs serially.
"""

from __future__ import annotations

import os
from collections.abc import Hashable, Sequence
from typing import Any

__all__ = ["world", "rank_size", "my_cases", "gather_rows", "is_root", "self_comm"]


def world():
    """``MPI.COMM_WORLD`` when running under mpiexec with more than one process, else None."""
    if os.environ.get("QUADROTOR_EAP_NO_MPI"):
        return None
    try:
        from mpi4py import MPI  # noqa: PLC0415
    except ImportError:
        return None
    comm = MPI.COMM_WORLD
    return comm if comm.size > 1 else None


def self_comm():
    """``MPI.COMM_SELF`` (a serial Problem on each rank) or None without MPI."""
    try:
        from mpi4py import MPI  # noqa: PLC0415
    except ImportError:
        return None
    return MPI.COMM_SELF


def rank_size() -> tuple[int, int]:
    """``(rank, size)`` of the MPI world, ``(0, 1)`` without MPI."""
    c = world()
    return (0, 1) if c is None else (c.rank, c.size)


def is_root() -> bool:
    """True on rank 0 (and without MPI)."""
    return rank_size()[0] == 0


def my_cases(n: int, group: int | Sequence[Hashable] = 1) -> list[int]:
    """Indices of the cases this rank runs.

    ``group`` an int: round robin over blocks of that many consecutive cases (1: case by case). A
    sweep whose consecutive cases share memoized sub-solutions (e.g. the configurations of one
    uncertainty sample: the same reference-size electrical chain and cooling loops) passes their
    count, so they stay on one rank. ``group`` a sequence of ``n`` keys: the cases of one key run on
    one rank, the keys dealt round robin in order of first appearance (for cases that share
    sub-solutions without being neighbours, e.g. the grid's specific energies of one ISA offset and
    power scale)."""
    r, s = rank_size()
    if isinstance(group, int):
        return [i for i in range(n) if (i // group) % s == r]
    if len(group) != n:
        raise ValueError(f"my_cases: {len(group)} keys for {n} cases")
    order: dict[Hashable, int] = {}
    for k in group:
        order.setdefault(k, len(order))
    return [i for i in range(n) if order[group[i]] % s == r]


def gather_rows(rows: dict[int, dict[str, Any]], n: int) -> tuple[list[dict[str, Any]] | None, list[int]]:
    """Gather every rank's ``{case index: row}`` on rank 0. Returns (rows in case order, missing
    indices) on rank 0 and (None, []) elsewhere; serially, the rows themselves."""
    c = world()
    if c is None:
        missing = [i for i in range(n) if i not in rows]
        return [rows[i] for i in range(n) if i in rows], missing
    parts = c.gather(rows, root=0)
    if c.rank != 0:
        return None, []
    merged: dict[int, dict[str, Any]] = {}
    for p in parts:
        merged.update(p)
    missing = [i for i in range(n) if i not in merged]
    return [merged[i] for i in range(n) if i in merged], missing
