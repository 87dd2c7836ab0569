"""Issue 24: the controllers' C builds run clean under AddressSanitizer and
UndefinedBehaviorSanitizer (gcc -fsanitize=address,undefined -fno-sanitize-recover=all: any finding
aborts the run), each in a closed loop with the plant's C build (also sanitized) through the C
master (tests/c/loop_master.c) with an FMU-state save, serialise, deserialise and restore of both
half-way, and the round trip changes no output (the same run without it prints the same table):

- the PI with the rovers' limits (the allocation, acceleration limit and back-calculation run), 3 s;
- the any-heading LPV law (ClusterLpv_LPV2_any_heading, no limits: its C build has none), 2 s: the
  heading pulse at 1 s re-schedules K(rho) on the measured d and heading rate (the parts'
  re-evaluation, the exponential's action, the Pade step with its squarings)."""

from __future__ import annotations

import subprocess

import pytest

import c_controller as cc

FLAGS = ["-O1", "-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
# controller: (its numerics, master flags without the round trip, steps)
CASES = {"PI": ("controller_pi.c", "limits", 3000), "LPV2_any_heading": ("controller_lpv.c", "-", 2000)}


@pytest.mark.parametrize("name", list(CASES))
def test_address_and_undefined_behaviour_sanitizers(name, tool, plant, controller_fmus, tmp_path):
    numerics, flags, steps = CASES[name]
    ctrl = cc.c_sources(tool, tmp_path / "controller", cc.artifact(name))
    plant_src = cc.c_sources(tool, tmp_path / "plant", artifact=None)
    lib_k = cc.host_library(ctrl, numerics, tmp_path / "controller.so", FLAGS)
    lib_p = cc.host_library(plant_src, "plant.c", tmp_path / "plant.so", FLAGS)
    master = cc.build_loop_master(ctrl, None, tmp_path / "loop", FLAGS)
    vrs = cc.write_loop_vrs(plant, controller_fmus[name], tmp_path / "vrs")
    runs = []
    for f in (flags.replace("-", "") + ",state", flags):
        r = subprocess.run([str(master), str(vrs), str(lib_p), str(lib_k), str(steps), f], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr[-3000:]
        assert "runtime error" not in r.stderr and "AddressSanitizer" not in r.stderr, r.stderr[-3000:]
        assert len(r.stdout.splitlines()) == steps + 2, "the loop ran every step"
        runs.append(r.stdout)
    assert runs[0] == runs[1], "the FMU-state round trip changed the outputs"
