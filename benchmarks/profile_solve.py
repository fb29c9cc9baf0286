"""cProfile of warm solves of the integrated model (one reused Problem, the configuration changing
every solve so that every solve is a real Newton solve); prints the top entries.

    python benchmarks/profile_solve.py [--n 4] [--top 25] [--sort tottime|cumtime]
"""

from __future__ import annotations

import argparse
import cProfile
import io
import os
import pstats

os.environ.setdefault("OPENMDAO_REPORTS", "0")

CASES = ("h=0.2", "peaker-electric", "h=0.8", "all-electric", "backup-engine", "h=0.5")


def profile(n: int = 4, top: int = 25, sort: str = "tottime", out=None) -> str:
    from quadrotor_eap.model import QuadrotorModel

    m = QuadrotorModel()
    m.run("h=0.5")  # cold start outside the profile
    pr = cProfile.Profile()
    pr.enable()
    for i in range(n):
        r = m.run(CASES[i % len(CASES)])
        assert r.converged, r.reason
    pr.disable()
    s = io.StringIO()
    st = pstats.Stats(pr, stream=s)
    st.strip_dirs().sort_stats(sort).print_stats(top)
    text = s.getvalue()
    if out:
        st.dump_stats(out)
    return text


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=4)
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--sort", default="tottime")
    ap.add_argument("--dump", default=None, help="write the raw pstats file here")
    a = ap.parse_args(argv)
    print(profile(a.n, a.top, a.sort, a.dump))


if __name__ == "__main__":
    main()
