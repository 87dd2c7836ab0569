"""The FMI 3.0 FMUs (dist/*-fmi3.fmu): fmpy's validation finds nothing, fmpy reads them as the
standard says (the independent variable, arrays), and the closed loops through fmpy's FMU3Slave
equal the FMI 2.0 ones bit for bit, also in mixed FMI 2.0 / 3.0 systems."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from cluster_lpv_harness import fmu_path, run
from conftest import CONTROLLERS

MODELS = ["TwoRoverPlant", "Reference_paper"] + [f"ClusterLpv_{c}" for c in CONTROLLERS]


def fmi3(name: str):
    return fmu_path(f"{name}-fmi3")


@pytest.mark.parametrize("name", MODELS)
def test_validate_fmu_is_clean(name):
    assert validate_fmu(str(fmi3(name))) == []


@pytest.mark.parametrize("name", MODELS)
def test_fmpy_reads_an_fmi3_co_simulation_fmu_with_the_same_interface(name):
    md3 = read_model_description(str(fmi3(name)))
    md2 = read_model_description(str(fmu_path(name)))
    assert md3.fmiVersion == "3.0" and md3.coSimulation is not None and md3.modelExchange is None
    assert md3.guid == md2.guid, "the instantiation token is the FMI 2.0 GUID: one content hash"
    time = [v for v in md3.modelVariables if v.causality == "independent"]
    assert [v.name for v in time] == ["time"]
    vrs = [v.valueReference for v in md3.modelVariables]
    assert len(set(vrs)) == len(vrs), "FMI 3.0 value references are unique"
    # every FMI 2.0 scalar is there, by name or as an element of an array
    names3 = {v.name: v for v in md3.modelVariables}
    for v in md2.modelVariables:
        base = v.name.split("[")[0]
        assert v.name in names3 or (base in names3 and names3[base].dimensions), v.name
        w = names3.get(v.name) or names3[base]
        assert w.causality == v.causality
        assert {"Real": "Float64", "Integer": "Int32"}.get(v.type, v.type) == w.type


def test_the_controller_initial_state_is_one_array():
    md = read_model_description(str(fmi3("ClusterLpv_LPV2")))
    (x0,) = [v for v in md.modelVariables if v.name == "x0"]
    assert x0.type == "Float64" and x0.causality == "parameter"
    assert [int(d.start) for d in x0.dimensions] == [24]
    assert x0.start is not None and len(str(x0.start).split()) == 24


@pytest.mark.parametrize("c", CONTROLLERS)
def test_fmpy_closed_loops_equal_the_fmi2_ones_bit_for_bit(c, fmpy_runs, paper):
    r3 = run([fmi3(f"ClusterLpv_{c}"), fmi3("TwoRoverPlant")], paper)
    r2 = fmpy_runs[c]
    assert r3.trace.dtype.names == r2.trace.dtype.names
    assert len(r3.trace) == len(r2.trace) == 25001
    for k in r2.trace.dtype.names:
        assert np.array_equal(r3.trace[k], r2.trace[k]), k


def test_a_mixed_system_equals_the_fmi2_one(fmpy_runs, paper):
    r = run([fmi3("ClusterLpv_LPV1_any_heading"), fmu_path("TwoRoverPlant")], paper)
    r2 = fmpy_runs["LPV1_any_heading"]
    for k in r2.trace.dtype.names:
        assert np.array_equal(r.trace[k], r2.trace[k]), k
