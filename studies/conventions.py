"""Study `conventions`: headline ranges under the paper's open conventions.

python studies/conventions.py [DIR]          (same as: quadrotor-eap study conventions --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("conventions", sys.argv[1] if len(sys.argv) > 1 else "study_out")
