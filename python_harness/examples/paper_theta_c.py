"""Load the two FMUs, connect them, run the paper's scenario, plot theta_c.

    .venv/bin/python python_harness/examples/paper_theta_c.py [dist/ClusterLpv_LPV1_any_heading.fmu]
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from cluster_lpv_harness import load_scenario, run

controller = sys.argv[1] if len(sys.argv) > 1 else "dist/ClusterLpv_LPV1_any_heading.fmu"

# Outputs connect to the inputs of the same name: the plant's c.* and v.* to the controller,
# the controller's v_cmd.* to the plant's v_cmd.*. The scenario drives c_ref.*.
scenario = load_scenario("scenarios/paper.toml")
result = run([controller, "dist/TwoRoverPlant.fmu"], scenario)
trace = result.trace  # numpy structured array: trace["time"], trace["c.theta_c"], ...

plt.plot(trace["time"], np.degrees(trace["c_ref.theta_c"]), ":", label="reference")
plt.plot(trace["time"], np.degrees(trace["c.theta_c"]), label="theta_c")
plt.xlabel("t (s)")
plt.ylabel("theta_c (deg)")
plt.legend()
plt.savefig("theta_c.png", dpi=100)
print("wrote theta_c.png;", len(trace), "rows;", len(result.messages), "messages from the FMUs")
