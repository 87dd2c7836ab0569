"""The PI controller compiled from its C99 sources (issue 24), for the tests that hold it against the
Rust controller FMU: the exporter's sources and builds (`cluster-lpv c-sources|c-build
--controller`), a copy of the Rust FMU with its binary replaced, and the closed-loop C master
(tests/c/loop_master.c) whose value references and connections come from the model descriptions
(fmpy's parser), not from the exporter's generated tables."""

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


def artifact(name: str) -> Path:
    """The committed artifact of a preset named as in the FMUs (`PI`, `LPV2_any_heading`)."""
    return REPO / "controllers" / f"{name.lower().replace('_', '-')}.controller.json"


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


def builds_per_controller(tool: Path, folder: Path, targets: list[str]):
    """A function: a controller's name (`PI`, `LPV2_any_heading`) -> its C builds (`c_build`) for
    each of `targets` into `folder`, built on the first call and kept."""
    made = {}

    def get(name: str) -> tuple[Path, ...]:
        if name not in made:
            ext = {"x86_64-windows": "dll"}
            for t in targets:
                (folder / t).mkdir(parents=True, exist_ok=True)
            made[name] = tuple(c_build(tool, t, folder / t / f"ClusterLpv_{name}.{ext.get(t, 'so')}", artifact(name))
                               for t in targets)
        return made[name]

    return get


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


def _real_outputs(md) -> list:
    return [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def loop_columns(plant_fmu: Path, controller_fmu: Path) -> list[str]:
    """The columns of the loop master's table after the time: the plant's Real outputs, then
    the controller's (model-description order; the PI's are LOOP_COLUMNS)."""
    p, k = (read_model_description(str(f)) for f in (plant_fmu, controller_fmu))
    return [v.name for v in _real_outputs(p) + _real_outputs(k)]


def worst(r: np.ndarray, columns: list[str], offset: int = 0) -> tuple[float, str]:
    """The largest figure of `r` (one per column from `offset` on) and its column's name."""
    k = int(r.argmax())
    return float(r[k]), columns[offset + k]


def compare_loops(a: np.ndarray, b: np.ndarray, columns: list[str]) -> dict:
    """Two loop tables: the largest difference of an output relative to the largest magnitude it
    reaches in either (`relative_to_scale`, with its column), the pointwise relative one, the
    largest absolute difference and the first time (s) at which they differ (None: never)."""
    d = np.abs(a - b).max(axis=0)
    scale = np.maximum(np.abs(a).max(axis=0), np.abs(b).max(axis=0))
    differ = (a != b).any(axis=1)
    return {"relative_to_scale": worst(np.where(scale > 0, d / np.where(scale > 0, scale, 1.0), 0.0), columns),
            "pointwise_relative": worst(relative_difference(a, b), columns),
            "max_absolute_difference": float(d.max()),
            "first_differing_time_s": float(np.argmax(differ)) * 1e-3 if differ.any() else None,
            "bit_identical_outputs": int((d == 0).sum())}


def write_loop_vrs(plant_fmu: Path, controller_fmu: Path, folder: Path) -> Path:
    """The connection file of tests/c/loop_master.c (its first argument), from the two model
    descriptions: the GUIDs, the Real outputs of each, the controller's references c_ref.*,
    every controller input that is a plant output (by name: the PI's c.*, an any-heading LPV
    law's c.* and v.*) and the plant's inputs from the controller's outputs of the same name,
    and the limit parameters of both."""
    p = read_model_description(str(plant_fmu))
    k = read_model_description(str(controller_fmu))
    pv = {v.name: v.valueReference for v in p.modelVariables}
    kv = {v.name: v.valueReference for v in k.modelVariables}
    py = [v.name for v in _real_outputs(p)]
    ky = [v.name for v in _real_outputs(k)]
    measured = [(v.valueReference, py.index(v.name)) for v in k.modelVariables
                if v.causality == "input" and not v.name.startswith("c_ref.") and v.name in py]
    commands = [(v.valueReference, ky.index(v.name)) for v in p.modelVariables if v.causality == "input"]
    unconnected = [v.name for v in k.modelVariables if v.causality == "input"
                   and not v.name.startswith("c_ref.") and v.name not in py]
    assert not unconnected, f"{controller_fmu.name}: inputs {unconnected} are no plant output"
    assert all(n.startswith("v_cmd.") for n in (ky[i] for _, i in commands)) and len(commands) == 6

    def line(key, items):
        return f"{key} {len(items)} " + " ".join(str(x) for item in items for x in (item if isinstance(item, tuple) else (item,)))

    text = "\n".join([
        f"plant_guid {p.guid}",
        f"controller_guid {k.guid}",
        line("plant_outputs", [pv[n] for n in py]),
        line("controller_outputs", [kv[n] for n in ky]),
        line("reference", [kv[f"c_ref.{n}"] for n in CLUSTER]),
        line("measured", measured),
        line("commands", commands),
        line("plant_limits", [pv[n] for n in LIMITS]),
        line("controller_limits", [kv[n] for n in LIMITS]),
        "",
    ])
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / "loop.vrs"
    out.write_text(text)
    return out


def zig_cc(args: list[str], cwd: Path) -> None:
    zig = _env().get("CLUSTER_LPV_ZIG", f"{sys.executable} -m ziglang").split()
    r = subprocess.run([*zig, "cc", *args], capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        raise AssertionError(f"zig cc {' '.join(args)} failed:\n{r.stderr}")


def build_loop_master(headers: Path, zig_target: str | None, out: Path, extra: list[str] = ()) -> Path:
    """tests/c/loop_master.c for `zig_target` (None: the host's gcc), with the FMI 2.0 headers
    in `headers` (the connections are read when it runs: write_loop_vrs)."""
    if zig_target is None:
        cc = shutil.which("gcc") or shutil.which("cc")
        if cc is None:
            raise AssertionError("a host C compiler (gcc) is needed")
        cmd = [cc, *C_FLAGS, *extra, "-I", str(headers), str(LOOP_MASTER), "-o", str(out), "-ldl"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise AssertionError(f"{' '.join(cmd)} failed:\n{r.stderr}")
        return out
    libs = [] if "windows" in zig_target else ["-ldl"]
    # stripped (-s) as the exporter's libraries are: zig then reuses the target's C runtime it
    # built for them (it keys the runtime by the strip flag; MinGW's costs minutes on one core)
    zig_cc(["-target", zig_target, *C_FLAGS, *extra, "-s", "-I", str(headers), str(LOOP_MASTER), "-o", str(out), *libs],
           cwd=out.parent)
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
    """Runs the loop master; its table as an array (rows: points 0..N; columns: loop_columns, the
    PI's LOOP_COLUMNS).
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
