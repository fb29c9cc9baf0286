"""Timing of the integrated model: cold start (build + setup + first solve) and the warm solve of one
configuration in a reused Problem. Prints seconds and the cold/warm ratio.

    python benchmarks/system_timing.py
"""

import os
import statistics
import time

os.environ.setdefault("OPENMDAO_REPORTS", "0")


def main(repeats: int = 7) -> dict:
    t0 = time.perf_counter()
    from quadrotor_eap.model import QuadrotorModel

    t_import = time.perf_counter() - t0
    t0 = time.perf_counter()
    m = QuadrotorModel()
    r = m.run("all-electric")
    cold = time.perf_counter() - t0
    assert r.converged, r.reason
    out = {"import_s": t_import, "cold_s": cold}
    for name in ("all-electric", "h=0.5", "peaker-electric"):
        m.run(name)
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            res = m.run(name)
            times.append(time.perf_counter() - t)
            assert res.converged, res.reason
        out[f"warm_{name}_s"] = statistics.median(times)
    # switching configuration every solve (warm start from the previous, different design)
    seq = ["h=0.2", "peaker-electric", "h=0.8", "backup-engine", "all-electric", "peaker-engine"] * 2
    sw = []
    for name in seq:
        t = time.perf_counter()
        res = m.run(name)
        sw.append(time.perf_counter() - t)
        assert res.converged, res.reason
    out["switching_s"] = statistics.median(sw)
    print(f"import quadrotor_eap.model      {t_import:7.3f} s")
    print(f"cold (build+setup+first solve)  {cold:7.3f} s")
    for k, v in out.items():
        if k.startswith("warm_"):
            print(f"{k[5:-2] + ' warm (median)':<31s} {v:7.3f} s   cold/warm = {cold / v:5.1f}")
    print(
        f"{'another configuration (median)':<31s} {out['switching_s']:7.3f} s   cold/warm = "
        f"{cold / out['switching_s']:5.1f}"
    )
    return out


if __name__ == "__main__":
    main()
