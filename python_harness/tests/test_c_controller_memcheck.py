"""Issue 24: the controllers' C builds under valgrind memcheck: no error and no byte lost
(definitely or indirectly) over a closed loop with the plant's C build and an FMU-state save,
serialise, deserialise and restore of both half-way (tests/c/loop_master.c `state`), all built by
the host's gcc from the exporter's sources with -std=c99 -Wall -Wextra -pedantic -Werror:

- the PI with the rovers' limits on (the allocation, acceleration limit and back-calculation
  run), 3 s;
- the any-heading LPV law (ClusterLpv_LPV2_any_heading, no limits: its C build has none), 1.5 s:
  the heading pulse at 1 s re-schedules K(rho) on the measured d and heading rate, so the
  parts' re-evaluation, the exponential's action and the Pade step with its squarings run, and
  the FMU state (48 values) is copied, serialised and restored while rho moves."""

from __future__ import annotations

import shutil
import subprocess

import pytest

import c_controller as cc

# controller: (its numerics, master flags, steps)
CASES = {"PI": ("controller_pi.c", "limits,state", 3000), "LPV2_any_heading": ("controller_lpv.c", "state", 1500)}


@pytest.mark.parametrize("name", list(CASES))
def test_valgrind_memcheck_is_clean(name, tool, plant, controller_fmus, tmp_path):
    numerics, flags, steps = CASES[name]
    vg = shutil.which("valgrind")
    if vg is None:
        pytest.fail("valgrind is needed (apt-get install valgrind)")
    ctrl = cc.c_sources(tool, tmp_path / "controller", cc.artifact(name))
    plant_src = cc.c_sources(tool, tmp_path / "plant", artifact=None)
    lib_k = cc.host_library(ctrl, numerics, tmp_path / "controller.so", ["-g"])
    lib_p = cc.host_library(plant_src, "plant.c", tmp_path / "plant.so", ["-g"])
    vrs = cc.write_loop_vrs(plant, controller_fmus[name], tmp_path / "vrs")
    master = cc.build_loop_master(ctrl, None, tmp_path / "loop", ["-g"])
    r = subprocess.run([vg, "--leak-check=full", "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=9",
                        str(master), str(vrs), str(lib_p), str(lib_k), str(steps), flags], capture_output=True, text=True)
    summary = [l for l in r.stderr.splitlines() if "ERROR SUMMARY" in l or "lost:" in l]
    print(name, "\n".join(summary))
    assert r.returncode == 0, r.stderr[-3000:]
    assert len(r.stdout.splitlines()) == steps + 2, "the loop ran every step"
    assert any("ERROR SUMMARY: 0 errors" in l for l in summary)
    assert all(" 0 bytes in 0 blocks" in l for l in summary if "definitely lost" in l or "indirectly lost" in l)
