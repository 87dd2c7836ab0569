"""ThreeRoverPlant and TwoRoverDrivePlant through fmpy (FMI 2.0 and 3.0) against the independent
numpy model python_harness/reference/rover_plant.py (written from the equations: expm of each
linear channel, DOP853 for acceleration limits and the unicycle's heading), and their cluster
outputs against the independent three-rover kinematics (reference/cluster3.py).

The FMUs are driven with fmpy's FMU2Slave / FMU3Slave, a command held over each step exactly
as the reference holds it."""

from __future__ import annotations

import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from cluster_lpv_harness import fmu_path
from cluster_lpv_reference import cluster3
from cluster_lpv_reference.rover_plant import Rovers, simulate

H, STEPS = 0.02, 75


def robot(n):
    return [f"{a}{i}" for i in range(1, n + 1) for a in ("x", "y", "theta")]


def commands(n):
    t = np.arange(STEPS)[:, None] * H
    j = np.arange(3 * n)[None, :]
    return 0.6 * np.sin(1.3 * t + j) + 0.2 * np.cos(0.4 * t * (j + 1))


def run_fmu(name, version, reals, bools, n):
    path = str(fmu_path(name if version == 2 else f"{name}-fmi3"))
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    where = extract(path, unzipdir=tempfile.mkdtemp())
    cls = FMU2Slave if version == 2 else FMU3Slave
    fmu = cls(guid=md.guid, unzipDirectory=where, modelIdentifier=md.coSimulation.modelIdentifier,
              instanceName="p")
    fmu.instantiate()
    if version == 2:
        fmu.setupExperiment(startTime=0.0)
        set_r, set_b, get_r = fmu.setReal, fmu.setBoolean, fmu.getReal
    else:
        set_r, set_b, get_r = fmu.setFloat64, fmu.setBoolean, fmu.getFloat64
    fmu.enterInitializationMode()
    if reals:
        set_r([vr[k] for k in reals], list(reals.values()))
    if bools:
        set_b([vr[k] for k in bools], list(bools.values()))
    fmu.exitInitializationMode()
    names = robot(n)
    out_r = [vr[f"r.{k}"] for k in names]
    out_v = [vr[f"v.{k}"] for k in names]
    c_names = [v.name for v in md.modelVariables if v.name.startswith("c.")]
    out_c = [vr[k] for k in c_names]
    u_vr = [vr[f"v_cmd.{k}"] for k in names]
    rs, vs, cs = [get_r(out_r)], [get_r(out_v)], [get_r(out_c)]
    for k, u in enumerate(commands(n)):
        set_r(u_vr, list(u))
        fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        rs.append(get_r(out_r))
        vs.append(get_r(out_v))
        cs.append(get_r(out_c))
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(where, ignore_errors=True)
    return np.array(rs), np.array(vs), np.array(cs)


THREE_C0 = {"c0.xc": 0.5, "c0.yc": -0.2, "c0.theta_c": 0.4, "c0.p": 2.0, "c0.q": 2.5,
            "c0.beta": 0.9, "c0.phi1": 0.1, "c0.phi2": -0.3, "c0.phi3": 0.6}
MISMATCH = {"m2": 1.6, "m3_nom": 0.8, "b": 0.2, "b_nom": 0.1, "I1": 0.2}
LIMITS = {"v_max_translation": 0.5, "a_max_translation": 2.0}

CASES = {
    # name: (FMU, robots, reals, booleans, reference parameters)
    "holonomic": ("ThreeRoverPlant", 3, {**THREE_C0, **MISMATCH, "v_max_rotation": 0.4},
                  {"inner_loop_nominal": True},
                  dict(m=[1.0, 1.6, 1.0], m_nom=[1.0, 1.0, 0.8], inertia=[0.2, 0.1, 0.1], b=0.2,
                       b_nom=0.1, nominal=True, v_max=(0.0, 0.4))),
    "holonomic-limits": ("ThreeRoverPlant", 3, {**THREE_C0, **LIMITS}, {},
                         dict(v_max=(0.5, 0.0), a_max=(2.0, 0.0))),
    "differential": ("ThreeRoverPlant", 3, {**THREE_C0, **MISMATCH, "control_point_offset": 0.2},
                     {"inner_loop_nominal": True, "differential_drive": True},
                     dict(m=[1.0, 1.6, 1.0], m_nom=[1.0, 1.0, 0.8], inertia=[0.2, 0.1, 0.1], b=0.2,
                          b_nom=0.1, nominal=True, differential=True, offset=0.2)),
    "differential-limits": ("ThreeRoverPlant", 3, {**THREE_C0, **LIMITS},
                            {"differential_drive": True},
                            dict(v_max=(0.5, 0.0), a_max=(2.0, 0.0), differential=True)),
    "two-differential": ("TwoRoverDrivePlant", 2, {"c0.d": 1.5, "c0.theta_c": -0.3},
                         {"differential_drive": True}, dict(differential=True)),
}

# Agreement bounds on max |r_FMU - r_ref| over the run (the velocities within 100 times that),
# about ten times what was measured (2026-12-21: 9e-16, 3e-14, 2e-14, 2e-13, 4e-14): the
# holonomic channels are the same closed form as expm, the rest is DOP853 at 1e-13 against
# the plant's exact channels and RK4 headings. With limits it was 7e-12 while the RK4 substeps
# ran across the kink where an acceleration limit releases; the step is now cut there.
TOL_R = {"holonomic": 1e-14, "holonomic-limits": 1e-12, "differential": 1e-12,
         "differential-limits": 2e-12, "two-differential": 1e-12}


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("case", list(CASES))
def test_the_plant_fmu_agrees_with_the_numpy_model(case, version):
    name, n, reals, bools, ref = CASES[case]
    r, v, c = run_fmu(name, version, reals, bools, n)
    if n == 3:
        c0 = [reals[f"c0.{k}"] for k in cluster3.NAMES_C]
        r0 = cluster3.inverse(np.array(c0))
    else:
        d, thc = reals["c0.d"], reals["c0.theta_c"]
        r0 = np.array([d * np.cos(thc), d * np.sin(thc), thc, -d * np.cos(thc), -d * np.sin(thc), thc])
    r_ref, v_ref = simulate(Rovers(n=n, **ref), r0, commands(n), H)
    err_r, err_v = np.max(np.abs(r - r_ref)), np.max(np.abs(v - v_ref))
    print(f"{case} FMI {version}: max |r - ref| = {err_r:.2e}, max |v - ref| = {err_v:.2e}")
    assert err_r < TOL_R[case] and err_v < 100 * TOL_R[case], (err_r, err_v)
    if n == 3:
        c_ref = np.array([cluster3.forward(x) for x in r])
        dc = c - c_ref
        dc[:, cluster3.ANGLE_C] = cluster3.wrap(dc[:, cluster3.ANGLE_C])
        assert np.max(np.abs(dc)) < 1e-12


@pytest.mark.parametrize("name", ["ThreeRoverPlant", "ThreeRoverPlant-fmi3",
                                  "TwoRoverDrivePlant", "TwoRoverDrivePlant-fmi3"])
def test_fmpy_validation_finds_no_problem(name):
    assert validate_fmu(str(fmu_path(name))) == []
