"""The plant compiled from its C99 sources (issue 24), for the tests that hold it against the Rust
plant FMU: building it with the exporter (`cluster-lpv c-build`, zig), putting it into a copy of
the Rust FMU, and stepping several plants in lockstep with the same inputs."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

ROBOT = ("x1", "y1", "theta1", "x2", "y2", "theta2")
CLUSTER = ("xc", "yc", "theta_c", "d", "phi1", "phi2")
INPUTS = [f"v_cmd.{n}" for n in ROBOT]
OUTPUTS = [f"r.{n}" for n in ROBOT] + [f"v.{n}" for n in ROBOT] + [f"c.{n}" for n in CLUSTER]

# Every realism option on at once: a loop tuned for another body, friction, speed and
# acceleration limits (the closed-form switching time), noise and a delay of five steps.
REALISM = {
    "inner_loop_nominal": True,
    "m1_nom": 1.25,
    "I2_nom": 0.08,
    "b": 0.3,
    "b_nom": 0.2,
    "b_theta": 0.05,
    "v_max_translation": 0.8,
    "v_max_rotation": 1.0,
    "a_max_translation": 2.0,
    "a_max_rotation": 3.0,
    "noise_position": 0.01,
    "noise_heading": 0.005,
    "noise_seed": 7,
    "delay_steps": 5,
}


def c_build(tool: Path, target: str, out: Path) -> Path:
    """The plant's C sources compiled by the exporter for `target` into `out`."""
    env = dict(os.environ)
    if "CLUSTER_LPV_ZIG" not in env and importlib.util.find_spec("ziglang") is not None:
        env["CLUSTER_LPV_ZIG"] = f"{sys.executable} -m ziglang"  # the ziglang package of this Python
    r = subprocess.run([str(tool), "c-build", "--target", target, "--out", str(out)], capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise AssertionError(f"cluster-lpv c-build --target {target} failed:\n{r.stderr}")
    return out


def with_binary(fmu: Path, library: Path, dest: Path) -> Path:
    """The FMU `fmu` extracted into `dest` with its binaries/linux64 library replaced by `library`."""
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
    md = read_model_description(str(dest))
    so = dest / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    so.write_bytes(library.read_bytes())
    return dest


def extract(fmu: Path, dest: Path) -> Path:
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
    return dest


class Plant:
    """One plant instance (an extracted FMU folder) through fmpy's FMU2Slave."""

    def __init__(self, folder: Path, name: str, parameters: dict):
        md = read_model_description(str(folder))
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=str(folder),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, x in parameters.items():
            v = self.vars.get(k)
            if v is None:
                continue
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(x)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(x)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(x)])
            else:
                raise AssertionError(f"parameter {k}: type {v.type} not handled here")
        self.fmu.exitInitializationMode()
        self.u = [self.vars[n].valueReference for n in INPUTS]
        self.y = [self.vars[n].valueReference for n in OUTPUTS]

    def outputs(self) -> list[float]:
        return self.fmu.getReal(self.y)

    def step(self, t: float, h: float, u) -> None:
        self.fmu.setReal(self.u, [float(x) for x in u])
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        try:
            self.fmu.terminate()
        except Exception:  # an instance a test put into the Error state: terminate is refused
            pass
        self.fmu.freeInstance()


def lockstep(folders: list[Path], parameters: dict, inputs: np.ndarray, h: float) -> list[np.ndarray]:
    """Each plant's outputs (rows: the points 0..N, columns: OUTPUTS) under the same N input rows."""
    plants = [Plant(f, f"plant{i}", parameters) for i, f in enumerate(folders)]
    n = len(inputs)
    out = [np.empty((n + 1, len(OUTPUTS))) for _ in plants]
    try:
        for k in range(n + 1):
            for p, o in zip(plants, out):
                o[k] = p.outputs()
            if k < n:
                for p in plants:
                    p.step(k * h, h, inputs[k])
    finally:
        for p in plants:
            p.close()
    return out


def relative_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b| / max(|a|, |b|) per column (0 where both are 0): the largest over the run."""
    d = np.abs(a - b)
    s = np.maximum(np.abs(a), np.abs(b))
    rel = np.where(s > 0, d / np.where(s > 0, s, 1.0), 0.0)
    return rel.max(axis=0)


def recorded_inputs(controller: Path, plant: Path, scenario) -> np.ndarray:
    """The controller's commands v_cmd.* at each communication point of the closed loop with the
    Rust plant (the inputs both plants are then driven with)."""
    from cluster_lpv_harness import run

    trace = run([controller, plant], scenario).trace
    return np.column_stack([trace[n] for n in INPUTS])[:-1]


# --- the tiny C master (tests/c/plant_master.c) on other platforms -----------------------------

MASTER = Path(__file__).resolve().parents[2] / "tests" / "c" / "plant_master.c"
C_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-ffp-contract=off", "-O2"]


def zig_cc(args: list[str], cwd: Path) -> None:
    """`zig cc` of the ziglang package of this Python (or $CLUSTER_LPV_ZIG)."""
    zig = os.environ.get("CLUSTER_LPV_ZIG", f"{sys.executable} -m ziglang").split()
    r = subprocess.run([*zig, "cc", *args], capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        raise AssertionError(f"zig cc {' '.join(args)} failed:\n{r.stderr}")


def c_sources(tool: Path, out: Path) -> Path:
    """The plant's C sources and the FMI 2.0 headers, as the exporter writes them."""
    r = subprocess.run([str(tool), "c-sources", "--out", str(out)], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"cluster-lpv c-sources failed:\n{r.stderr}")
    return out


def build_master(sources: Path, zig_target: str, out: Path) -> Path:
    """tests/c/plant_master.c for `zig_target`, against the generated clpv_model.h in `sources`."""
    libs = [] if "windows" in zig_target else ["-ldl"]
    # stripped (-s) as the exporter's libraries are, so that zig reuses their target's C runtime
    zig_cc(["-target", zig_target, *C_FLAGS, "-s", "-I", str(sources), str(MASTER), "-o", str(out), *libs], cwd=out.parent)
    return out


def run_master(command: list[str], cwd: Path | None = None, env: dict | None = None) -> np.ndarray:
    """Runs the master and parses its table (rows: points 0..N; columns: OUTPUTS, exact)."""
    r = subprocess.run(command, capture_output=True, text=True, cwd=cwd, env=env, timeout=900)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(command)} failed ({r.returncode}):\n{r.stderr[-4000:]}")
    lines = [l for l in r.stdout.splitlines() if l.strip()]
    header = lines[0].split()
    if header[1:] != OUTPUTS:
        raise AssertionError(f"the master's columns {header[1:]} are not {OUTPUTS}")
    rows = [[float.fromhex(x) for x in l.split()[1:]] for l in lines[1:]]
    return np.array(rows)


def host_cc(sources: Path, args: list[str], out: Path, shared: bool) -> Path:
    """The host's C compiler (gcc, else cc) on the plant's sources (shared) or the master."""
    import shutil as _sh

    cc = _sh.which("gcc") or _sh.which("cc")
    if cc is None:
        raise AssertionError("a host C compiler (gcc) is needed")
    if shared:
        files = [str(sources / f) for f in ("clpv_fmi2.c", "plant.c", "clpv_model.c")]
        cmd = [cc, *C_FLAGS, *args, "-fPIC", "-shared", "-I", str(sources), *files, "-o", str(out), "-lm"]
    else:
        cmd = [cc, *C_FLAGS, *args, "-I", str(sources), str(MASTER), "-o", str(out), "-ldl"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed:\n{r.stderr}")
    return out
