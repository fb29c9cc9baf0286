"""Paper Fig. 3: heat-exchanger volume, AU and weight versus rejected heat (25-275 hp).

Usage: python studies/hx_sizing.py [out_dir]   (default: hx_sizing_out/)
"""

import sys

from quadrotor_eap.app.hx_sizing import hx_sizing_study

if __name__ == "__main__":
    res = hx_sizing_study(sys.argv[1] if len(sys.argv) > 1 else "hx_sizing_out")
    print(f"R^2 AU(V) = {res['r2_AU']:.9f}, R^2 weight(V) = {res['r2_weight']:.9f}; wrote {', '.join(res['paths'])}")
