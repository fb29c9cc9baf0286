"""Study `backup`: electrical backup and engine backup.

python studies/backup.py [DIR]          (same as: quadrotor-eap study backup --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("backup", sys.argv[1] if len(sys.argv) > 1 else "study_out")
