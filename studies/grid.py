"""Study `grid`: 495 designs: h x power scale (0.9-1.1) x mission ISA offset (0, 27, 49 degF) x battery 300-500 Wh/kg, heat map of range (made for mpiexec).

python studies/grid.py [DIR]          (same as: quadrotor-eap study grid --out DIR; works under mpiexec)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("grid", sys.argv[1] if len(sys.argv) > 1 else "study_out")
