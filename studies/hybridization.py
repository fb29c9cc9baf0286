"""Study `hybridization`: h = 0, 0.1, ..., 1 (Figs. 10-12).

python studies/hybridization.py [DIR]          (same as: quadrotor-eap study hybridization --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("hybridization", sys.argv[1] if len(sys.argv) > 1 else "study_out")
