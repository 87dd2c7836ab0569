"""Issue 24: the controllers' C builds have the Rust build's FMU state.

- PI: after the same steps with the rovers' limits on (so the last applied command and the
  back-calculated integrator are part of the state) both serialise the same bytes, and each
  restores the other's blob and goes on exactly as the other does (fmi2DeSerializeFMUstate +
  fmi2SetFMUstate); a corrupted blob is refused by the C build.
- The any-heading LPV law (ClusterLpv_LPV2_any_heading, no limits: its C build has none): after
  initialisation both serialise the same bytes; after 300 steps with rho moving (x_K, the
  scheduled rho and each part's step record in the state) each restores the other's blob,
  serialises it back byte for byte (nothing of it lost or reinterpreted) and goes on as the other
  does from that state to within 1e-11 of each output's largest magnitude: not bit for bit, as the
  shipped Rust FMU binary rounds the LPV step differently from the C build by about 1e-14
  (docs/c-sources.md, test_c_lpv_controller_agrees.py); a corrupted blob is refused.
- The closed loop through the C master with a state save/serialise/restore half-way gives the
  same outputs as without it, for both."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

import c_controller as cc
import c_plant

H = 1e-3
PI_INPUTS = [f"c_ref.{n}" for n in cc.CLUSTER] + [f"c.{n}" for n in cc.CLUSTER]
LPV_INPUTS = PI_INPUTS + [f"v.{n}" for n in cc.ROBOT]
LPV_TARGET = 1e-11  # the Rust FMU binary's rounding of the LPV step: see the docstring


class Controller:
    def __init__(self, folder, name, parameters, measured=None):
        md = read_model_description(str(folder))
        self.vars = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(folder), modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.setReal([self.vars[k] for k in parameters], list(parameters.values()))
        self.fmu.exitInitializationMode()
        self.u = [self.vars[n] for n in (measured or PI_INPUTS)]
        self.y = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]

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


def lpv_inputs(k: int) -> list[float]:
    """inputs(k) and robot velocities whose heading rate moves (rho re-scheduled)."""
    t = k * H
    return inputs(k) + [0.2 * math.sin(5 * t), 0.5 * math.cos(2 * t), 0.1, -0.2 * math.sin(5 * t), -0.5 * math.cos(2 * t), -0.1]


@pytest.fixture(scope="module")
def libs(tmp_path_factory, tool):
    """The C builds (x86-64 Linux, zig) of the plant and, built once each, of the controllers."""
    tmp = tmp_path_factory.mktemp("c_ctrl_state")
    build = cc.builds_per_controller(tool, tmp, ["x86_64-linux"])

    def get(name):
        return build(name)[0]

    get.plant = c_plant.c_build(tool, "x86_64-linux", tmp / "plant.so")
    get.tmp = tmp
    return get


@pytest.fixture(scope="module")
def folders(libs, controller_fmus):
    """Per controller, the Rust FMU and the FMU with the C build as its linux64 library, extracted."""
    made = {}

    def get(name):
        if name not in made:
            c = cc.with_binary(controller_fmus[name], libs(name), libs.tmp / f"c_{name}.fmu")
            made[name] = (cc.unzip(controller_fmus[name], libs.tmp / f"rust_{name}"), cc.unzip(c, libs.tmp / f"c_{name}"))
        return made[name]

    return get


def blob(p: Controller) -> bytes:
    s = p.fmu.getFMUstate()
    b = bytes(p.fmu.serializeFMUstate(s))
    p.fmu.freeFMUstate(s)
    return b


def restore(p: Controller, b: bytes) -> None:
    s = p.fmu.deSerializeFMUstate(b)
    p.fmu.setFMUstate(s)
    p.fmu.freeFMUstate(s)


def refuses_a_flipped_bit(p: Controller, b: bytes) -> None:
    bad = bytearray(b)
    bad[40] ^= 1
    with pytest.raises(Exception):
        p.fmu.deSerializeFMUstate(bytes(bad))


def test_serialised_states_are_interchangeable(folders):
    rust, c = (Controller(f, n, cc.LIMIT_VALUES) for f, n in zip(folders("PI"), ("rust", "c")))
    try:
        for k in range(300):
            ys = [p.step(k, inputs(k)) for p in (rust, c)]
        assert ys[0] == ys[1]
        assert min(ys[0][-2:]) < 1.0, "the limits bite (a command part was scaled)"
        blobs = [blob(p) for p in (rust, c)]
        assert blobs[0] == blobs[1], f"the blobs differ ({len(blobs[0])} and {len(blobs[1])} bytes)"
        for p, b in ((rust, blobs[1]), (c, blobs[0])):
            restore(p, b)
        out = [[], []]
        for k in range(300, 600):
            for i, p in enumerate((rust, c)):
                out[i].append(p.step(k, inputs(k)))
        assert np.array_equal(np.array(out[0]), np.array(out[1]))
        refuses_a_flipped_bit(c, blobs[1])
    finally:
        rust.close()
        c.close()


def test_lpv_serialised_states_are_interchangeable(folders):
    rust, c = (Controller(f, n, {}, LPV_INPUTS) for f, n in zip(folders("LPV2_any_heading"), ("rust", "c")))
    try:
        for p in (rust, c):
            p.fmu.setReal(p.u, lpv_inputs(0))
        first = [blob(p) for p in (rust, c)]
        assert first[0] == first[1], f"after initialisation the blobs differ ({len(first[0])} and {len(first[1])} bytes)"
        rho = []
        for k in range(300):
            for p in (rust, c):
                p.step(k, lpv_inputs(k))
            rho.append(c.fmu.getReal([c.vars["rho_omega"]])[0])
        assert np.ptp(rho) > 0.01, "rho moves (the law is re-scheduled)"
        blobs = [blob(p) for p in (rust, c)]
        assert len(blobs[0]) == len(blobs[1])
        # each holds the other's state whole: restored, it serialises the other's bytes, the
        # scheduled rho included (the Rust runtime once forgot it on a restore:
        # tests/controller_state_keeps_its_schedule.rs)
        restore(c, blobs[0])
        assert blob(c) == blobs[0], "the C build restored from the Rust blob serialises other bytes"
        restore(rust, blobs[1])
        assert blob(rust) == blobs[1], "the Rust FMU restored from the C blob serialises other bytes"
        # and goes on from it as the other does from its own
        out = {}
        for i, p in enumerate((rust, c)):
            out[i] = np.array([p.step(k, lpv_inputs(k)) for k in range(300, 600)])
            restore(p, blobs[i])
            out[i + 2] = np.array([p.step(k, lpv_inputs(k)) for k in range(300, 600)])
        scale = np.abs(out[2]).max(axis=0)
        for a, b in ((out[0], out[3]), (out[1], out[2])):  # the same state, the other build
            d = np.abs(a - b).max(axis=0)
            rel = float(np.where(scale > 0, d / np.where(scale > 0, scale, 1.0), d).max())
            print(json.dumps({"lpv_continuation_other_build_relative_to_scale": rel}))
            assert rel <= LPV_TARGET
        refuses_a_flipped_bit(c, blobs[1])
    finally:
        rust.close()
        c.close()


# controller: master flags (the LPV C build has no limits)
LOOP_FLAGS = {"PI": "limits", "LPV2_any_heading": "-"}


@pytest.mark.parametrize("name", list(LOOP_FLAGS))
def test_a_state_round_trip_in_the_loop_changes_nothing(name, tool, libs, plant, controller_fmus, tmp_path):
    headers = cc.c_sources(tool, tmp_path / "sources")
    vrs = str(cc.write_loop_vrs(plant, controller_fmus[name], tmp_path / "vrs"))
    master = cc.build_loop_master(headers, "x86_64-linux-gnu.2.17", tmp_path / "loop")
    loop = [str(master), vrs, str(libs.plant), str(libs(name)), "4000" if name == "PI" else "3000"]
    flags = LOOP_FLAGS[name]
    plain = cc.run_loop([*loop, flags])
    with_state = cc.run_loop([*loop, flags.replace("-", "") + ",state"])
    assert np.array_equal(plain, with_state)
