"""Study `tms-points`: all-electric motor loop at design, hover, climb, cruise (Fig. 9).

python studies/tms_points.py [DIR]          (same as: quadrotor-eap study tms-points --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("tms-points", sys.argv[1] if len(sys.argv) > 1 else "study_out")
