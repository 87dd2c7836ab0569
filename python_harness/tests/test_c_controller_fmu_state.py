"""Issue 24: the PI controller's C build has the Rust build's FMU state: after the same steps with the
rovers' limits on (so the last applied command and the back-calculated integrator are part of the
state) both serialise the same bytes, and each restores the other's blob and goes on exactly as the
other does (fmi2DeSerializeFMUstate + fmi2SetFMUstate); a corrupted blob is refused by the C build.
The closed loop through the C master with a state save/serialise/restore half-way gives the same
outputs as without it."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

import c_controller as cc
import c_plant

H = 1e-3


class Controller:
    def __init__(self, folder, name, parameters):
        md = read_model_description(str(folder))
        self.vars = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(folder), modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.setReal([self.vars[k] for k in parameters], list(parameters.values()))
        self.fmu.exitInitializationMode()
        self.u = [self.vars[f"c_ref.{n}"] for n in cc.CLUSTER] + [self.vars[f"c.{n}"] for n in cc.CLUSTER]
        self.y = [self.vars[n] for n in cc.CONTROLLER_OUTPUTS]

    def step(self, k, inputs):
        self.fmu.setReal(self.u, inputs)
        y = self.fmu.getReal(self.y)
        self.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        return y

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:  # an instance a test put into the Error state: terminate is refused
            pass
        self.fmu.freeInstance()


def inputs(k: int) -> list[float]:
    """A reference far from a measured formation that moves and turns: the limits bite."""
    t = k * H
    return [0.0, 0.0, 1.5, 5.0, 0.0, 0.0, 0.3 * t, -0.2 * t, math.sin(t), 1.0 + t, 0.1 * math.cos(3 * t), -0.05]


@pytest.fixture(scope="module")
def folders(tmp_path_factory, tool, controller_fmus):
    tmp = tmp_path_factory.mktemp("c_ctrl_state")
    lib = cc.c_build(tool, "x86_64-linux", tmp / "ClusterLpv_PI.so")
    c = cc.with_binary(controller_fmus["PI"], lib, tmp / "c.fmu")
    return cc.unzip(controller_fmus["PI"], tmp / "rust"), cc.unzip(c, tmp / "c")


def test_serialised_states_are_interchangeable(folders):
    rust, c = (Controller(f, n, cc.LIMIT_VALUES) for f, n in zip(folders, ("rust", "c")))
    try:
        for k in range(300):
            ys = [p.step(k, inputs(k)) for p in (rust, c)]
        assert ys[0] == ys[1]
        assert min(ys[0][-2:]) < 1.0, "the limits bite (a command part was scaled)"
        blobs = []
        for p in (rust, c):
            s = p.fmu.getFMUstate()
            blobs.append(bytes(p.fmu.serializeFMUstate(s)))
            p.fmu.freeFMUstate(s)
        assert blobs[0] == blobs[1], f"the blobs differ ({len(blobs[0])} and {len(blobs[1])} bytes)"
        for p, blob in ((rust, blobs[1]), (c, blobs[0])):
            s = p.fmu.deSerializeFMUstate(blob)
            p.fmu.setFMUstate(s)
            p.fmu.freeFMUstate(s)
        out = [[], []]
        for k in range(300, 600):
            for i, p in enumerate((rust, c)):
                out[i].append(p.step(k, inputs(k)))
        assert np.array_equal(np.array(out[0]), np.array(out[1]))
        bad = bytearray(blobs[1])
        bad[40] ^= 1
        with pytest.raises(Exception):
            c.fmu.deSerializeFMUstate(bytes(bad))
    finally:
        rust.close()
        c.close()


def test_a_state_round_trip_in_the_loop_changes_nothing(tool, plant, controller_fmus, tmp_path):
    headers = cc.c_sources(tool, tmp_path / "sources")
    vrs = cc.write_loop_vrs(plant, controller_fmus["PI"], tmp_path / "vrs")
    master = cc.build_loop_master(headers, "x86_64-linux-gnu.2.17", tmp_path / "loop")
    libs = [str(c_plant.c_build(tool, "x86_64-linux", tmp_path / "plant.so")),
            str(cc.c_build(tool, "x86_64-linux", tmp_path / "pi.so"))]
    plain = cc.run_loop([str(master), str(vrs), *libs, "4000", "limits"])
    with_state = cc.run_loop([str(master), str(vrs), *libs, "4000", "limits,state"])
    assert np.array_equal(plain, with_state)
