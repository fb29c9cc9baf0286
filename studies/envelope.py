"""Study `envelope`: robustness: h 0-1, power scale 0.7-1.3, ISA -40..+60 degF, battery 250-600 Wh/kg, 144 cold-started cases (convergence summary).

python studies/envelope.py [DIR]          (same as: quadrotor-eap study envelope --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("envelope", sys.argv[1] if len(sys.argv) > 1 else "study_out")
