"""Study `tms-effect`: all-electric range with the TMS, without its weight, without it.

python studies/tms_effect.py [DIR]          (same as: quadrotor-eap study tms-effect --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("tms-effect", sys.argv[1] if len(sys.argv) > 1 else "study_out")
