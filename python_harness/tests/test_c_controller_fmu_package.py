"""Issue 24: `cluster-lpv export --controller controllers/pi.controller.json --c-platform ...` writes
one ClusterLpv_PI.fmu with the C99 sources (sources/, listed in <SourceFiles>), the Rust runtime in
binaries/linux64 and the C builds for Windows x86-64, aarch64 Linux and x86-64 and arm64 macOS,
and fmpy's validate_fmu finds nothing wrong with it; without the options the FMU is byte for byte
the one `export` wrote before; an LPV artifact with a designed anti-windup compensator (a
*_limited preset) is refused with --c-sources (its compensator has no C numerics yet), naming the
reason."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
import zipfile
from pathlib import Path

from fmpy import read_model_description
from fmpy.validation import validate_fmu

from repo import REPO

MAX_BYTES = 3 * 1024 * 1024
PLATFORMS = {"x86_64-windows": "binaries/win64/ClusterLpv_PI.dll",
             "aarch64-linux": "binaries/aarch64-linux/ClusterLpv_PI.so",
             "x86_64-macos": "binaries/darwin64/ClusterLpv_PI.dylib",
             "aarch64-macos": "binaries/aarch64-darwin/ClusterLpv_PI.dylib"}


def export(tool: Path, out: Path, artifact: str, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.setdefault("CLUSTER_LPV_ZIG", f"{sys.executable} -m ziglang")
    runtime = REPO / "target/fmu/release/libcluster_lpv.so"
    extra = ["--runtime", str(runtime)] if runtime.is_file() else []
    return subprocess.run([str(tool), "export", "--controller", str(REPO / "controllers" / artifact), "--out", str(out),
                           *extra, *args], capture_output=True, text=True, env=env)


def test_multi_platform_source_controller_fmu(tool, tmp_path):
    t0 = time.perf_counter()
    args = [a for p in PLATFORMS for a in ("--c-platform", p)]
    r = export(tool, tmp_path / "multi", "pi.controller.json", *args)
    seconds = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr
    fmu = tmp_path / "multi" / "ClusterLpv_PI.fmu"
    assert validate_fmu(str(fmu)) == []
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        blobs = {p: z.read(n) for p, n in PLATFORMS.items()}
        so = z.read("binaries/linux64/ClusterLpv_PI.so")
    assert so[:4] == b"\x7fELF" and int.from_bytes(so[18:20], "little") == 62
    assert blobs["aarch64-linux"][:4] == b"\x7fELF" and int.from_bytes(blobs["aarch64-linux"][18:20], "little") == 183
    assert blobs["x86_64-windows"][:2] == b"MZ"
    for p in ("x86_64-macos", "aarch64-macos"):
        assert blobs[p][:4] == b"\xcf\xfa\xed\xfe", p
    assert "resources/controller.json" in names
    md = read_model_description(str(fmu))
    listed = [f for c in md.buildConfigurations for s in c.sourceFileSets for f in s.sourceFiles]
    sources = sorted(n[len("sources/"):] for n in names if n.startswith("sources/"))
    assert sorted(listed) == sorted(s for s in sources if s.endswith(".c")), (listed, sources)
    assert set(sources) == {"clpv.h", "clpv_model.h", "clpv_fmi2.c", "controller_pi.c", "clpv_model.c"}
    size = fmu.stat().st_size
    print(json.dumps({"fmu_bytes": size, "export_seconds": round(seconds, 2), "binaries": 5}))
    assert size < MAX_BYTES


def test_default_export_is_unchanged(tool, tmp_path, controller_fmus):
    r = export(tool, tmp_path / "default", "pi.controller.json")
    assert r.returncode == 0, r.stderr
    fmu = tmp_path / "default" / "ClusterLpv_PI.fmu"
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
    assert not any(n.startswith("sources/") for n in names)
    assert [n for n in names if n.startswith("binaries/")] == ["binaries/linux64/ClusterLpv_PI.so"]
    # the same bytes as the FMU scripts/build.sh packaged (build-fmus, no C options)
    assert fmu.read_bytes() == controller_fmus["PI"].read_bytes()


def test_a_limited_lpv_artifact_is_refused_with_c_sources(tool, tmp_path):
    r = export(tool, tmp_path / "lpv", "lpv1-any-heading-limited.controller.json", "--c-sources")
    assert r.returncode != 0
    assert "ClusterLpv_LPV1_any_heading_limited" in r.stderr and "no C numerics" in r.stderr, r.stderr
    assert not (tmp_path / "lpv" / "ClusterLpv_LPV1_any_heading_limited.fmu").exists()
