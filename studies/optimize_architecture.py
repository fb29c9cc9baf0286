"""The architecture problems (issue 17) and the transient TMS sizing (issue 20): thin script over
:func:`quadrotor_eap.app.optimization.architecture.run_architecture` and
:func:`quadrotor_eap.app.optimization.transient.run_transient` (the CLI's ``optimize --problem``).

Usage:  python studies/optimize_architecture.py [--problem max-range|min-fuel|front|min-tms-weight|transient-tms]
                                                [--out DIR]
Writes ``DIR/<problem>.json`` and the problem's figures (default ``studies/out``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from quadrotor_eap.app.optimization.architecture import ARCH_PROBLEMS, run_architecture


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problem", default="max-range", choices=ARCH_PROBLEMS + ("transient-tms",))
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "out"))
    a = ap.parse_args(argv)
    js = Path(a.out) / f"{a.problem}.json"
    if a.problem == "transient-tms":
        from quadrotor_eap.app.optimization.transient import run_transient

        res = run_transient(json_path=js, out_dir=a.out, verbose=True)
    else:
        res = run_architecture(a.problem, json_path=js, out_dir=a.out)
    return 0 if res.get("success") else 1


if __name__ == "__main__":
    sys.exit(main())
