"""Issue 24: the PI and the any-heading LPV controller (ClusterLpv_LPV2_any_heading) compiled from
their C99 sources for x86-64 Windows (zig, x86_64-windows-gnu) are DLLs exporting every FMI 2.0
function and nothing else, and under wine they compute what the Linux builds compute: the closed
loop of the Windows plant and controller DLLs, driven by the tiny C master (tests/c/loop_master.c,
its connections read from the model descriptions) cross-compiled for Windows, stays within 1e-11
of each output's largest magnitude of the Linux loop (mingw's atan2 and hypot in the plant differ
from glibc's in the last bit and the loop carries that on: the pointwise relative figure is
printed, not bounded).

- PI: the paper scenario's first 5 s (the first heading pulse) with the rovers' limits (the
  allocation, acceleration limit and back-calculation acting);
- LPV2_any_heading: the first 1.5 s, without limits (its C build has none): the rest until the
  heading pulse at 1 s, then 0.5 s of the step response: the measured heading rate (from the
  plant's v.*) and d schedule K(rho), which is re-evaluated, the exponential's action and the
  Pade step of the sampled law run, the error is turned by theta_c. The LPV step costs far more
  than the PI's and wine is slow here (minutes per run), hence the shorter run.

The replay mode of the master (the controller alone, fed the Linux loop's plant outputs) reads
hexadecimal floats with scanf("%la"), which mingw's C library does not read: it is run under
qemu (test_c_controller_aarch64_qemu.py), not here. wine64 (Debian: wine64) is needed; without it
the test fails naming it."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import c_controller as cc
import c_plant
from test_c_plant_windows_wine import FMI2_FUNCTIONS, wine

LOOP_TARGET = 1e-11
# (steps, master flags) per controller
CASES = {"PI": (5000, "limits"), "LPV2_any_heading": (1500, "-")}


@pytest.fixture(scope="module")
def builds(tmp_path_factory, tool, plant):
    tmp = tmp_path_factory.mktemp("loop_win64")
    headers = cc.c_sources(tool, tmp / "sources")
    return {
        "win_plant": c_plant.c_build(tool, "x86_64-windows", tmp / "TwoRoverPlant.dll"),
        "x86_plant": c_plant.c_build(tool, "x86_64-linux", tmp / "plant_x86.so"),
        "win_master": cc.build_loop_master(headers, "x86_64-windows-gnu", tmp / "loop.exe"),
        "x86_master": cc.build_loop_master(headers, "x86_64-linux-gnu.2.17", tmp / "loop_x86"),
        "tmp": tmp,
    }


@pytest.fixture(scope="module")
def controllers(tool, builds):
    """Each controller's Windows DLL and Linux library, built once."""
    return cc.builds_per_controller(tool, builds["tmp"], ["x86_64-windows", "x86_64-linux"])


@pytest.mark.parametrize("name", list(CASES))
def test_controller_dll_exports_every_fmi2_function(name, controllers):
    objdump = shutil.which("objdump")
    assert objdump, "objdump (binutils) is needed to read the DLL's export table"
    text = subprocess.run([objdump, "-p", str(controllers(name)[0])], capture_output=True, text=True, check=True).stdout
    assert "pei-x86-64" in text, text[:400]
    table = text[text.index("[Ordinal/Name Pointer] Table"):]
    exported = set(re.findall(r"\]\s+(fmi2\w+)", table))
    assert exported == set(FMI2_FUNCTIONS), (sorted(set(FMI2_FUNCTIONS) - exported), sorted(exported - set(FMI2_FUNCTIONS)))


@pytest.mark.parametrize("name", list(CASES))
def test_windows_c_loop_agrees_with_linux(name, builds, controllers, plant, controller_fmus):
    steps, flags = CASES[name]
    w = wine()
    if w is None:
        pytest.fail("wine64 is needed to run the Windows DLLs: apt-get install wine64")
    tmp = builds["tmp"]
    vrs = cc.write_loop_vrs(plant, controller_fmus[name], tmp / f"vrs_{name}")
    columns = cc.loop_columns(plant, controller_fmus[name])
    win_k, x86_k = controllers(name)
    env = dict(os.environ, WINEPREFIX=str(tmp / "wineprefix"), WINEDEBUG="-all")
    linux = cc.run_loop([str(builds["x86_master"]), str(vrs), str(builds["x86_plant"]), str(x86_k), str(steps), flags])
    win = cc.run_loop([w, str(builds["win_master"]), str(vrs), str(builds["win_plant"]), str(win_k), str(steps), flags],
                      cwd=tmp, env=env)
    assert linux.shape == win.shape == (steps + 1, len(columns))
    if name != "PI":
        # the run exercises what it claims: the heading steps and the formation turns
        omega = linux[:, columns.index("rho_omega")]
        assert np.abs(omega).max() > 0.1, "the heading rate is scheduled"
    loop = cc.compare_loops(linux, win, columns)
    print(json.dumps({"controller": name, "flags": flags, "points": steps + 1, "outputs": len(columns),
                      "windows_loop_vs_linux_loop": loop}))
    scaled = loop["relative_to_scale"]
    assert scaled[0] <= LOOP_TARGET, f"{name}: closed loop: {scaled[1]} differs by {scaled[0]:.3e} of its scale"
