"""Load the two FMUs, connect them, run the paper's scenario, plot theta_c.

    python paper_theta_c.py [--dist FOLDER] [--controller LPV1_any_heading]

FOLDER holds the FMUs (`cluster-lpv build-fmus`); default: $CLUSTER_LPV_DIST, else ./dist.
Runs from any directory: the scenario ships with the package.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from cluster_lpv_harness import fmu_path, load_scenario, run

parser = argparse.ArgumentParser()
parser.add_argument("--dist", help="folder with the FMUs (default: $CLUSTER_LPV_DIST, else ./dist)")
parser.add_argument("--controller", default="LPV1_any_heading", help="ClusterLpv_<name>.fmu (default: LPV1_any_heading)")
args = parser.parse_args()

# Outputs connect to the inputs of the same name: the plant's c.* and v.* to the controller,
# the controller's v_cmd.* to the plant's v_cmd.*. The scenario drives c_ref.*.
scenario = load_scenario("paper")  # shipped with the package; or a path to your own .toml
controller = fmu_path(f"ClusterLpv_{args.controller}", args.dist)
plant = fmu_path("TwoRoverPlant", args.dist)
result = run([controller, plant], scenario)
trace = result.trace  # numpy structured array: trace["time"], trace["c.theta_c"], ...

plt.plot(trace["time"], np.degrees(trace["c_ref.theta_c"]), ":", label="reference")
plt.plot(trace["time"], np.degrees(trace["c.theta_c"]), label="theta_c")
plt.xlabel("t (s)")
plt.ylabel("theta_c (deg)")
plt.legend()
plt.savefig("theta_c.png", dpi=100)
print("wrote theta_c.png;", len(trace), "rows;", len(result.messages), "messages from the FMUs")
