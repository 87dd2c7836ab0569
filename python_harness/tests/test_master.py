"""The fmpy master: validation of every FMU, agreement with the native master, clear errors."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from cluster_lpv_harness import HarnessError, ScenarioError, parse_scenario, read_trace, run
from repo import REPO

from conftest import CONTROLLERS


def test_validate_fmu_is_clean_for_every_fmu(plant, controller_fmus, tool, tmp_path):
    refs = []
    for sc in ("paper", "turning"):
        subprocess.run([str(tool), "reference-fmu", "--scenario", sc, "--out", str(tmp_path)], check=True, capture_output=True)
        refs.append(tmp_path / f"Reference_{sc}.fmu")
    for f in [plant, *controller_fmus.values(), *refs]:
        assert validate_fmu(str(f)) == [], f


def test_connects_by_name_in_feedthrough_order(fmpy_runs):
    r = fmpy_runs["PI"]
    assert not r.algebraic_loop
    assert len(r.connections) == 12
    # the plant (no feedthrough) feeds the PI (feedthrough) first, in one pass
    assert r.connections[0].startswith("TwoRoverPlant.c.")
    assert r.connections[-1].startswith("ClusterLpv_PI.v_cmd.")
    assert len(r.trace) == 25_001
    assert np.isfinite(r.trace.view((float, len(r.trace.dtype.names)))).all()


@pytest.mark.parametrize("ctrl", ["LPV2", "PI", "LPV1_any_heading"])
def test_fmpy_master_and_native_master_give_the_same_trace(tmp_path, tool, plant, controller_fmus, fmpy_runs, ctrl):
    out = tmp_path / "native.csv"
    subprocess.run(
        [str(tool), "cosim", "--fmu", str(controller_fmus[ctrl]), "--fmu", str(plant), "--scenario", str(REPO / "scenarios/paper.toml"), "--out", str(out), "--quiet"],
        check=True,
        capture_output=True,
    )
    native = read_trace(out)
    ours = fmpy_runs[ctrl].trace
    assert native.dtype.names == ours.dtype.names
    # bit for bit: the CSV writes each double in its shortest round-trip form, so it reads back
    # to the same bits
    for c in native.dtype.names:
        assert np.array_equal(native[c], ours[c]), (c, float(np.abs(native[c] - ours[c]).max()))


def test_clear_errors(tmp_path, plant, controller_fmus, paper):
    with pytest.raises(FileNotFoundError, match="no FMU at"):
        run([tmp_path / "missing.fmu"], paper)
    sc = parse_scenario('name = "x"\nstop_time = 0.01\n[signals]\n"c_ref.nope" = 1.0\n')
    with pytest.raises(HarnessError, match="'c_ref.nope' drives no input"):
        run([controller_fmus["PI"], plant], sc)
    sc = parse_scenario('name = "x"\nstop_time = 0.01\nconnections = [["ClusterLpv_PI.out_of_design", "TwoRoverPlant.v_cmd.x1"]]\n')
    with pytest.raises(HarnessError, match="incompatible types"):
        run([controller_fmus["PI"], plant], sc)
    sc = parse_scenario('name = "x"\nstop_time = 0.01\nconnections = [["TwoRoverPlant.c.d", "ClusterLpv_PI.rho_d"]]\n')
    with pytest.raises(HarnessError, match="is not an input"):
        run([controller_fmus["PI"], plant], sc)
    with pytest.raises(ScenarioError, match="whole number of steps"):
        parse_scenario('name = "x"\nstop_time = 1.0\nstep = 0.3\n')
    with pytest.raises(ScenarioError, match="unknown field"):
        parse_scenario('name = "x"\nstop_time = 1.0\nbogus = 1\n')
    with pytest.raises(ScenarioError, match="width"):
        parse_scenario('name = "x"\nstop_time = 1.0\n[signals]\n"a" = { kind = "pulses", start = [0.1], width = -1.0, low = 0.0, high = 1.0 }\n')


def test_paper_command_writes_figures_and_the_native_table(tmp_path, tool):
    from cluster_lpv_harness.cli import main

    # the paper's own three (its Figs. 3-8); main.sh adds the any-heading pair, drawn by the same
    # code (test_fmpy_master_and_native_master_give_the_same_trace runs LPV1_any_heading's trace)
    controllers = "LPV1,LPV2,PI"
    assert main(["paper", "--out", str(tmp_path), "--quiet", "--controllers", controllers]) == 0
    pngs = sorted(p.name for p in tmp_path.glob("fig*.png"))
    # Figs. 3-5 (LPV1 against the PI) and 6-8 (LPV2)
    assert len(pngs) == 6, pngs
    for n in ("fig3_lpv1_vs_pi_c.png", "fig5_lpv1_vs_pi_v_cmd.png", "fig6_lpv2_vs_pi_c.png", "fig8_lpv2_vs_pi_v_cmd.png"):
        assert n in pngs, n
    assert all((tmp_path / p).stat().st_size > 20_000 for p in pngs)
    native_dir = tmp_path / "native"
    from cluster_lpv_harness import dist_dir

    subprocess.run([str(tool), "paper", "--dist", str(dist_dir()), "--out", str(native_dir), "--quiet", "--controllers", controllers], check=True, capture_output=True, cwd=REPO)
    ours = (tmp_path / "paper_summary_fmpy.txt").read_text()
    theirs = (native_dir / "paper_summary.txt").read_text()
    assert ours == theirs, "the Python and Rust step-response tables differ"


def test_master_leaves_fmpy_logging_intact(plant, controller_fmus, paper):
    """fmpy's native logger proxy (fmpy.logging.addLoggerProxy) has one process-wide target;
    the master must not take it over (it did once: after a run, fmpy.simulate_fmu crashed on
    the FMU's error message, calling a freed callback). fmpy itself has the same trap when
    simulate_fmu is given a custom logger, which is why this test uses the default one."""
    import fmpy

    r = run([controller_fmus["LPV1"], plant], parse_scenario('name = "x"\nstop_time = 0.01\n[parameters]\n"c0.d" = 1.0\n'))
    assert not r.algebraic_loop
    import gc

    gc.collect()  # free whatever the run allocated, callbacks included
    from fmpy.fmi1 import FMICallException

    with pytest.raises(FMICallException, match="fmi2ExitInitializationMode failed with status 3"):
        fmpy.simulate_fmu(str(plant), stop_time=0.1, start_values={"K": -1.0})  # logs an error
    fmpy.simulate_fmu(str(plant), stop_time=0.01)


def test_master_reports_the_fmus_messages(plant, controller_fmus):
    sc = parse_scenario('name = "x"\nstop_time = 0.05\n[signals]\n"c_ref.d" = 1.0\n"c.d" = 0.5\n')
    r = run([controller_fmus["LPV2"]], sc)
    msgs = [m for m in r.messages if m.status == 1]
    assert len(msgs) == 1 and "outside the box" in msgs[0].message, r.messages
    assert r.trace["out_of_design"][-1] == 1.0


def test_turning_scenario_through_fmpy(tmp_path, tool, plant, controller_fmus):
    """The turning scenario (2.5 turns) through the fmpy master: the any-heading design
    tracks within the bound tests/any_heading.rs documents, identically to the native master;
    the paper-window design reports leaving its window."""
    from cluster_lpv_harness import load_scenario

    sc = load_scenario(REPO / "scenarios/turning.toml")
    r = run([controller_fmus["LPV2_any_heading"], plant], sc)
    tr = r.trace
    seg = lambda col, a, b: float(np.abs(tr[col][(tr["time"] >= a) & (tr["time"] < b)]).max())
    assert not r.messages and not tr["out_of_design"].any()
    assert seg("e.theta_c", 2.0, 21.0) < 0.4 and seg("e.theta_c", 24.0, 25.1) < 0.02
    assert seg("e.d", 12.0, 25.1) < 0.06
    assert np.unwrap(tr["c.theta_c"])[-1] > 4.9 * np.pi, "the formation turned 2.5 times"
    out = tmp_path / "native.csv"
    subprocess.run(
        [str(tool), "cosim", "--fmu", str(controller_fmus["LPV2_any_heading"]), "--fmu", str(plant), "--scenario", str(REPO / "scenarios/turning.toml"), "--out", str(out), "--quiet"],
        check=True,
        capture_output=True,
    )
    native = read_trace(out)
    assert native.dtype.names == tr.dtype.names
    for c in native.dtype.names:
        assert np.array_equal(native[c], tr[c]), c
    w = run([controller_fmus["LPV1"], plant], sc)
    assert w.messages and "outside the box" in w.messages[0].message and 3.0 < w.messages[0].time < 4.5
    assert w.trace["out_of_design"].any()
