"""cProfile of the model's hot paths; prints the top entries.

    python benchmarks/profile_solve.py [--what solve|switch|cold|engine|sweep] [--n 4] [--top 25]
                                       [--sort tottime|cumtime] [--dump FILE]

``solve`` (default): warm solves of one reused Problem, the configuration changing every solve (so
every solve is a real Newton solve); ``switch``: the same over benchmarks/_measure.py's switching
sequence; ``cold``: cold solves (every case from the default initial state, as the
sweeps run them); ``engine``: warm off-design engine points (benchmarks/engine_point.py's set-up);
``sweep``: a short sweep (the power-sensitivity cases at one power scale, 11 designs, through
``sweep_designs`` with its recorder and CSV).
"""

from __future__ import annotations

import argparse
import cProfile
import io
import os
import pstats
import sys
import tempfile

os.environ.setdefault("OPENMDAO_REPORTS", "0")
os.environ.setdefault("MPLBACKEND", "Agg")

CASES = ("h=0.2", "peaker-electric", "h=0.8", "all-electric", "backup-engine", "h=0.5")
#: benchmarks/_measure.py's switching sequence
SWITCHES = ("h=0.2", "peaker-electric", "h=0.8", "backup-engine", "all-electric", "peaker-engine")


def _model():
    from quadrotor_eap.model import QuadrotorModel

    m = QuadrotorModel()
    m.run("h=0.5")  # cold start outside the profile
    return m


def _solves(n: int, cold: bool, cases=CASES):
    m = _model()

    def work():
        for i in range(n):
            r = m.run(cases[i % len(cases)], cold=cold)
            assert r.converged, r.reason

    return work


def _engine(n: int):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from engine_point import build, warm_time

    _des, off = build(1)
    off.run_model()
    return lambda: warm_time(off, max(n, 1) * 10, 1)


def _sweep(n: int):
    from quadrotor_eap.app.studies import Case, sweep_designs
    from quadrotor_eap.config import Config
    from quadrotor_eap.configurations import hybrid

    cfg = Config()
    hs = [k / 10 for k in range(11)][: max(n, 1) * 11]
    cases = [Case(hybrid(h, cfg), label=f"h={h:g}") for h in hs]
    out = tempfile.mkdtemp(prefix="qe_prof_")
    return lambda: sweep_designs(cases, out, "profile", cfg, progress=False)


def profile(n: int = 4, top: int = 25, sort: str = "tottime", out=None, what: str = "solve") -> str:
    work = {
        "solve": lambda: _solves(n, False),
        "switch": lambda: _solves(n, False, SWITCHES),
        "cold": lambda: _solves(n, True),
        "engine": lambda: _engine(n),
        "sweep": lambda: _sweep(1),
    }[what]()
    pr = cProfile.Profile()
    pr.enable()
    work()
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
    ap.add_argument("--what", default="solve", choices=("solve", "switch", "cold", "engine", "sweep"))
    ap.add_argument("--n", type=int, default=4)
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--sort", default="tottime")
    ap.add_argument("--dump", default=None, help="write the raw pstats file here")
    a = ap.parse_args(argv)
    print(profile(a.n, a.top, a.sort, a.dump, a.what))


if __name__ == "__main__":
    main()
