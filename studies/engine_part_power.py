"""Study `engine-part-power` (issue 16): PSFC vs power fraction for the single-spool and free-turbine
engines, the headline configurations with each architecture, and the cold-start envelope.

    python studies/engine_part_power.py [DIR]     (same as: quadrotor-eap study engine-part-power --out DIR)
"""

import sys

from quadrotor_eap.app.studies import run_study

run_study("engine-part-power", sys.argv[1] if len(sys.argv) > 1 else "study_out")
