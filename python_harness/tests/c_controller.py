"""The PI controller compiled from its C99 sources (issue 24), for the tests that hold it against the
Rust controller FMU: the exporter's sources and builds (`cluster-lpv c-sources|c-build
--controller`), a copy of the Rust FMU with its binary replaced, and the closed-loop C master
(tests/c/loop_master.c) whose value references come from the model descriptions (fmpy's parser),
not from the exporter's generated tables."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
from fmpy import read_model_description

REPO = Path(__file__).resolve().parents[2]
PI_ARTIFACT = REPO / "controllers" / "pi.controller.json"
LOOP_MASTER = REPO / "tests" / "c" / "loop_master.c"
C_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-ffp-contract=off", "-O2"]

ROBOT = ("x1", "y1", "theta1", "x2", "y2", "theta2")
CLUSTER = ("xc", "yc", "theta_c", "d", "phi1", "phi2")
PLANT_OUTPUTS = [f"r.{n}" for n in ROBOT] + [f"v.{n}" for n in ROBOT] + [f"c.{n}" for n in CLUSTER]
CONTROLLER_OUTPUTS = (
    [f"v_cmd.{n}" for n in ROBOT]
    + [f"v_cmd_cluster.{n}" for n in CLUSTER]
    + [f"e.{n}" for n in CLUSTER]
    + ["rho_d", "rho_theta_c", "command_scale_shape", "command_scale_pose"]
)
LOOP_COLUMNS = PLANT_OUTPUTS + CONTROLLER_OUTPUTS
LIMITS = ("v_max_translation", "v_max_rotation", "a_max_translation", "a_max_rotation")
# the rovers' limits of the "limits" case (loop_master.c uses the same numbers)
LIMIT_VALUES = {"v_max_translation": 0.8, "v_max_rotation": 1.0, "a_max_translation": 2.0, "a_max_rotation": 3.0}


def _env() -> dict:
    env = dict(os.environ)
    if "CLUSTER_LPV_ZIG" not in env and importlib.util.find_spec("ziglang") is not None:
        env["CLUSTER_LPV_ZIG"] = f"{sys.executable} -m ziglang"
    return env


def c_build(tool: Path, target: str, out: Path, artifact: Path = PI_ARTIFACT) -> Path:
    """The controller's C sources compiled by the exporter (zig) for `target` into `out`."""
    r = subprocess.run([str(tool), "c-build", "--controller", str(artifact), "--target", target, "--out", str(out)],
                       capture_output=True, text=True, env=_env())
    if r.returncode != 0:
        raise AssertionError(f"cluster-lpv c-build --controller {artifact} --target {target} failed:\n{r.stderr}")
    return out


def c_sources(tool: Path, out: Path, artifact: Path | None = PI_ARTIFACT) -> Path:
    """The C sources and FMI 2.0 headers of the controller (or, with artifact None, the plant)."""
    cmd = [str(tool), "c-sources", "--out", str(out)]
    if artifact is not None:
        cmd += ["--controller", str(artifact)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed:\n{r.stderr}")
    return out


def with_binary(fmu: Path, library: Path, dest: Path) -> Path:
    """A copy of the FMU `fmu` at `dest` (a .fmu file) with binaries/linux64 replaced by `library`."""
    md = read_model_description(str(fmu))
    so = f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    with zipfile.ZipFile(fmu) as zin, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = library.read_bytes() if item.filename == so else zin.read(item.filename)
            zout.writestr(item, data)
    return dest


def relative_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b| / max(|a|, |b|) per column (0 where both are 0): the largest over the run."""
    d = np.abs(a - b)
    s = np.maximum(np.abs(a), np.abs(b))
    rel = np.where(s > 0, d / np.where(s > 0, s, 1.0), 0.0)
    return rel.max(axis=0)


def write_loop_vrs(plant_fmu: Path, controller_fmu: Path, folder: Path) -> Path:
    """loop_vrs.h for tests/c/loop_master.c, from the two model descriptions."""
    p = read_model_description(str(plant_fmu))
    k = read_model_description(str(controller_fmu))
    pv = {v.name: v.valueReference for v in p.modelVariables}
    kv = {v.name: v.valueReference for v in k.modelVariables}
    c_index = PLANT_OUTPUTS.index("c.xc")
    assert PLANT_OUTPUTS[c_index:c_index + 6] == [f"c.{n}" for n in CLUSTER]

    def vrs(table, names):
        return ", ".join(f"{table[n]}u" for n in names)

    text = "\n".join([
        "/* written by python_harness/tests/c_controller.py from the model descriptions */",
        f'#define P_GUID "{p.guid}"',
        f'#define K_GUID "{k.guid}"',
        f"#define P_OUTPUTS {vrs(pv, PLANT_OUTPUTS)}",
        f"#define P_INPUTS {vrs(pv, [f'v_cmd.{n}' for n in ROBOT])}",
        f"#define P_C_OFFSET {c_index}",
        f"#define P_LIMITS {vrs(pv, LIMITS)}",
        f"#define K_CREF {vrs(kv, [f'c_ref.{n}' for n in CLUSTER])}",
        f"#define K_C {vrs(kv, [f'c.{n}' for n in CLUSTER])}",
        f"#define K_OUTPUTS {vrs(kv, CONTROLLER_OUTPUTS)}",
        f"#define K_VCMD {vrs(kv, [f'v_cmd.{n}' for n in ROBOT])}",
        f"#define K_LIMITS {vrs(kv, LIMITS)}",
        "",
    ])
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "loop_vrs.h").write_text(text)
    return folder


def zig_cc(args: list[str], cwd: Path) -> None:
    zig = _env().get("CLUSTER_LPV_ZIG", f"{sys.executable} -m ziglang").split()
    r = subprocess.run([*zig, "cc", *args], capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        raise AssertionError(f"zig cc {' '.join(args)} failed:\n{r.stderr}")


def build_loop_master(headers: Path, vrs: Path, zig_target: str | None, out: Path, extra: list[str] = ()) -> Path:
    """tests/c/loop_master.c for `zig_target` (None: the host's gcc), with the FMI 2.0 headers
    in `headers` and loop_vrs.h in `vrs`."""
    if zig_target is None:
        cc = shutil.which("gcc") or shutil.which("cc")
        if cc is None:
            raise AssertionError("a host C compiler (gcc) is needed")
        cmd = [cc, *C_FLAGS, *extra, "-I", str(headers), "-I", str(vrs), str(LOOP_MASTER), "-o", str(out), "-ldl"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise AssertionError(f"{' '.join(cmd)} failed:\n{r.stderr}")
        return out
    libs = [] if "windows" in zig_target else ["-ldl"]
    # stripped (-s) as the exporter's libraries are: zig then reuses the target's C runtime it
    # built for them (it keys the runtime by the strip flag; MinGW's costs minutes on one core)
    zig_cc(["-target", zig_target, *C_FLAGS, *extra, "-s", "-I", str(headers), "-I", str(vrs), str(LOOP_MASTER),
            "-o", str(out), *libs], cwd=out.parent)
    return out


def host_library(sources: Path, numerics: str, out: Path, extra: list[str] = ()) -> Path:
    """The host's gcc on a model's sources (runtime, `numerics`, generated tables) into a shared library."""
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        raise AssertionError("a host C compiler (gcc) is needed")
    files = [str(sources / f) for f in ("clpv_fmi2.c", numerics, "clpv_model.c")]
    cmd = [cc, *C_FLAGS, *extra, "-fPIC", "-shared", "-I", str(sources), *files, "-o", str(out), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed:\n{r.stderr}")
    return out


def run_loop(command: list[str], cwd: Path | None = None, env: dict | None = None, table_in: str | None = None) -> np.ndarray:
    """Runs the loop master; its table as an array (rows: points 0..N; columns: LOOP_COLUMNS).
    `table_in` is given to a replay run (PLANT_LIB "-") on stdin; the array's `text` attribute
    is not kept: use run_loop_text for the table itself."""
    return parse_table(run_loop_text(command, cwd, env, table_in))


def run_loop_text(command: list[str], cwd: Path | None = None, env: dict | None = None, table_in: str | None = None) -> str:
    r = subprocess.run(command, capture_output=True, text=True, cwd=cwd, env=env, timeout=900, input=table_in)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(command)} failed ({r.returncode}):\n{r.stderr[-4000:]}")
    return r.stdout


def parse_table(text: str) -> np.ndarray:
    lines = [l for l in text.splitlines() if l.strip()]
    rows = [[float.fromhex(x) for x in l.split()[1:]] for l in lines[1:]]
    a = np.array(rows)
    if a.shape[1] != len(LOOP_COLUMNS):
        raise AssertionError(f"the loop master printed {a.shape[1]} columns, not {len(LOOP_COLUMNS)}")
    return a


def unzip(fmu: Path, dest: Path) -> Path:
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
    return dest
