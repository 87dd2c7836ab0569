"""Runs an SSP package in DNV's libcosim (libcosimpy) and writes the trace of the requested
variables after every step, as CSV: `python libcosim_runner.py PKG.ssp OUT.csv N_STEPS
COMPONENT.VAR ...`. A separate process: libcosim may end the process (e.g. a segfault when no
step size is given), which must not take the test runner with it. The step size comes from the
package's OSP annotation (no argument is passed)."""

import sys

import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver


def main(ssp: str, out: str, n_steps: int, wanted: list[str]) -> int:
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp_path=ssp)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = []
    for w in wanted:
        comp, var = w.split(".", 1)
        if comp not in index:
            raise SystemExit(f"libcosim has no component {comp} (it has {sorted(index)})")
        found = [v.reference for v in ex.slave_variables(index[comp]) if v.name.decode() == var]
        if not found:
            raise SystemExit(f"{comp} has no variable {var}")
        refs.append((index[comp], found[0]))
    rows = np.empty((n_steps, len(wanted) + 1))
    for k in range(n_steps):
        ex.step()
        rows[k, 0] = ex.status().current_time * 1e-9
        for j, (s, r) in enumerate(refs):
            rows[k, j + 1] = obs.last_real_values(s, [r])[0]
    np.savetxt(out, rows, delimiter=",", header=",".join(["time"] + wanted), comments="", fmt="%.17g")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]))
