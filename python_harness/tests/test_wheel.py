"""The one wheel (issue 25): in a fresh venv, with no Rust on PATH and no CLUSTER_LPV_BIN, `pip
install` of dist/wheel/cluster_lpv-*.whl (scripts/wheel.sh builds it; $CLUSTER_LPV_WHEEL names
another) gives a `cluster-lpv` that packages the FMUs from the preset controllers shipped as the
harness's package data, a `cluster-lpv-harness paper` that steps them through fmpy by that CLI's
plan, and a small sweep through that CLI's batch runner.

The wheel's third-party dependencies come from pip (PIP_FIND_LINKS, then the index or pip's
cache), as a user's would."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
import tomllib
import zipfile
from pathlib import Path

import pytest

from repo import REPO

PRESETS = ["pi", "lpv1", "lpv2", "lpv1-any-heading", "lpv2-any-heading", "lpv1-any-heading-limited", "lpv2-any-heading-limited", "pi3"]
PAPER_CONTROLLERS = ["PI", "LPV1_any_heading"]

STUDY = """
name = "wheel"
scenario = "paper"
controllers = ["PI", "LPV1_any_heading"]
output_interval = 10

[grid]
"stop_time" = [4.0]
"parameters.K" = [10.0, 20.0]
"""


def _wheel() -> Path:
    given = os.environ.get("CLUSTER_LPV_WHEEL")
    if given:
        return Path(given)
    found = sorted((REPO / "dist/wheel").glob("cluster_lpv-*.whl"))
    if len(found) != 1:
        pytest.fail(f"expected one wheel in {REPO / 'dist/wheel'} (scripts/wheel.sh builds it), found {[p.name for p in found]}")
    return found[0]


def _no_rust_path(venv: Path) -> str:
    """PATH with the venv first and without any folder that holds cargo, rustc or another
    cluster-lpv / cluster-lpv-harness (the checkout's .venv, ~/.cargo/bin)."""
    keep = [str(venv / "bin")]
    for d in os.environ.get("PATH", "").split(os.pathsep):
        if d and not any((Path(d) / t).exists() for t in ("cargo", "rustc", "cluster-lpv", "cluster-lpv-harness")):
            keep.append(d)
    return os.pathsep.join(keep)


class Installed:
    def __init__(self, venv: Path, home: Path, install_s: float):
        self.venv, self.home, self.install_s = venv, home, install_s
        self.env = {k: v for k, v in os.environ.items() if not k.startswith(("CLUSTER_LPV_", "CARGO", "RUSTUP", "PYTHON")) and k != "VIRTUAL_ENV"}
        self.env["PATH"] = _no_rust_path(venv)
        self.env["TMPDIR"] = str(home / "tmp")  # the embedded runtime is written afresh here
        (home / "tmp").mkdir()

    def run(self, *args, timeout=600) -> subprocess.CompletedProcess:
        r = subprocess.run(list(args), cwd=self.home, env=self.env, capture_output=True, text=True, timeout=timeout)
        assert r.returncode == 0, f"{' '.join(map(str, args))} failed ({r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-4000:]}"
        return r

    def python(self, code: str) -> str:
        return self.run(str(self.venv / "bin/python"), "-c", code).stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Installed:
    wheel = _wheel()
    root = tmp_path_factory.mktemp("wheel")
    venv = root / "venv"
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    # --no-compile: pip's byte-compiling of the dependencies (numpy, scipy, dask, ...) is most of
    # the install's time and nothing this file checks (the interpreter compiles on first import)
    r = subprocess.run([str(venv / "bin/python"), "-m", "pip", "install", "-q", "--disable-pip-version-check", "--no-compile", str(wheel)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-4000:]
    home = root / "home"
    home.mkdir()
    inst = Installed(venv, home, time.perf_counter() - t0)
    print(f"\nwheel {wheel.name} ({wheel.stat().st_size / 1e6:.1f} MB) installed with its dependencies in {inst.install_s:.1f} s")
    return inst


def test_the_wheel_is_manylinux2014_and_its_metadata_is_the_harness(installed):
    wheel = _wheel()
    assert re.search(r"-py3-none-.*manylinux2014_x86_64", wheel.name), wheel.name
    names = zipfile.ZipFile(wheel).namelist()
    assert any(n.endswith(".data/scripts/cluster-lpv") for n in names), names[:20]
    for data in ("scenarios/paper.toml", "designs/", "controllers/lpv1.controller.json"):
        assert any(n.startswith(f"cluster_lpv_harness/data/{data}") for n in names), data
    assert any(n.startswith("cluster_lpv_reference/") for n in names)
    # [project] of the wheel repeats the developer package's but for the name
    dev = tomllib.loads((REPO / "python_harness/pyproject.toml").read_text())["project"]
    whl = tomllib.loads((REPO / "packaging/wheel/pyproject.toml").read_text())["project"]
    assert whl.pop("name") == "cluster-lpv"
    assert dev.pop("scripts") == {"cluster-lpv-harness": "cluster_lpv_harness.cli:main"}  # a script in the wheel
    dev.pop("name"), dev.pop("optional-dependencies", None)
    assert whl == dev
    # what was installed: this venv's, not the checkout's; no Rust reachable
    assert shutil.which("cargo", path=installed.env["PATH"]) is None and shutil.which("rustc", path=installed.env["PATH"]) is None
    assert shutil.which("cluster-lpv", path=installed.env["PATH"]) == str(installed.venv / "bin/cluster-lpv")
    where = installed.python("import cluster_lpv_harness, cluster_lpv_reference; print(cluster_lpv_harness.__file__)")
    assert where.startswith(str(installed.venv)), where
    v = installed.run(str(installed.venv / "bin/cluster-lpv-harness"), "--version").stdout
    assert v.strip() == "cluster-lpv-harness 0.1.0", v
    # built without `synth` (no BLAS in the wheel): no such subcommand
    r = subprocess.run([str(installed.venv / "bin/cluster-lpv"), "synth", "--help"], env=installed.env, capture_output=True, text=True)
    assert r.returncode != 0


@pytest.fixture(scope="module")
def fmus(installed) -> Path:
    """The FMUs (FMI 2.0) of the plant and of every preset controller, packaged by the wheel's
    CLI from the artifacts that ship as package data (`cluster-lpv-harness presets`)."""
    args = installed.run(str(installed.venv / "bin/cluster-lpv-harness"), "presets").stdout.split()
    assert args[::2] == ["--controller"] * len(PRESETS), args
    listing = args[1::2]
    assert sorted(Path(p).name for p in listing) == sorted(f"{n}.controller.json" for n in PRESETS)
    assert all(p.startswith(str(installed.venv)) for p in listing)
    out = installed.home / "fmus"
    t0 = time.perf_counter()
    installed.run(str(installed.venv / "bin/cluster-lpv"), "build-fmus", "--out", str(out), *args)  # as the README does
    print(f"build-fmus: {time.perf_counter() - t0:.1f} s")
    return out


def test_build_fmus_packages_valid_fmus_with_the_embedded_runtime(installed, fmus):
    made = sorted(p.name for p in fmus.glob("*.fmu"))
    assert "TwoRoverPlant.fmu" in made and "ClusterLpv_LPV1_any_heading.fmu" in made and len(made) == 1 + len(PRESETS), made
    problems = installed.python(
        "from fmpy.validation import validate_fmu\n"
        f"for f in ('{fmus}/TwoRoverPlant.fmu', '{fmus}/ClusterLpv_LPV1_any_heading.fmu'):\n"
        "    print(f, validate_fmu(f))"
    )
    assert problems.count("[]") == 2, problems
    # the runtime the CLI carries was written into this test's TMPDIR, not found in a checkout
    assert list((installed.home / "tmp").glob("cluster-lpv-runtime-*.so"))
    # the same runtime and interface as the FMUs of scripts/build.sh, when they are there
    dist = Path(os.environ.get("CLUSTER_LPV_DIST", REPO / "dist"))
    if (dist / "TwoRoverPlant.fmu").is_file():
        for fmu in ("TwoRoverPlant.fmu", "ClusterLpv_LPV1_any_heading.fmu"):
            a, b = zipfile.ZipFile(fmus / fmu), zipfile.ZipFile(dist / fmu)
            for member in ("modelDescription.xml", f"binaries/linux64/{fmu[:-4]}.so"):
                assert a.read(member) == b.read(member), f"{fmu}: {member} differs from {dist}"


def test_the_paper_through_fmpy(installed, fmus):
    out = installed.home / "paper"
    t0 = time.perf_counter()
    r = installed.run(
        str(installed.venv / "bin/cluster-lpv-harness"), "paper", "--dist", str(fmus), "--controllers", ",".join(PAPER_CONTROLLERS), "--out", str(out), "--output-interval", "10", "--quiet"
    )
    print(f"paper ({len(PAPER_CONTROLLERS)} controllers): {time.perf_counter() - t0:.1f} s")
    assert "Traceback" not in r.stderr and "[PI]" not in r.stderr, r.stderr
    summary = (out / "paper_summary_fmpy.txt").read_text()
    for c in PAPER_CONTROLLERS:
        assert re.search(rf"^\s*{c}\b", summary, re.M), summary
        rows = (out / f"paper_{c.lower()}_fmpy.csv").read_text().splitlines()
        assert len(rows) == 1 + 2501, (c, len(rows))
    # the closed loop tracks: the last theta_c of the trace is near the reference's
    header = rows[0].split(",")
    last = dict(zip(header, rows[-1].split(",")))
    assert abs(float(last["c.theta_c"]) - float(last["c_ref.theta_c"])) < 0.05, last
    pngs = list(out.glob("*.png"))
    assert pngs and all(p.stat().st_size > 10_000 for p in pngs)


def test_a_small_sweep(installed, fmus):
    study = installed.home / "wheel.toml"
    study.write_text(STUDY)
    t0 = time.perf_counter()
    r = installed.run(str(installed.venv / "bin/cluster-lpv-harness"), "sweep", str(study), "--dist", str(fmus), "--workers", "1", "--quiet")
    print(f"sweep (4 cases, one Dask worker): {time.perf_counter() - t0:.1f} s")
    assert "4 cases in" in r.stdout and "0 diverged, 0 failed to run" in r.stdout, r.stdout
    parts = list((installed.home / "wheel.sweep" / "results").glob("*.parquet"))
    assert parts
    counts = installed.python(
        "import pandas as pd\n"
        f"df = pd.read_parquet('{installed.home / 'wheel.sweep' / 'results'}')\n"
        "print(len(df), int(df['ok'].sum()), sorted(set(df['controller'])))"
    )
    assert counts.strip().split(maxsplit=2) == ["4", "4", "['LPV1_any_heading', 'PI']"], counts
