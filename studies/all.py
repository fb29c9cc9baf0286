"""Study `all`: the paper's studies (hybridization ... tms-effect), all figures, the comparison table.

python studies/all.py [DIR]          (same as: quadrotor-eap study all --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("all", sys.argv[1] if len(sys.argv) > 1 else "study_out")
