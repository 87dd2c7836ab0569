"""Issue 24: the PI controller compiled from its C99 sources for aarch64 Linux (zig, glibc 2.17) runs
under qemu-user and computes what the x86-64 Linux builds compute, over the paper scenario's first 12 s (the first
heading pulse and the step of d at 10 s) without and with the rovers' limits (the allocation, acceleration limit and back-calculation acting):

- driven with exactly the plant outputs of the x86-64 closed loop (the loop master's replay mode),
  every controller output at every point is within a relative difference of 1e-12 of the x86-64
  C controller's;
- in its own closed loop with the aarch64 C plant, both under qemu, the outputs stay within 1e-11
  of each output's largest magnitude of the x86-64 loop. The loops are bit-identical until the
  plant's hypot/atan2 (glibc's aarch64 and x86-64 libm) first differ in the last bit; the loop
  carries that on, and near-zero outputs (v_cmd_cluster.phi1, a sum that cancels) and the
  allocation's scale factors (a quotient of nearly cancelling room) magnify it relatively, so the
  pointwise relative figure is printed, not bounded;
- the x86-64 C loop equals the Rust loop (both libraries from the FMUs) to 1e-12 relative.

The same tiny C master (tests/c/loop_master.c) is cross-compiled for both platforms; its value
references come from the model descriptions. qemu-aarch64 and the aarch64 C library (Debian:
qemu-user, libc6-arm64-cross) are needed: the test fails, naming them, when they are missing."""

from __future__ import annotations

import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

import c_controller as cc
import c_plant

TARGET = 1e-12
LOOP_TARGET = 1e-11
STEPS = 12000  # past the first pulse and the d step at 10 s (qemu is slow)
SYSROOT = Path("/usr/aarch64-linux-gnu")
K0 = len(cc.PLANT_OUTPUTS)  # the controller's columns start here


@pytest.fixture(scope="module")
def builds(tmp_path_factory, tool, plant, controller_fmus):
    qemu = shutil.which("qemu-aarch64")
    if qemu is None or not (SYSROOT / "lib" / "ld-linux-aarch64.so.1").exists():
        pytest.fail("qemu-aarch64 and the aarch64 C library are needed: apt-get install qemu-user libc6-arm64-cross")
    tmp = tmp_path_factory.mktemp("loop_aarch64")
    pi = controller_fmus["PI"]
    headers = cc.c_sources(tool, tmp / "sources")
    vrs = cc.write_loop_vrs(plant, pi, tmp / "vrs")
    rust = cc.unzip(pi, tmp / "rust_pi")
    with zipfile.ZipFile(plant) as z:
        (tmp / "rust_plant.so").write_bytes(z.read("binaries/linux64/TwoRoverPlant.so"))
    return {
        "qemu": [qemu, "-L", str(SYSROOT)],
        "x86": (c_plant.c_build(tool, "x86_64-linux", tmp / "plant_x86.so"),
                cc.c_build(tool, "x86_64-linux", tmp / "pi_x86.so")),
        "arm": (c_plant.c_build(tool, "aarch64-linux", tmp / "plant_arm.so"),
                cc.c_build(tool, "aarch64-linux", tmp / "pi_arm.so")),
        "rust": (tmp / "rust_plant.so", rust / "binaries" / "linux64" / "ClusterLpv_PI.so"),
        "resources": ("file:///unused", (rust / "resources").as_uri()),
        "x86_master": cc.build_loop_master(headers, "x86_64-linux-gnu.2.17", tmp / "loop_x86"),
        "arm_master": cc.build_loop_master(headers, "aarch64-linux-gnu.2.17", tmp / "loop_arm"),
        "vrs": vrs,
    }


def worst(r: np.ndarray, offset: int = 0) -> tuple[float, str]:
    k = int(r.argmax())
    return float(r[k]), cc.LOOP_COLUMNS[offset + k]


@pytest.mark.parametrize("case", ["paper", "limits"])
def test_aarch64_c_controller_agrees_with_x86(case, builds):
    b = builds
    flags = "limits" if case == "limits" else "-"
    x86_text = cc.run_loop_text([str(b["x86_master"]), str(b["vrs"]), *map(str, b["x86"]), str(STEPS), flags])
    x86 = cc.parse_table(x86_text)
    rust = cc.run_loop([str(b["x86_master"]), str(b["vrs"]), *map(str, b["rust"]), str(STEPS), flags, *b["resources"]])
    replay = cc.run_loop([*b["qemu"], str(b["arm_master"]), str(b["vrs"]), "-", str(b["arm"][1]), str(STEPS), flags], table_in=x86_text)
    arm = cc.run_loop([*b["qemu"], str(b["arm_master"]), str(b["vrs"]), *map(str, b["arm"]), str(STEPS), flags])
    assert x86.shape == arm.shape == rust.shape == replay.shape == (STEPS + 1, len(cc.LOOP_COLUMNS))
    assert np.array_equal(replay[:, :K0], x86[:, :K0]), "the replay fed the x86-64 loop's plant outputs"
    open_loop = worst(cc.relative_difference(x86[:, K0:], replay[:, K0:]), K0)
    c_vs_rust = worst(cc.relative_difference(rust, x86))
    d = np.abs(x86 - arm).max(axis=0)
    scale = np.maximum(np.abs(x86).max(axis=0), np.abs(arm).max(axis=0))
    loop_scaled = worst(np.where(scale > 0, d / np.where(scale > 0, scale, 1.0), 0.0))
    loop_pointwise = worst(cc.relative_difference(x86, arm))
    first = int(np.argmax((x86 != arm).any(axis=1))) if (x86 != arm).any() else None
    print(json.dumps({"case": case, "points": STEPS + 1,
                      "aarch64_controller_vs_x86_same_inputs": open_loop,
                      "x86_c_loop_vs_x86_rust_loop": c_vs_rust,
                      "aarch64_loop_vs_x86_loop_relative_to_scale": loop_scaled,
                      "aarch64_loop_vs_x86_loop_pointwise_relative": loop_pointwise,
                      "max_absolute_difference": float(d.max()),
                      "first_differing_time_s": None if first is None else first * 1e-3}))
    assert open_loop[0] <= TARGET, f"{case}: same inputs: {open_loop[1]} differs by {open_loop[0]:.3e}"
    assert c_vs_rust[0] <= TARGET, f"{case}: x86-64 C vs Rust: {c_vs_rust[1]} differs by {c_vs_rust[0]:.3e}"
    assert loop_scaled[0] <= LOOP_TARGET, f"{case}: closed loop: {loop_scaled[1]} differs by {loop_scaled[0]:.3e} of its scale"
