"""Serial vs ``mpiexec -n 2`` wall time of the same sweep, and ``study all`` wall time.

    python benchmarks/sweep_scaling.py [STUDY]      (default: power-sensitivity, 33 designs)

Runs the CLI in subprocesses (the honest end-to-end time a user sees, imports included) and prints
seconds and the speed-up ratio. Needs the ``mpi`` extra for the parallel run.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time


def _time(cmd):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=dict(os.environ, OPENMDAO_REPORTS="0"))
    return time.perf_counter() - t


def main(study: str = "power-sensitivity") -> dict:
    py = sys.executable
    mpiexec = shutil.which("mpiexec", path=os.path.dirname(py) + os.pathsep + os.environ.get("PATH", ""))
    with tempfile.TemporaryDirectory() as d:
        out = {"serial_s": _time([py, "-m", "quadrotor_eap", "study", study, "--out", f"{d}/s", "--quiet"])}
        print(f"{study:<20s} serial            {out['serial_s']:7.1f} s")
        if mpiexec:
            out["mpi2_s"] = _time(
                [mpiexec, "-n", "2", py, "-m", "quadrotor_eap", "study", study, "--out", f"{d}/p", "--quiet"]
            )
            print(
                f"{study:<20s} mpiexec -n 2      {out['mpi2_s']:7.1f} s   speed-up {out['serial_s'] / out['mpi2_s']:.2f}x"
            )
        else:
            print("mpiexec not found: pip install -e '.[mpi]'")
        out["all_s"] = _time([py, "-m", "quadrotor_eap", "study", "all", "--out", f"{d}/a", "--quiet"])
        print(f"{'study all':<20s} serial            {out['all_s']:7.1f} s")
    return out


if __name__ == "__main__":
    main(*sys.argv[1:])
