"""Study `power-sensitivity`: power scale 0.9, 1.0, 1.1 x the hybridization grid (Figs. 13-14).

python studies/power_sensitivity.py [DIR]          (same as: quadrotor-eap study power-sensitivity --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("power-sensitivity", sys.argv[1] if len(sys.argv) > 1 else "study_out")
