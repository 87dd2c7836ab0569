"""Issue 24: the PI controller's C build under valgrind memcheck: no error and no byte lost
(definitely or indirectly) over a closed loop with the plant's C build, the rovers' limits on (the
allocation, acceleration limit and back-calculation run) and an FMU-state save, serialise,
deserialise and restore of both half-way (tests/c/loop_master.c `limits,state`), all built by the
host's gcc from the exporter's sources with -std=c99 -Wall -Wextra -pedantic -Werror."""

from __future__ import annotations

import shutil
import subprocess

import pytest

import c_controller as cc


def test_valgrind_memcheck_is_clean(tool, plant, controller_fmus, tmp_path):
    vg = shutil.which("valgrind")
    if vg is None:
        pytest.fail("valgrind is needed (apt-get install valgrind)")
    ctrl = cc.c_sources(tool, tmp_path / "pi")
    plant_src = cc.c_sources(tool, tmp_path / "plant", artifact=None)
    lib_k = cc.host_library(ctrl, "controller_pi.c", tmp_path / "pi.so", ["-g"])
    lib_p = cc.host_library(plant_src, "plant.c", tmp_path / "plant.so", ["-g"])
    vrs = cc.write_loop_vrs(plant, controller_fmus["PI"], tmp_path / "vrs")
    master = cc.build_loop_master(ctrl, None, tmp_path / "loop", ["-g"])
    r = subprocess.run([vg, "--leak-check=full", "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=9",
                        str(master), str(vrs), str(lib_p), str(lib_k), "3000", "limits,state"], capture_output=True, text=True)
    summary = [l for l in r.stderr.splitlines() if "ERROR SUMMARY" in l or "lost:" in l]
    print("\n".join(summary))
    assert r.returncode == 0, r.stderr[-3000:]
    assert any("ERROR SUMMARY: 0 errors" in l for l in summary)
    assert all(" 0 bytes in 0 blocks" in l for l in summary if "definitely lost" in l or "indirectly lost" in l)
