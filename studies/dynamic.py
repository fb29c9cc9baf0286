"""Issue 11: dynamic thermal mission (Eq. 8 thermal masses), hot and cold day, on/off bypass.

Usage: python studies/dynamic.py [out_dir]   (default: dynamic_out/)
"""

import sys

from quadrotor_eap.app.dynamic_study import dynamic_study

if __name__ == "__main__":
    res = dynamic_study(sys.argv[1] if len(sys.argv) > 1 else "dynamic_out")
    for r in res["rows"]:
        print(
            f"{r['configuration']:>14s} {r['case']:>14s} {r['check']:>20s} {r['kind']} {r['extreme_degF']:8.2f} degF "
            f"(limit {r['limit_degF']:g}) beyond {r['time_beyond_s']:7.1f} s longest {r['longest_beyond_s']:7.1f} s last at {r['last_beyond_s']:7.1f} s "
            f"{'ok' if r['ok'] else 'NO'}"
        )
    print("wrote", ", ".join(res["paths"]))
