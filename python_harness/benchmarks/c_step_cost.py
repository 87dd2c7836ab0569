"""The cost of one communication step of the C build of an FMU against its Rust build, the same
C loop for both in one run (the FMI 2.0 C-ABI step timer of the workplace, `dostep_cost.c`:
optional fmi2SetReal of moving inputs, fmi2DoStep, fmi2GetReal of the outputs). Prints a table of
ns per step and the ratio C / Rust; asserts nothing.

    python python_harness/benchmarks/c_step_cost.py --dostep /path/to/dostep_cost.c [--steps 200000]

For the plant, the PI controller and the any-heading LPV2 controller: the Rust FMU of dist/ and a copy
of it whose binaries/linux64 library is the C build (`cluster-lpv c-build --target
x86_64-linux`, zig, -O2 -ffp-contract=off). The two are timed alternately, three rounds each
(each round: the median of five batches), and the ratio is of the medians over the rounds, so a
machine that is slower in one part of the run biases neither. Moving inputs: the plant's six
velocity commands, the PI's measured d and theta_c and their references; the LPV controller
twice: with rho moving (the measured d and the robot velocities, so the heading rate omega moves:
K(rho) is re-evaluated and the sampled law's matrices re-formed whenever rho moves more than
rho_tolerance), and with rho fixed (only the measured and reference centre xc move: the law
keeps its matrices after the first steps).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

from fmpy import read_model_description

REPO = Path(__file__).resolve().parents[2]
ROBOT = ("x1", "y1", "theta1", "x2", "y2", "theta2")
CLUSTER = ("xc", "yc", "theta_c", "d", "phi1", "phi2")
# (label, FMU in dist/, --controller artifact or None, moving inputs name -> (offset, amplitude, Hz))
MODELS = [
    ("plant", "TwoRoverPlant", None, {f"v_cmd.{n}": (0.2, 0.5, 0.5) for n in ROBOT}),
    (
        "PI controller",
        "ClusterLpv_PI",
        "controllers/pi.controller.json",
        {"c.d": (2.0, 1.0, 0.2), "c.theta_c": (0.5, 0.5, 0.3), "c_ref.d": (2.5, 1.0, 0.1), "c_ref.theta_c": (0.4, 0.4, 0.2)},
    ),
    (
        "LPV2 rho moving",
        "ClusterLpv_LPV2_any_heading",
        "controllers/lpv2-any-heading.controller.json",
        {"c.d": (2.0, 1.0, 0.2), "c_ref.d": (2.5, 1.0, 0.1), "v.x1": (0.0, 0.5, 0.3), "v.y1": (0.0, 0.5, 0.2),
         "v.x2": (0.0, -0.5, 0.3), "v.y2": (0.0, -0.5, 0.2)},
    ),
    (
        "LPV2 rho fixed",
        "ClusterLpv_LPV2_any_heading",
        "controllers/lpv2-any-heading.controller.json",
        {"c.xc": (0.0, 0.5, 0.2), "c_ref.xc": (0.5, 0.5, 0.1)},
    ),
]


def zig_env() -> dict:
    env = dict(os.environ)
    env.setdefault("CLUSTER_LPV_ZIG", f"{sys.executable} -m ziglang")
    return env


def prepare(tool: Path, dist: Path, work: Path, fmu_name: str, artifact: str | None) -> tuple[Path, Path, object]:
    """The Rust FMU extracted, and a copy with the C library in its place."""
    rust, c = work / f"{fmu_name}-rust", work / f"{fmu_name}-c"
    if c.is_dir():  # a second row of the same FMU (other moving inputs)
        return rust, c, read_model_description(str(rust))
    with zipfile.ZipFile(dist / f"{fmu_name}.fmu") as z:
        z.extractall(rust)
    shutil.copytree(rust, c)
    md = read_model_description(str(rust))
    lib = c / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    cmd = [str(tool), "c-build", "--target", "x86_64-linux", "--out", str(lib)]
    if artifact:
        cmd += ["--controller", str(REPO / artifact)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=zig_env(), cwd=REPO)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{r.stderr}")
    return rust, c, md


def time_step(timer: Path, folder: Path, md, moving: dict, steps: int) -> float:
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    args = [str(timer), str(folder), md.coSimulation.modelIdentifier, md.guid, "0.001", str(steps)]
    args += [f"set={vr[n]}:{o}:{a}:{f}" for n, (o, a, f) in moving.items()]
    args.append("get=" + ",".join(map(str, outputs)))
    r = subprocess.run(args, capture_output=True, text=True)
    m = re.search(r"([0-9.]+) ns/step", r.stdout)
    if r.returncode != 0 or not m:
        sys.exit(f"{' '.join(args)} failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    return float(m.group(1))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dostep", type=Path, default=Path(os.environ.get("CLUSTER_LPV_DOSTEP", REPO.parent / "shared/tools/dostep_cost.c")), help="dostep_cost.c, the C step timer")
    ap.add_argument("--dist", type=Path, default=REPO / "dist")
    ap.add_argument("--tool", type=Path, default=REPO / "target/release/cluster-lpv")
    ap.add_argument("--steps", type=int, default=200_000)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    if not a.dostep.is_file():
        sys.exit(f"--dostep {a.dostep}: no such file (the C step timer, dostep_cost.c)")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        timer = work / "dostep_cost"
        subprocess.run(["gcc", "-O2", "-o", str(timer), str(a.dostep), "-ldl", "-lm"], check=True)
        rows = []
        for label, fmu, artifact, moving in MODELS:
            rust, c, md = prepare(a.tool, a.dist, work, fmu, artifact)
            t_rust, t_c = [], []
            for _ in range(a.rounds):
                t_rust.append(time_step(timer, rust, md, moving, a.steps))
                t_c.append(time_step(timer, c, md, moving, a.steps))
            r, cc = statistics.median(t_rust), statistics.median(t_c)
            rows.append((label, r, cc, cc / r))
    print(f"{'model':<16} {'Rust ns/step':>13} {'C ns/step':>10} {'C / Rust':>9}")
    for label, r, cc, q in rows:
        print(f"{label:<16} {r:>13.1f} {cc:>10.1f} {q:>9.2f}")


if __name__ == "__main__":
    main()
