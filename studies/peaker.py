"""Study `peaker`: peaker electrical and peaker engine.

python studies/peaker.py [DIR]          (same as: quadrotor-eap study peaker --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("peaker", sys.argv[1] if len(sys.argv) > 1 else "study_out")
