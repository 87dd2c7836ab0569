"""Masters' own cost per communication step, on two Feedthrough FMUs (y = u) in a chain (a
signal drives the first, the first drives the second), so the FMUs' own work does not hide it.
Prints figures, asserts nothing.

    python python_harness/benchmarks/master_overhead.py [--steps 100000]

Measures (1) a plain fmpy loop (FMU2Slave's high-level getReal/setReal/doStep, the calls a
hand-written script makes, the same per step as the masters: set the signal, one transfer,
record both outputs, two steps), (2) the harness master
(`cluster_lpv_harness.run`), and (3) the native master (`cluster-lpv cosim`, wall time of the
whole command minus the same command over one step, so start-up and loading cancel; CSV
writing included). Needs the tool built (`cargo build --release`) and the FMU runtime.
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from cluster_lpv_harness import parse_scenario, run
REPO = Path(__file__).resolve().parents[2]

SCENARIO = """
name = "feedthrough-loop"
stop_time = {stop}
step = 0.001
auto_connect = false
connections = [["Feedthrough.y", "Feedthrough_2.u"]]
[signals]
"Feedthrough.u" = {{ kind = "ramp", t0 = 0.0, t1 = {stop}, from = 0.0, to = 1.0 }}
"""


def plain_fmpy(fmu: Path, n: int) -> float:
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slaves = []
    for name in ("a", "b"):
        d = extract(str(fmu))
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        slaves.append(s)
    a, b = slaves
    u, y = [vr["u"]], [vr["y"]]
    rows = []
    t0 = time.perf_counter()
    t = 0.0
    for k in range(n):
        a.setReal(u, [t / (n * 1e-3)])
        b.setReal(u, a.getReal(y))
        rows.append((t, a.getReal(y)[0], b.getReal(y)[0]))
        a.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
        b.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
        t = (k + 1) * 1e-3
    dt = time.perf_counter() - t0
    for s in slaves:
        s.terminate()
        s.freeInstance()
    return dt / n


def harness(fmu: Path, n: int) -> float:
    sc = parse_scenario(SCENARIO.format(stop=n * 1e-3))
    t0 = time.perf_counter()
    run([fmu, fmu], sc)
    return (time.perf_counter() - t0) / n


def native(tool: Path, fmu: Path, n: int, tmp: Path) -> float:
    def wall(steps):
        scp = tmp / f"s{steps}.toml"
        scp.write_text(SCENARIO.format(stop=steps * 1e-3))
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            subprocess.run([str(tool), "cosim", "--fmu", str(fmu), "--fmu", str(fmu), "--scenario", str(scp), "--out", str(tmp / "t.csv"), "--quiet"], check=True, capture_output=True)
            best = min(best, time.perf_counter() - t0)
        return best

    return (wall(n) - wall(1)) / (n - 1)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=100_000)
    args = ap.parse_args()
    tool = REPO / "target/release/cluster-lpv"
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        subprocess.run([str(tool), "build-fmus", "--out", str(tmp), "--feedthrough"], check=True, capture_output=True)
        fmu = tmp / "Feedthrough.fmu"
        n = args.steps
        p = plain_fmpy(fmu, n)
        h = harness(fmu, n)
        r = native(tool, fmu, n, tmp)
    print(f"two Feedthrough FMUs, {n} steps of 1 ms, per communication step:")
    print(f"  plain fmpy loop (set, transfer, 2 gets, 2 doSteps): {p * 1e6:8.2f} us")
    print(f"  harness master (the same work):                      {h * 1e6:8.2f} us  ({h / p:.2f} x plain fmpy)")
    print(f"  native master (the same work, CSV included):         {r * 1e6:8.2f} us  ({p / r:.0f} x less than plain fmpy)")


if __name__ == "__main__":
    main()
