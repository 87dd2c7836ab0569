"""The package works after a plain (non-editable) `pip install` into a fresh venv, from any
directory: the example and the command line run from a temporary folder with the scenario
that ships as package data and the FMU folder given as an argument."""

from __future__ import annotations

import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

from repo import REPO


@pytest.fixture(scope="module")
def fresh_venv(tmp_path_factory):
    """A new venv with the harness installed from a wheel (not editable); its third-party
    dependencies come from this interpreter's site-packages through a .pth file, so the test
    needs no network."""
    root = tmp_path_factory.mktemp("venv")
    venv = root / "v"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    wheels = root / "wheels"
    r = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels), str(REPO / "python_harness")],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    wheel = next(wheels.glob("cluster_lpv_harness-*.whl"))
    r = subprocess.run([str(py), "-m", "pip", "install", "--no-deps", "--no-index", "-q", str(wheel)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], check=True, capture_output=True, text=True).stdout.strip()
    (Path(site) / "deps-from-test-env.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return venv


def test_the_installed_package_is_not_the_checkout(fresh_venv, tmp_path):
    py = fresh_venv / "bin" / "python"
    out = subprocess.run(
        [str(py), "-c", "import cluster_lpv_harness as h; print(h.__file__); print(h.load_scenario('turning').name)"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert str(fresh_venv) in out[0], out
    assert out[1] == "turning"


def test_the_example_runs_from_a_temporary_folder(fresh_venv, tmp_path, plant):
    from cluster_lpv_harness import dist_dir

    py = fresh_venv / "bin" / "python"
    r = subprocess.run(
        [str(py), str(REPO / "python_harness/examples/paper_theta_c.py"), "--dist", str(dist_dir())],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert "25001 rows; 0 messages" in r.stdout, r.stdout
    assert (tmp_path / "theta_c.png").stat().st_size > 10_000


def test_the_installed_command_line(fresh_venv, tmp_path, plant):
    from cluster_lpv_harness import dist_dir

    exe = fresh_venv / "bin" / "cluster-lpv-harness"
    v = subprocess.run([str(exe), "--version"], capture_output=True, text=True, check=True).stdout
    assert v.strip() == "cluster-lpv-harness 0.1.0", v
    r = subprocess.run([str(exe), "info", "--dist", str(dist_dir())], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "TwoRoverPlant.fmu: TwoRoverPlant" in r.stdout and "valid" in r.stdout
    bogus = tmp_path / "notes.fmu"
    bogus.write_text("not a zip")
    r = subprocess.run([str(exe), "cosim", "--fmu", str(bogus), "--quiet"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and "is not an FMU" in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_the_readme_snippet_runs_from_a_temporary_folder(fresh_venv, tmp_path, plant):
    """The Python block of the README, as a reader pastes it, in a folder holding dist/."""
    import re

    from cluster_lpv_harness import dist_dir

    text = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "the README has a Python example"
    (tmp_path / "dist").symlink_to(dist_dir())
    (tmp_path / "snippet.py").write_text(blocks[0])
    r = subprocess.run([str(fresh_venv / "bin" / "python"), "snippet.py"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "25001 rows; final theta_c" in r.stdout, r.stdout
