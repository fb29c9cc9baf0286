"""Compare every numeric CSV column (and every number in the JSON files) of two study output folders.

    python benchmarks/compare_outputs.py DIR_A DIR_B [--rtol 1e-9] [--atol 1e-12] [--skip solve_time_s ...]

Files are matched by relative path; rows by position. Timing columns (``solve_time_s`` and the other wall-time
columns) are skipped by default; ``--strict-iterations`` also requires ``newton_iterations`` and
``attempts`` to be equal (by default they are reported, not failed); ``residual_norm`` (the round-off
left after a converged solve) counts as equal when both values are below 1e-9.
Exit status 0 when everything matches, 1 otherwise.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

DEFAULT_SKIP = ("solve_time_s", "wall_time_s", "elapsed_s", "seconds")
SOFT = ("newton_iterations", "attempts")
#: round-off by nature (the residual 2-norm left after a converged solve, ~1e-11): equal when both
#: are below NOISE_ATOL, and left out of the "largest relative difference"
NOISE = ("residual_norm",)
NOISE_ATOL = 1e-9
_WORST = {"rel": 0.0, "where": ""}
#: the "largest relative difference" line looks at numbers of at least this magnitude (round-off
#: residues such as an energy balance's 1e-16 closure error have no meaningful relative difference)
TRACK_MIN = 1e-6


def _track(a: float, b: float, where: str) -> None:
    if math.isfinite(a) and math.isfinite(b) and a != b and max(abs(a), abs(b)) >= TRACK_MIN:
        r = abs(a - b) / max(abs(a), abs(b))
        if r > _WORST["rel"]:
            _WORST.update(rel=r, where=where)


def _num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def _close(a: float, b: float, rtol: float, atol: float) -> bool:
    if math.isnan(a) and math.isnan(b):
        return True
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= atol + rtol * max(abs(a), abs(b))


def compare_csv(pa: Path, pb: Path, rtol, atol, skip, strict_iter, out):
    ra = list(csv.DictReader(pa.open()))
    rb = list(csv.DictReader(pb.open()))
    bad = soft = 0
    if len(ra) != len(rb):
        out.append(f"{pa.name}: {len(ra)} rows vs {len(rb)}")
        return 1, 0, 0
    cols = list(ra[0].keys()) if ra else []
    if rb and set(cols) != set(rb[0].keys()):
        out.append(f"{pa.name}: columns differ: {sorted(set(cols) ^ set(rb[0].keys()))}")
        bad += 1
    n = 0
    for i, (a, b) in enumerate(zip(ra, rb)):
        for c in cols:
            if c in skip or c not in b:
                continue
            va, vb = a[c], b[c]
            fa, fb = _num(va), _num(vb)
            if fa is None or fb is None:
                if va != vb and not (
                    c == "reason" and fa is None and fb is None and va.split(":")[0] == vb.split(":")[0]
                ):
                    out.append(f"{pa.name} row {i} {c}: {va!r} vs {vb!r}")
                    bad += 1
                continue
            n += 1
            if c not in SOFT + NOISE:
                _track(fa, fb, f"{pa.name} row {i} {c}")
            if c in NOISE and abs(fa) <= NOISE_ATOL and abs(fb) <= NOISE_ATOL:
                continue
            if not _close(fa, fb, rtol, atol):
                if c in SOFT and not strict_iter:
                    soft += 1
                    out.append(f"  (soft) {pa.name} row {i} {c}: {va} vs {vb}")
                else:
                    bad += 1
                    out.append(
                        f"{pa.name} row {i} {c}: {va} vs {vb} (rel {abs(fa - fb) / max(abs(fa), abs(fb), 1e-300):.2e})"
                    )
    return bad, soft, n


def _flat(x, pre=""):
    if isinstance(x, dict):
        for k, v in x.items():
            yield from _flat(v, f"{pre}.{k}" if pre else str(k))
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from _flat(v, f"{pre}[{i}]")
    else:
        yield pre, x


def compare_json(pa: Path, pb: Path, rtol, atol, skip, strict_iter, out):
    fa = dict(_flat(json.loads(pa.read_text())))
    fb = dict(_flat(json.loads(pb.read_text())))
    bad = soft = n = 0
    for k in sorted(set(fa) | set(fb)):
        leaf = k.rsplit(".", 1)[-1]
        if leaf in skip:
            continue
        va, vb = fa.get(k), fb.get(k)
        if isinstance(va, (int, float)) and isinstance(vb, (int, float)) and not isinstance(va, bool):
            n += 1
            if leaf not in SOFT + NOISE:
                _track(float(va), float(vb), f"{pa.name} {k}")
            if leaf in NOISE and abs(float(va)) <= NOISE_ATOL and abs(float(vb)) <= NOISE_ATOL:
                continue
            if not _close(float(va), float(vb), rtol, atol):
                if leaf in SOFT and not strict_iter:
                    soft += 1
                else:
                    bad += 1
                    out.append(f"{pa.name} {k}: {va} vs {vb}")
        elif va != vb and not (va is None and vb is None):
            bad += 1
            out.append(f"{pa.name} {k}: {va!r} vs {vb!r}")
    return bad, soft, n


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--rtol", type=float, default=1e-9)
    ap.add_argument("--atol", type=float, default=1e-12)
    ap.add_argument("--skip", nargs="*", default=list(DEFAULT_SKIP))
    ap.add_argument("--strict-iterations", action="store_true")
    ap.add_argument("--verbose", action="store_true", help="list every iteration-count difference")
    args = ap.parse_args(argv)
    A, B = Path(args.a), Path(args.b)
    files = sorted(p.relative_to(A) for p in A.rglob("*") if p.suffix in (".csv", ".json"))
    tot_bad = tot_soft = tot_n = 0
    out: list[str] = []
    missing = [str(f) for f in files if not (B / f).exists()]
    for f in files:
        if not (B / f).exists():
            continue
        fn = compare_csv if f.suffix == ".csv" else compare_json
        bad, soft, n = fn(A / f, B / f, args.rtol, args.atol, set(args.skip), args.strict_iterations, out)
        tot_bad += bad
        tot_soft += soft
        tot_n += n
        print(
            f"{str(f):<40s} {n:7d} numbers  {'OK' if not bad else f'{bad} DIFFER'}"
            + (f"  ({soft} iteration-count differences)" if soft else "")
        )
    for line in out[:200]:
        if args.verbose or not line.startswith("  (soft)"):
            print(line)
    if missing:
        print("missing in B:", ", ".join(missing))
    print(
        f"{len(files) - len(missing)} files, {tot_n} numbers compared at rtol {args.rtol:g}: "
        f"{'all equal' if not tot_bad and not missing else f'{tot_bad} differ'}"
        + (f"; {tot_soft} iteration-count differences (reported only)" if tot_soft else "")
    )
    print(
        f"largest relative difference (numbers >= {TRACK_MIN:g} in size) {_WORST['rel']:.3g}"
        + (f" ({_WORST['where']})" if _WORST["where"] else "")
    )
    return 0 if not tot_bad and not missing else 1


if __name__ == "__main__":
    sys.exit(main())
