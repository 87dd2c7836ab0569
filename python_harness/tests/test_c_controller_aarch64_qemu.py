"""Issue 24: the PI and the any-heading LPV controller (ClusterLpv_LPV2_any_heading) compiled from
their C99 sources for aarch64 Linux (zig, glibc 2.17) run under qemu-user and compute what the
x86-64 Linux builds compute. The PI over the paper scenario's first 12 s (the first heading pulse
and the step of d at 10 s) without and with the rovers' limits (the allocation, acceleration limit
and back-calculation acting); the LPV law over the first 3 s without limits (its C build has
none): the heading pulse at 1 s, so that K(rho) is re-scheduled on the measured d and heading
rate and the sampled law's exponential and Pade step run (qemu is slow, the LPV step costly):

- driven with exactly the plant outputs of the x86-64 closed loop (the loop master's replay mode),
  every controller output at every point is within a relative difference of 1e-12 of the x86-64
  C controller's;
- in its own closed loop with the aarch64 C plant, both under qemu, the outputs stay within 1e-11
  of each output's largest magnitude of the x86-64 loop. The loops are bit-identical until the
  plant's hypot/atan2 (glibc's aarch64 and x86-64 libm) first differ in the last bit; the loop
  carries that on, and near-zero outputs (v_cmd_cluster.phi1, a sum that cancels) and the
  allocation's scale factors (a quotient of nearly cancelling room) magnify it relatively, so the
  pointwise relative figure is printed, not bounded;
- for the PI, the x86-64 C loop equals the Rust loop (both libraries from the FMUs) to 1e-12
  relative (the LPV C build against the Rust FMU: test_c_lpv_controller_agrees.py).

The same tiny C master (tests/c/loop_master.c) is cross-compiled for both platforms; its value
references and connections come from the model descriptions. qemu-aarch64 and the aarch64 C
library (Debian: qemu-user, libc6-arm64-cross) are needed: the test fails, naming them, when they
are missing."""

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
# (controller, master flags, steps): the PI past the first pulse and the d step at 10 s, the
# LPV law past the first pulse's start (qemu is slow)
CASES = {"paper": ("PI", "-", 12000), "limits": ("PI", "limits", 12000), "lpv2-any-heading": ("LPV2_any_heading", "-", 3000)}
SYSROOT = Path("/usr/aarch64-linux-gnu")
K0 = len(cc.PLANT_OUTPUTS)  # the controller's columns start here


@pytest.fixture(scope="module")
def builds(tmp_path_factory, tool, plant):
    qemu = shutil.which("qemu-aarch64")
    if qemu is None or not (SYSROOT / "lib" / "ld-linux-aarch64.so.1").exists():
        pytest.fail("qemu-aarch64 and the aarch64 C library are needed: apt-get install qemu-user libc6-arm64-cross")
    tmp = tmp_path_factory.mktemp("loop_aarch64")
    headers = cc.c_sources(tool, tmp / "sources")
    with zipfile.ZipFile(plant) as z:
        (tmp / "rust_plant.so").write_bytes(z.read("binaries/linux64/TwoRoverPlant.so"))
    return {
        "qemu": [qemu, "-L", str(SYSROOT)],
        "x86_plant": c_plant.c_build(tool, "x86_64-linux", tmp / "plant_x86.so"),
        "arm_plant": c_plant.c_build(tool, "aarch64-linux", tmp / "plant_arm.so"),
        "rust_plant": tmp / "rust_plant.so",
        "x86_master": cc.build_loop_master(headers, "x86_64-linux-gnu.2.17", tmp / "loop_x86"),
        "arm_master": cc.build_loop_master(headers, "aarch64-linux-gnu.2.17", tmp / "loop_arm"),
        "tmp": tmp,
    }


@pytest.fixture(scope="module")
def controllers(tool, builds):
    """Each controller's x86-64 and aarch64 libraries, built once."""
    return cc.builds_per_controller(tool, builds["tmp"], ["x86_64-linux", "aarch64-linux"])


@pytest.mark.parametrize("case", list(CASES))
def test_aarch64_c_controller_agrees_with_x86(case, builds, controllers, plant, controller_fmus, tmp_path):
    b = builds
    name, flags, steps = CASES[case]
    vrs = str(cc.write_loop_vrs(plant, controller_fmus[name], tmp_path))
    columns = cc.loop_columns(plant, controller_fmus[name])
    x86_k, arm_k = controllers(name)
    x86_text = cc.run_loop_text([str(b["x86_master"]), vrs, str(b["x86_plant"]), str(x86_k), str(steps), flags])
    x86 = cc.parse_table(x86_text)
    replay = cc.run_loop([*b["qemu"], str(b["arm_master"]), vrs, "-", str(arm_k), str(steps), flags], table_in=x86_text)
    arm = cc.run_loop([*b["qemu"], str(b["arm_master"]), vrs, str(b["arm_plant"]), str(arm_k), str(steps), flags])
    assert x86.shape == arm.shape == replay.shape == (steps + 1, len(columns))
    assert np.array_equal(replay[:, :K0], x86[:, :K0]), "the replay fed the x86-64 loop's plant outputs"
    report = {"case": case, "controller": name, "points": steps + 1}
    if name == "PI":
        rust = cc.unzip(controller_fmus[name], tmp_path / "rust")
        rust_loop = cc.run_loop([str(b["x86_master"]), vrs, str(b["rust_plant"]),
                                 str(rust / "binaries" / "linux64" / f"ClusterLpv_{name}.so"), str(steps), flags,
                                 "file:///unused", (rust / "resources").as_uri()])
        c_vs_rust = cc.worst(cc.relative_difference(rust_loop, x86), columns)
        report["x86_c_loop_vs_x86_rust_loop"] = c_vs_rust
        assert c_vs_rust[0] <= TARGET, f"{case}: x86-64 C vs Rust: {c_vs_rust[1]} differs by {c_vs_rust[0]:.3e}"
    else:
        # the run exercises what it claims: the heading rate is scheduled
        assert np.abs(x86[:, columns.index("rho_omega")]).max() > 0.1
    open_loop = cc.worst(cc.relative_difference(x86[:, K0:], replay[:, K0:]), columns, K0)
    loop = cc.compare_loops(x86, arm, columns)
    report |= {"aarch64_controller_vs_x86_same_inputs": open_loop, "aarch64_loop_vs_x86_loop": loop}
    print(json.dumps(report))
    assert open_loop[0] <= TARGET, f"{case}: same inputs: {open_loop[1]} differs by {open_loop[0]:.3e}"
    scaled = loop["relative_to_scale"]
    assert scaled[0] <= LOOP_TARGET, f"{case}: closed loop: {scaled[1]} differs by {scaled[0]:.3e} of its scale"
