"""The h-only optimizer problems (issue 8; the CLI's ``optimize --legacy``): thin script over
:func:`quadrotor_eap.app.optimization.run_optimization`. The architecture problems are
``studies/optimize_architecture.py``.

Usage:  python studies/optimize_sizing.py [--problem max-range|min-tms-weight|both]
                                                        [--out DIR] [--json FILE]
Writes ``optimize-<problem>.json`` and ``optimize-<problem>.png`` (convergence history) into DIR
(default ``studies/out``) unless --json names the file (one problem only).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from quadrotor_eap.app.optimization import PROBLEMS, run_optimization


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problem", default="both", choices=PROBLEMS + ("both",))
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "out"))
    ap.add_argument("--json", default=None, help="JSON result file (one problem only)")
    a = ap.parse_args(argv)
    problems = PROBLEMS if a.problem == "both" else (a.problem,)
    if a.json and len(problems) > 1:
        ap.error("--json needs a single --problem")
    ok = True
    for prob in problems:
        js = a.json or str(Path(a.out) / f"optimize-{prob}.json")
        ok &= run_optimization(prob, json_path=js, out_dir=a.out)["success"]
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
