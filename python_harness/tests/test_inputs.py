"""Scenario files and the fmpy master as a user meets them, held to the native master: the same
one-line messages for bad input, parameters in their own type, an FMU that ends the simulation
itself ends the run with the trace so far, `output_interval` keeps every k-th point, and angle
steps and diverged runs read right in the step table."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from cluster_lpv_harness import HarnessError, ScenarioError, load_scenario, parse_scenario, run
from cluster_lpv_harness.metrics import format_table, scenario_metrics, wrap_angle

HEAD = "name = 'x'\nstop_time = 1.0\n"

BAD = {
    "unknown kind": "[signals]\n\"c_ref.d\" = { kind = 'stair', t = 1.0 }\n",
    "missing field": "[signals]\n\"c_ref.d\" = { kind = 'step', t = 1.0, to = 2.0 }\n",
    "extra field": "[signals]\n\"c_ref.d\" = { kind = 'step', t = 1.0, from = 0.0, to = 2.0, width = 3.0 }\n",
    "no kind": "[signals]\n\"c_ref.d\" = { t = 1.0 }\n",
    "not a number": "[signals]\n\"c_ref.d\" = { kind = 'pulses', start = [1.0], width = 'wide', low = 0.0, high = 1.0 }\n",
    "bad parameter": "[parameters]\nx = [1.0]\n",
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_scenarios_give_the_native_message(case, tool, tmp_path, plant):
    p = tmp_path / "bad.toml"
    p.write_text(HEAD + BAD[case])
    with pytest.raises(ScenarioError) as e:
        load_scenario(p)
    py = str(e.value)
    native = subprocess.run([str(tool), "cosim", "--fmu", str(plant), "--scenario", str(p), "--out", str(tmp_path / "t.csv")], capture_output=True, text=True)
    assert native.returncode != 0
    assert native.stderr.strip() == f"error: {py}", (native.stderr, py)
    assert "\n" not in py


@pytest.fixture(scope="module")
def terminating(tool, tmp_path_factory):
    d = tmp_path_factory.mktemp("diag")
    subprocess.run([str(tool), "build-fmus", "--terminating", "--out", str(d)], check=True, capture_output=True)
    return d / "Terminating.fmu"


def _ending(interval: int):
    return parse_scenario("name = 'end'\nstop_time = 20.0\nstep = 1.0\n[parameters]\nend_time = 9\n"), interval


def test_a_self_terminating_fmu_ends_the_run_with_the_trace_so_far(terminating):
    sc, _ = _ending(1)
    r = run([terminating], sc)
    assert r.terminated is not None and r.terminated.fmu == "Terminating"
    assert r.terminated.time == 9.0 and r.terminated.last_successful_time == 9.0
    assert list(r.trace["time"]) == [float(k) for k in range(10)]
    assert list(r.trace["y"]) == list(r.trace["time"])


@pytest.fixture(scope="module")
def terminating3(tool, tmp_path_factory):
    d = tmp_path_factory.mktemp("diag3")
    subprocess.run([str(tool), "build-fmus", "--terminating", "--fmi-version", "3", "--out", str(d)], check=True, capture_output=True)
    return d / "Terminating-fmi3.fmu"


@pytest.mark.parametrize("complete", [False, True])
def test_an_fmi3_fmu_ending_the_run_gives_the_same_trace(terminating, terminating3, complete):
    """FMI 3.0: refusing the next step (fmi3Discard) or completing the last one with
    terminateSimulation both end the run at end_time with the FMI 2.0 trace (in the second mode
    the FMU would go on stepping: a master that ignored the request would record past 9 s)."""
    sc = parse_scenario(f"name = 'end'\nstop_time = 20.0\nstep = 1.0\n[parameters]\nend_time = 9\ncomplete_last_step = {str(complete).lower()}\n")
    base = run([terminating], _ending(1)[0])
    r = run([terminating3], sc)
    assert r.terminated is not None and r.terminated.fmu == "Terminating" and r.terminated.time == 9.0
    assert r.trace.dtype.names == base.trace.dtype.names
    for k in base.trace.dtype.names:
        assert np.array_equal(r.trace[k], base.trace[k]), k


def test_output_interval_matches_the_native_master(terminating, tool, tmp_path, plant, controller_fmus):
    sc, _ = _ending(4)
    assert list(run([terminating], sc, output_interval=4).trace["time"]) == [0.0, 4.0, 8.0, 9.0]
    full = run([controller_fmus["PI"], plant], "paper")
    thin = run([controller_fmus["PI"], plant], "paper", output_interval=7)
    n = len(full.trace)
    keep = [k for k in range(n) if k % 7 == 0 or k == n - 1]
    assert np.array_equal(thin.trace, full.trace[keep])
    out = tmp_path / "native.csv"
    subprocess.run([str(tool), "cosim", "--fmu", str(controller_fmus["PI"]), "--fmu", str(plant), "--output-interval", "7", "--out", str(out), "--quiet"], check=True, capture_output=True)
    from cluster_lpv_harness import read_trace

    native = read_trace(out)
    assert native.dtype.names == thin.trace.dtype.names and np.array_equal(native, thin.trace)


def test_parameters_reach_the_fmu_in_their_type(controller_fmus, plant):
    sc = load_scenario("turning")
    sc.stop_time = 6.0
    sc.parameters["strict_scheduling"] = True
    with pytest.raises(HarnessError, match="fmi2DoStep"):
        run([controller_fmus["LPV1"], plant], sc)
    sc.parameters["strict_scheduling"] = 1.5
    with pytest.raises(HarnessError) as e:
        run([controller_fmus["LPV1"], plant], sc)
    assert str(e.value) == 'parameters."strict_scheduling" = 1.5: ClusterLpv_LPV1.strict_scheduling is a Boolean parameter, give true or false'


def test_a_file_that_is_not_an_fmu_is_one_clear_error(tmp_path):
    p = tmp_path / "x.fmu"
    p.write_text("hello")
    with pytest.raises(HarnessError, match="is not an FMU"):
        run([p], "paper")


TAU, H = 0.2, 1e-4


def _synthetic(to, response):
    sc = parse_scenario(f"name = 's'\nstop_time = 5.0\nstep = {H}\n[signals]\n\"c_ref.theta_c\" = {{ kind = 'step', t = 1.0, from = 0.0, to = {float(to)!r} }}\n")
    t = np.array([sc.time(k) for k in range(sc.n_steps + 1)])
    tr = np.empty(t.size, dtype=[(c, "f8") for c in ("time", "c_ref.theta_c", "c.theta_c", "v_cmd.x1")])
    tr["time"], tr["c_ref.theta_c"], tr["c.theta_c"], tr["v_cmd.x1"] = t, [sc.signals["c_ref.theta_c"].at(x) for x in t], response(t), np.exp(-t)
    return tr, sc


def test_angle_steps_are_measured_wrapped_and_divergence_is_said():
    to = np.radians(181.0)
    turn = wrap_angle(to)
    tr, sc = _synthetic(to, lambda t: wrap_angle(np.where(t < 1.0, 0.0, turn * (1 - np.exp(-(t - 1.0) / TAU)))))
    (m,) = scenario_metrics(tr, sc)
    assert abs(m.rise_time - TAU * np.log(9)) < 2 * H and abs(m.settling_time - TAU * np.log(50)) < 2 * H
    assert abs(m.final_error) < 1e-6 and not m.diverged
    assert "-360" not in format_table([("LPV2", [m])])
    tr, sc = _synthetic(np.radians(720.0), lambda t: 0.0 * t)
    assert scenario_metrics(tr, sc) == []
    tr, sc = _synthetic(0.5, lambda t: np.where(t < 1.0, 0.0, np.exp((t - 1.0) * 20.0) - 1.0))
    (m,) = scenario_metrics(tr, sc)
    assert m.diverged
    line = format_table([("LPV1_any_heading", [m])]).splitlines()[1]
    assert "diverged" in line and "%" not in line
