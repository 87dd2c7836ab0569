"""Issue 24: the PI controller compiled from its C99 sources for x86-64 Windows (zig,
x86_64-windows-gnu) is a DLL exporting every FMI 2.0 function and nothing else, and under wine it
computes what the Linux build computes, over the paper scenario's first 5 s (the first heading
pulse) with the rovers' limits (the allocation, acceleration limit and back-calculation acting):
the closed loop of the Windows plant and controller DLLs, driven by the tiny C master
  (tests/c/loop_master.c) cross-compiled for Windows, stays within 1e-11 of each output's largest
  magnitude of the Linux loop (mingw's atan2 and hypot in the plant differ from glibc's in the
  last bit and the loop carries that on: the pointwise relative figure is printed, not bounded).
  The replay mode of the master (the controller alone, fed the Linux loop's plant outputs) reads
  hexadecimal floats with scanf("%la"), which mingw's C library does not read: it is run under
  qemu (test_c_controller_aarch64_qemu.py), not here. wine is slow here (minutes per run), hence
  the short run.

wine64 (Debian: wine64) is needed; without it the test fails naming it."""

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
STEPS = 5000


@pytest.fixture(scope="module")
def builds(tmp_path_factory, tool, plant, controller_fmus):
    tmp = tmp_path_factory.mktemp("loop_win64")
    headers = cc.c_sources(tool, tmp / "sources")
    vrs = cc.write_loop_vrs(plant, controller_fmus["PI"], tmp / "vrs")
    return {
        "win": (c_plant.c_build(tool, "x86_64-windows", tmp / "TwoRoverPlant.dll"),
                cc.c_build(tool, "x86_64-windows", tmp / "ClusterLpv_PI.dll")),
        "x86": (c_plant.c_build(tool, "x86_64-linux", tmp / "plant_x86.so"),
                cc.c_build(tool, "x86_64-linux", tmp / "pi_x86.so")),
        "win_master": cc.build_loop_master(headers, "x86_64-windows-gnu", tmp / "loop.exe"),
        "x86_master": cc.build_loop_master(headers, "x86_64-linux-gnu.2.17", tmp / "loop_x86"),
        "vrs": vrs,
        "tmp": tmp,
    }


def test_controller_dll_exports_every_fmi2_function(builds):
    objdump = shutil.which("objdump")
    assert objdump, "objdump (binutils) is needed to read the DLL's export table"
    text = subprocess.run([objdump, "-p", str(builds["win"][1])], capture_output=True, text=True, check=True).stdout
    assert "pei-x86-64" in text, text[:400]
    table = text[text.index("[Ordinal/Name Pointer] Table"):]
    exported = set(re.findall(r"\]\s+(fmi2\w+)", table))
    assert exported == set(FMI2_FUNCTIONS), (sorted(set(FMI2_FUNCTIONS) - exported), sorted(exported - set(FMI2_FUNCTIONS)))


def worst(r: np.ndarray) -> tuple[float, str]:
    k = int(r.argmax())
    return float(r[k]), cc.LOOP_COLUMNS[k]


def test_windows_c_loop_agrees_with_linux(builds):
    case = "limits"
    w = wine()
    if w is None:
        pytest.fail("wine64 is needed to run the Windows DLLs: apt-get install wine64")
    flags = "limits" if case == "limits" else "-"
    env = dict(os.environ, WINEPREFIX=str(builds["tmp"] / "wineprefix"), WINEDEBUG="-all")
    linux = cc.run_loop([str(builds["x86_master"]), str(builds["vrs"]), *map(str, builds["x86"]), str(STEPS), flags])
    win = cc.run_loop([w, str(builds["win_master"]), str(builds["vrs"]), *map(str, builds["win"]), str(STEPS), flags], cwd=builds["tmp"], env=env)
    assert linux.shape == win.shape == (STEPS + 1, len(cc.LOOP_COLUMNS))
    d = np.abs(linux - win).max(axis=0)
    scale = np.maximum(np.abs(linux).max(axis=0), np.abs(win).max(axis=0))
    loop_scaled = worst(np.where(scale > 0, d / np.where(scale > 0, scale, 1.0), 0.0))
    print(json.dumps({"case": case, "points": STEPS + 1,
                      "windows_loop_vs_linux_loop_relative_to_scale": loop_scaled,
                      "windows_loop_vs_linux_loop_pointwise_relative": worst(cc.relative_difference(linux, win)),
                      "max_absolute_difference": float(d.max()),
                      "bit_identical_outputs": int((d == 0).sum()), "outputs": len(cc.LOOP_COLUMNS)}))
    assert loop_scaled[0] <= LOOP_TARGET, f"{case}: closed loop: {loop_scaled[1]} differs by {loop_scaled[0]:.3e} of its scale"
