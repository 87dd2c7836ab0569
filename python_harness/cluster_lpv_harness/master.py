"""A fixed-step co-simulation master on fmpy's FMU2Slave and FMU3Slave APIs, for any FMI 2.0
and FMI 3.0 co-simulation FMUs (mixed in one system if need be), with the same semantics as the Rust master (`src/cosim/master.rs`), so the two give the
same trace:

- each FMU is named by its model identifier (a repeated one gets ``_2``, ...);
- every output is connected to the input of the same name of every other FMU, unless the
  scenario gives the connection explicitly (``connections = [["A.y", "B.u"]]``);
- signals drive ``"FMU.input"``, or with a bare name every FMU's input of that name;
- at each communication point ``t_k = t0 + k h``: set the scenario's signals, propagate the
  connections, record one row (every ``output_interval``-th point, and the last), step every
  FMU; an FMU that ends the simulation itself (fmi2Discard from fmi2DoStep and
  fmi2GetBooleanStatus(fmi2Terminated) true) ends the run normally, the trace keeping every
  point up to the last completed one (``RunResult.terminated`` says who and when);
- FMI 3.0 FMUs: ``Float64`` is Real and ``Int32`` Integer; the experiment goes to
  fmi3EnterInitializationMode; termination is fmi3DoStep's ``terminateSimulation`` (after
  fmi3Discard the run ends at the step's start; after a completed step, at the point it
  reached, which is recorded); array
  variables (e.g. a controller's ``x0``) are not set or recorded element by element;
- parameters are set in the type of the variable (Real, Integer/Enumeration, Boolean, String); Propagation follows direct feedthrough (the
  FMUs' ``ModelStructure``): links out of an FMU whose outputs depend on its inputs come after
  the links into it, in one ordered pass; FMUs with feedthrough in a loop (an algebraic loop)
  get as many passes as there are FMUs, and the result says so.

The record is a numpy structured array with the columns ``time``, the signals (sorted by name)
and every output of every FMU (qualified ``FMU.name`` only where two FMUs share a name).
Calls go through fmpy's low-level functions with preallocated ctypes arrays, so the master adds
little to fmpy's own cost per call.
"""

from __future__ import annotations

import ctypes
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2Discard,
    fmi2LastSuccessfulTime,
    fmi2Terminated,
    fmi2Boolean,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Integer,
    fmi2Real,
    fmi2ValueReference,
)
from fmpy.fmi1 import calloc, free
from fmpy.fmi3 import (
    FMU3Slave,
    fmi3Boolean,
    fmi3Float64,
    fmi3Int32,
    fmi3LogMessageCallback,
)

from .scenario import Scenario, load_scenario


class HarnessError(RuntimeError):
    """A co-simulation that cannot be set up or run, with the reason."""


@dataclass
class Message:
    time: float
    fmu: str
    status: int
    category: str
    message: str


@dataclass
class Participant:
    name: str
    path: Path
    md: object
    unzipdir: str
    slave: FMU2Slave | FMU3Slave
    variables: dict = field(default_factory=dict)

    @property
    def fmi3(self) -> bool:
        return self.md.fmiVersion.startswith("3.")

    def ctype(self, bt: str):
        return (_CTYPE3 if self.fmi3 else _CTYPE)[bt]

    def getter(self, bt: str):
        """The raw get of a base type as ``f(component, vr, n, values)``."""
        s = self.slave
        if not self.fmi3:
            return {"Real": s.fmi2GetReal, "Integer": s.fmi2GetInteger, "Boolean": s.fmi2GetBoolean}[bt]
        f = {"Real": s.fmi3GetFloat64, "Integer": s.fmi3GetInt32, "Boolean": s.fmi3GetBoolean}[bt]
        return lambda c, vr, n, val: f(c, vr, n, val, n)

    def setter(self, bt: str):
        """The raw set of a base type as ``f(component, vr, n, values)``."""
        s = self.slave
        if not self.fmi3:
            return {"Real": s.fmi2SetReal, "Integer": s.fmi2SetInteger, "Boolean": s.fmi2SetBoolean}[bt]
        f = {"Real": s.fmi3SetFloat64, "Integer": s.fmi3SetInt32, "Boolean": s.fmi3SetBoolean}[bt]
        return lambda c, vr, n, val: f(c, vr, n, val, n)


@dataclass
class Termination:
    """An FMU ended the simulation before the stop time."""

    fmu: str
    time: float
    last_successful_time: float | None


@dataclass
class RunResult:
    trace: np.ndarray
    messages: list[Message]
    connections: list[str]
    algebraic_loop: bool = False
    terminated: Termination | None = None


class _Buffers:
    """Preallocated value-reference and value arrays for one get or set call."""

    def __init__(self, vrs, ctype):
        self.n = len(vrs)
        self.vr = (fmi2ValueReference * self.n)(*vrs)
        self.val = (ctype * self.n)()


_FMI3_KIND = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean", "String": "String"}


def _kind(v) -> str:
    """The variable's type in FMI 2.0 terms (FMI 3.0: Float64 is Real, Int32 Integer; the other
    FMI 3.0 types keep their names and are refused where a transfer would need them)."""
    return _FMI3_KIND.get(v.type, v.type) if v.type not in ("Real", "Integer", "Enumeration") else v.type


def _base_type(v) -> str:
    k = _kind(v)
    return k if k in ("Real", "Integer", "Boolean", "String") else "Integer"


def _is_array(v) -> bool:
    return bool(getattr(v, "dimensions", None))


def load(paths, logging_on: bool = False, names=None) -> list[Participant]:
    """Extracts and describes each FMU; each is named by ``names`` (an SSP component's name) or
    by its model identifier."""
    ps: list[Participant] = []
    for n, p in enumerate(paths):
        p = Path(p)
        if not p.is_file():
            raise FileNotFoundError(f"no FMU at {p}")
        try:
            md = read_model_description(str(p))
        except Exception as e:  # fmpy raises zipfile, XML and its own errors alike
            raise HarnessError(f"{p} is not an FMU ({type(e).__name__}: {e})") from None
        if md.fmiVersion not in ("2.0", "3.0") or md.coSimulation is None:
            raise HarnessError(f"{p}: not an FMI 2.0 or 3.0 co-simulation FMU (fmiVersion {md.fmiVersion})")
        ident = md.coSimulation.modelIdentifier
        base = names[n] if names is not None else ident
        name, k = base, 2
        while any(q.name == name for q in ps):
            name, k = f"{base}_{k}", k + 1
        unzipdir = extract(str(p), unzipdir=tempfile.mkdtemp(prefix="clpv-harness-"))
        kind = FMU3Slave if md.fmiVersion == "3.0" else FMU2Slave
        slave = kind(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=ident, instanceName=name)
        ps.append(Participant(name, p, md, unzipdir, slave, {v.name: v for v in md.modelVariables}))
    return ps


# The FMI logger is variadic, which ctypes callbacks cannot be. fmpy's own proxy
# (fmpy.logging.addLoggerProxy) formats natively but keeps ONE process-wide target: a second
# master, or fmpy.simulate_fmu, would redirect or free it under the other (a segfault). Instead
# each instance gets its own callback, declared with the first variadic argument as a sixth
# parameter: on x86-64 System V the first variadic pointer travels in the same register as a
# sixth fixed argument would, so when the format is exactly "%s" (what our FMUs and most others
# send) the message is read from it; any other format is shown as given, never dereferenced.
_LOGGER6 = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_void_p)
_SIXTH_ARG_IS_FIRST_VARARG = sys.platform.startswith("linux") and __import__("platform").machine() in ("x86_64", "AMD64")


def _instantiate(ps: list[Participant], messages: list[Message], clock: list[float], logging_on: bool):
    keep = []
    for p in ps:
        if p.fmi3:
            # FMI 3.0's logMessage is plain text: no format to interpret
            def log3(env, status, category, message, _p=p):
                messages.append(Message(clock[0], _p.name, status, (category or b"").decode(errors="replace"), (message or b"").decode(errors="replace")))

            try:
                p.slave.instantiate(loggingOn=logging_on, logMessage=log3)
            except Exception as e:
                why = "; ".join(m.message for m in messages if m.fmu == p.name)
                raise HarnessError(f"{p.name}: fmi3InstantiateCoSimulation failed: {e} {why}") from None
            keep.append(p.slave.logMessage)
            continue

        def log(env, instance, status, category, fmt, arg0, _p=p):
            text = (fmt or b"").decode(errors="replace")
            if fmt == b"%s" and _SIXTH_ARG_IS_FIRST_VARARG and arg0:
                text = ctypes.string_at(arg0).decode(errors="replace")
            messages.append(Message(clock[0], _p.name, status, (category or b"").decode(errors="replace"), text))

        fn = _LOGGER6(log)
        cb = fmi2CallbackFunctions()
        cb.logger = ctypes.cast(fn, fmi2CallbackLoggerTYPE)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        keep.append((fn, cb))
        try:
            p.slave.instantiate(callbacks=cb, loggingOn=logging_on)
        except Exception as e:
            why = "; ".join(m.message for m in messages if m.fmu == p.name)
            raise HarnessError(f"{p.name}: fmi2Instantiate failed: {e} {why}") from None
    return keep


def _split_end(end: str, ps: list[Participant]) -> tuple[int, str]:
    for i, p in enumerate(ps):
        if end.startswith(p.name + "."):
            return i, end[len(p.name) + 1 :]
    raise HarnessError(f"connection end '{end}' names no FMU of this run (they are: {', '.join(p.name for p in ps)})")


def _plan(ps: list[Participant], sc: Scenario):
    """Drives, links (grouped per FMU pair and type), parameters and record layout."""
    drives = []  # (participant, vr, input name, signal name)
    for sig in sc.signals:
        targets = [(i, p.variables[sig[len(p.name) + 1:]]) for i, p in enumerate(ps) if sig.startswith(p.name + ".") and sig[len(p.name) + 1:] in p.variables][:1]
        if not targets:
            targets = [(i, p.variables[sig]) for i, p in enumerate(ps) if sig in p.variables]
        if not targets:
            raise HarnessError(f"signal '{sig}' drives no input of any FMU of this run")
        for i, v in targets:
            if v.causality != "input":
                raise HarnessError(f"signal '{sig}': {ps[i].name}.{v.name} is not an input (causality {v.causality})")
            if _kind(v) != "Real" or _is_array(v):
                raise HarnessError(f"signal '{sig}': {ps[i].name}.{v.name} is not a Real input")
            drives.append((i, v.valueReference, v.name, sig))
    driven = {(i, name) for i, _, name, _ in drives}
    pairs = []  # (a, va, b, vb)

    def taken(b, name):
        return (b, name) in driven or any(pb == b and vb.name == name for _, _, pb, vb in pairs)

    for frm, to in sc.connections:
        a, an = _split_end(frm, ps)
        b, bn = _split_end(to, ps)
        va, vb = ps[a].variables.get(an), ps[b].variables.get(bn)
        if va is None:
            raise HarnessError(f"connection {frm} -> {to}: {ps[a].name} has no variable '{an}'")
        if vb is None:
            raise HarnessError(f"connection {frm} -> {to}: {ps[b].name} has no variable '{bn}'")
        if va.causality != "output":
            raise HarnessError(f"connection {frm} -> {to}: '{an}' is not an output (causality {va.causality})")
        if vb.causality != "input":
            raise HarnessError(f"connection {frm} -> {to}: '{bn}' is not an input (causality {vb.causality})")
        if _base_type(va) != _base_type(vb) or _kind(va) == "String" or _is_array(va) or _is_array(vb):
            raise HarnessError(f"connection {frm} -> {to}: incompatible types ({va.type} output to {vb.type} input)")
        if taken(b, bn):
            raise HarnessError(f"connection {frm} -> {to}: {to} is already driven")
        pairs.append((a, va, b, vb))
    if sc.auto_connect:
        for b, pb in enumerate(ps):
            for vb in pb.md.modelVariables:
                if vb.causality != "input" or taken(b, vb.name):
                    continue
                srcs = [a for a, pa in enumerate(ps) if a != b and getattr(pa.variables.get(vb.name), "causality", None) == "output"]
                if len(srcs) > 1:
                    raise HarnessError(
                        f"input {pb.name}.{vb.name} could be connected to the outputs of several FMUs "
                        f"({', '.join(ps[a].name for a in srcs)}): give it in the scenario's connections"
                    )
                if srcs:
                    a = srcs[0]
                    va = ps[a].variables[vb.name]
                    if _base_type(va) != _base_type(vb):
                        raise HarnessError(f"{ps[a].name}.{vb.name} -> {pb.name}.{vb.name}: incompatible types ({va.type} output to {vb.type} input)")
                    pairs.append((a, va, b, vb))
    pairs, loop = _order(ps, pairs)
    links = {}
    names = []
    for a, va, b, vb in pairs:
        key = (a, b, _base_type(va))
        links.setdefault(key, ([], []))
        links[key][0].append(va.valueReference)
        links[key][1].append(vb.valueReference)
        names.append(f"{ps[a].name}.{va.name} -> {ps[b].name}.{vb.name}")
    params = []
    for name, value in sc.parameters.items():
        # "FMU.name" on that FMU, a bare name on every FMU that has it
        targets = []
        for i, p in enumerate(ps):
            if name.startswith(p.name + ".") and name[len(p.name) + 1 :] in p.variables:
                targets = [(i, p.variables[name[len(p.name) + 1 :]])]
                break
        if not targets:
            targets = [(i, p.variables[name]) for i, p in enumerate(ps) if name in p.variables]
        if not targets:
            raise HarnessError(f'parameters."{name}": no FMU of this run has a parameter of that name')
        for i, v in targets:
            p = ps[i]
            if v.causality != "parameter":
                raise HarnessError(f'parameters."{name}": {p.name}.{v.name} is not a parameter (causality {v.causality})')
            if _is_array(v):
                raise HarnessError(f'parameters."{name}": {p.name}.{v.name} is an FMI 3.0 array; scenario parameters are scalars')
            params.append((i, v.valueReference, _kind(v), _setting(name, value, p.name, v)))
    count = {}
    for p in ps:
        for v in p.md.modelVariables:
            if v.causality == "output":
                count[v.name] = count.get(v.name, 0) + 1
    rec = []  # (participant, type, [vr], [column])
    for i, p in enumerate(ps):
        for v in p.md.modelVariables:
            if v.causality != "output" or _kind(v) == "String" or _is_array(v):
                continue
            col = f"{p.name}.{v.name}" if count[v.name] > 1 else v.name
            bt = _base_type(v)
            if rec and rec[-1][0] == i and rec[-1][1] == bt:
                rec[-1][2].append(v.valueReference)
                rec[-1][3].append(col)
            else:
                rec.append((i, bt, [v.valueReference], [col]))
    return drives, links, names, params, rec, loop


def _show(value) -> str:
    """A parameter value as the Rust master prints it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(value)


def _setting(name: str, value, fmu: str, v):
    """The value of ``parameters."name" = value`` for the variable ``v``, in its type."""
    t = _kind(v)
    article = "an" if t[0] in "AEIOU" else "a"

    def wrong(want):
        return HarnessError(f'parameters."{name}" = {_show(value)}: {fmu}.{v.name} is {article} {t} parameter, give {want}')

    if t == "Real":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise wrong("a number")
        return float(value)
    if t in ("Integer", "Enumeration"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise wrong("an integer")
        if not -(2**31) <= value < 2**31:
            raise HarnessError(f'parameters."{name}" = {value}: out of the range of {fmu}.{v.name} (a 32-bit Integer)')
        return value
    if t == "Boolean":
        if not isinstance(value, bool):
            raise wrong("true or false")
        return value
    if not isinstance(value, str):
        raise wrong("a quoted string")
    return value


def _has_feedthrough(md) -> bool:
    inputs = {id(v) for v in md.modelVariables if v.causality == "input"}
    if not inputs:
        return False
    listed = {id(u.variable): u for u in md.outputs}
    for v in md.modelVariables:
        if v.causality != "output":
            continue
        u = listed.get(id(v))
        if u is None or u.dependencies is None or any(id(d) in inputs for d in u.dependencies):
            return True
    return False


def _order(ps, pairs):
    """Links sorted by their source FMU in an order where each FMU with direct feedthrough
    comes after the FMUs feeding it (Kahn); (pairs, algebraic_loop)."""
    n = len(ps)
    ft = [_has_feedthrough(p.md) for p in ps]
    edges = sorted({(a, b) for a, _, b, _ in pairs if ft[b] and a != b})
    indeg = [0] * n
    for _, b in edges:
        indeg[b] += 1
    ready = [i for i in range(n) if indeg[i] == 0]
    order = []
    while ready:
        a = ready.pop()
        order.append(a)
        for x, b in edges:
            if x == a:
                indeg[b] -= 1
                if indeg[b] == 0:
                    ready.append(b)
    if len(order) < n:
        return pairs, True
    rank = {i: k for k, i in enumerate(order)}
    return sorted(pairs, key=lambda p: rank[p[0]]), False


_CTYPE = {"Real": fmi2Real, "Integer": fmi2Integer, "Boolean": fmi2Boolean}
_CTYPE3 = {"Real": fmi3Float64, "Integer": fmi3Int32, "Boolean": fmi3Boolean}


def run(
    paths,
    scenario: Scenario | str | Path | None = None,
    progress: bool = False,
    logging_on: bool = False,
    output_interval: int = 1,
) -> RunResult:
    """Co-simulates the FMUs at `paths` over `scenario` (a Scenario, a TOML path or the name of a
    shipped scenario), recording every `output_interval`-th communication point and the last.
    `paths` may instead be one SSP package (``run("loop.ssp")``): its components, connections,
    parameters and default experiment."""
    if not (isinstance(output_interval, int) and output_interval >= 1):
        raise HarnessError(f"output_interval = {output_interval!r}: record every k-th point with k >= 1")
    names = None
    ssp = None
    if isinstance(paths, (str, Path)):
        # an SSP package: its components, connections, parameters and default experiment
        if scenario is not None:
            raise HarnessError("an SSP package brings its own experiment: give no scenario with it")
        from .ssp import read_ssp

        ssp = read_ssp(paths)
        names = [n for n, _ in ssp.components]
        paths = [p for _, p in ssp.components]
        sc = ssp.scenario
    else:
        if scenario is None:
            raise HarnessError("run(fmus, scenario): a scenario (a Scenario, a path or a shipped name) is needed")
        sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    ps = load(paths, names=names)
    messages: list[Message] = []
    clock = [sc.start_time]
    keep = []  # the callback structures must outlive the instances
    try:
        keep.extend(_instantiate(ps, messages, clock, logging_on))
        drives, links, names, params, rec, loop = _plan(ps, sc)
        # per-participant signal setters, one setReal call each
        sig_names = sorted(sc.signals)
        sig_objs = [sc.signals[s] for s in sig_names]
        per_fmu = {}
        for i, vr, _, s in drives:
            per_fmu.setdefault(i, ([], []))
            per_fmu[i][0].append(vr)
            per_fmu[i][1].append(sig_names.index(s))
        setters = [(ps[i].slave, ps[i].setter("Real"), _Buffers(vrs, fmi2Real), idx) for i, (vrs, idx) in per_fmu.items()]
        link_bufs = []
        for (a, b, bt), (fv, tv) in links.items():
            src, dst = _Buffers(fv, ps[a].ctype(bt)), _Buffers(tv, ps[b].ctype(bt))
            same = ps[a].ctype(bt) is ps[b].ctype(bt)
            if same:
                dst.val = src.val  # the values got are the values set
            link_bufs.append((ps[a].getter(bt), ps[a].slave.component, ps[b].setter(bt), ps[b].slave.component, src, dst, same))
        columns = ["time"] + sig_names + [c for r in rec for c in r[3]]
        rec_bufs = []
        off = 1 + len(sig_names)
        for i, bt, vrs, cols in rec:
            s = ps[i].slave
            get = ps[i].getter(bt)
            buf = _Buffers(vrs, ps[i].ctype(bt))
            view = np.ctypeslib.as_array(buf.val)
            rec_bufs.append((get, s.component, buf, view, off))
            off += len(vrs)
        n = sc.n_steps
        data = np.empty((n // output_interval + 2, len(columns)))
        rows = 0
        passes = max(len(ps), 1) if loop else 1

        def set_signals(t):
            vals = [s.at(t) for s in sig_objs]
            for slave, put, buf, idx in setters:
                for j, k in enumerate(idx):
                    buf.val[j] = vals[k]
                put(slave.component, buf.vr, buf.n, buf.val)
            return vals

        def propagate():
            for _ in range(passes):
                for get, ca, put, cb, src, dst, same in link_bufs:
                    get(ca, src.vr, src.n, src.val)
                    if not same:  # an FMI 2.0 / 3.0 pair of Booleans: int and bool
                        for j in range(src.n):
                            dst.val[j] = src.val[j]
                    put(cb, dst.vr, dst.n, dst.val)

        for i, vr, t, v in params:
            sl = ps[i].slave
            if ps[i].fmi3:
                {"Real": sl.setFloat64, "Integer": sl.setInt32, "Boolean": sl.setBoolean, "String": sl.setString}[t]([vr], [v])
            else:
                {"Real": sl.setReal, "Integer": sl.setInteger, "Enumeration": sl.setInteger, "Boolean": sl.setBoolean, "String": sl.setString}[t]([vr], [v])
        for p in ps:
            if p.fmi3:
                p.slave.enterInitializationMode(startTime=sc.start_time, stopTime=sc.stop_time)
            else:
                p.slave.setupExperiment(startTime=sc.start_time, stopTime=sc.stop_time)
                p.slave.enterInitializationMode()
        set_signals(sc.start_time)
        propagate()
        for p in ps:
            p.slave.exitInitializationMode()

        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n, desc=sc.name, unit="step", file=sys.stderr, mininterval=0.5)
        h = sc.step
        slaves = [p.slave for p in ps]
        terminated = None
        # fmi3DoStep's output arguments, reused every step
        ev, term, early, last3 = fmi3Boolean(), fmi3Boolean(), fmi3Boolean(), fmi3Float64()
        out3 = (ctypes.byref(ev), ctypes.byref(term), ctypes.byref(early), ctypes.byref(last3))
        end_after = None  # an FMI 3.0 step completed and asked to end the run after it

        def record(t, vals):
            nonlocal rows
            row = data[rows]
            row[0] = t
            row[1 : 1 + len(sig_names)] = vals
            for get, comp, buf, view, o in rec_bufs:
                get(comp, buf.vr, buf.n, buf.val)
                row[o : o + buf.n] = view
            rows += 1

        for k in range(n + 1):
            t = sc.time(k)
            clock[0] = t
            vals = set_signals(t)
            propagate()
            if k % output_interval == 0 or k == n:
                record(t, vals)
            if k == n:
                break
            for p, s in zip(ps, slaves):
                if p.fmi3:
                    # as the Rust master: a step not taken (fmi3Discard) with terminateSimulation
                    # ends the run; any other failure is an error
                    term.value = False
                    try:
                        s.fmi3DoStep(s.component, t, h, True, *out3)
                    except FMICallException as e:
                        if e.status == fmi2Discard and term.value:
                            terminated = Termination(p.name, t, last3.value)
                            break
                        why = "; ".join(m.message for m in messages[-5:])
                        if e.status == fmi2Discard:
                            raise HarnessError(
                                f"{p.name} at t = {t}: fmi3DoStep returned fmi3Discard without asking to terminate "
                                "(terminateSimulation is false); a fixed-step master cannot shorten the step"
                            ) from None
                        raise HarnessError(f"fmi3DoStep failed at t = {t}: {e} {why}") from None
                    except Exception as e:
                        why = "; ".join(m.message for m in messages[-5:])
                        raise HarnessError(f"fmi3DoStep failed at t = {t}: {e} {why}") from None
                    if term.value and end_after is None:
                        end_after = Termination(p.name, t + h, last3.value)
                    continue
                try:
                    s.fmi2DoStep(s.component, t, h, 1)
                except FMICallException as e:
                    if e.status == fmi2Discard and s.getBooleanStatus(fmi2Terminated):
                        try:
                            last = s.getRealStatus(fmi2LastSuccessfulTime)
                        except Exception:
                            last = None
                        terminated = Termination(p.name, t, last)
                        break
                    why = "; ".join(m.message for m in messages[-5:])
                    if e.status == fmi2Discard:
                        raise HarnessError(
                            f"{p.name} at t = {t}: fmi2DoStep returned fmi2Discard without asking to terminate "
                            "(fmi2Terminated is false); a fixed-step master cannot shorten the step"
                        ) from None
                    raise HarnessError(f"fmi2DoStep failed at t = {t}: {e} {why}") from None
                except Exception as e:
                    why = "; ".join(m.message for m in messages[-5:])
                    raise HarnessError(f"fmi2DoStep failed at t = {t}: {e} {why}") from None
            if terminated is not None:
                if k % output_interval != 0:
                    record(t, vals)
                break
            if end_after is not None:
                # every FMU took the step; the point it reached is the run's last
                t1 = sc.time(k + 1)
                clock[0] = t1
                vals = set_signals(t1)
                propagate()
                record(t1, vals)
                terminated = end_after
                break
            if bar is not None and k % 250 == 0:
                bar.update(250 if k + 250 <= n else n - k)
        if bar is not None:
            bar.close()
        for p in ps:
            p.slave.terminate()
        data = data[:rows]
        trace = np.empty(rows, dtype=[(c, "f8") for c in columns])
        for j, c in enumerate(columns):
            trace[c] = data[:, j]
        return RunResult(trace, messages, names, loop, terminated)
    finally:
        for p in ps:
            try:
                p.slave.freeInstance()
            except Exception:
                pass
            shutil.rmtree(p.unzipdir, ignore_errors=True)
