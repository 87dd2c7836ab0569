"""Reading an SSP 1.0 package (``.ssp``, an unpacked folder, or an ``.ssd``) into what the master
runs, as the Rust reader does (``src/cosim/ssp/read.rs``): the components and their FMUs, and a
Scenario with no signals, the SSD's explicit connections (no connection by name), parameter
values keyed ``Component.name``, the default experiment's start and stop time and the step of the
OSP annotation (``com.opensimulationplatform`` / ``osp:FixedStepAlgorithm baseStepSize``).
Elements are matched by namespace, not prefix; graphics and foreign annotations are ignored;
anything else this master cannot honour is an error naming the element."""

from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from .scenario import Scenario, ScenarioError

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"
OSP_ANNOTATION = "com.opensimulationplatform"
IGNORED = {"Annotations", "ElementGeometry", "SystemGeometry", "ConnectorGeometry", "ConnectionGeometry", "GraphicalElements", "Units", "MetaData"}
PREFIX = {SSD: "ssd:", SSC: "ssc:", SSV: "ssv:", OSP: "osp:"}


class SspError(ValueError):
    """An SSD this master cannot run, with the element named."""


def _split(tag: str) -> tuple[str, str]:
    if tag.startswith("{"):
        ns, name = tag[1:].split("}", 1)
        return ns, name
    return "", tag


def _label(e) -> str:
    ns, name = _split(e.tag)
    return f"<{PREFIX.get(ns, '')}{name}>"


def _is(e, ns: str, name: str) -> bool:
    return _split(e.tag) == (ns, name)


def _ignorable(e) -> bool:
    ns, name = _split(e.tag)
    return ns == SSD and name in IGNORED


def _need(e, key: str) -> str:
    v = e.get(key)
    if v is None:
        raise SspError(f"{_label(e)} needs the attribute '{key}'")
    return v


def _number(e, key: str) -> float:
    v = _need(e, key)
    try:
        x = float(v)
    except ValueError:
        x = math.nan
    if not math.isfinite(x):
        raise SspError(f'{_label(e)} {key}="{v}" is not a finite number')
    return x


def _unsupported(e, within: str) -> SspError:
    return SspError(f"{_label(e)} in {within} is not supported by this master")


class SspSystem:
    def __init__(self, components, scenario, tmp):
        self.components: list[tuple[str, Path]] = components
        self.scenario: Scenario = scenario
        self._tmp = tmp  # keeps an unpacked package alive


def read_ssp(path: str | Path) -> SspSystem:
    path = Path(path)
    tmp = None
    if path.is_dir():
        ssd = path / "SystemStructure.ssd"
    elif path.suffix == ".ssd":
        ssd = path
    else:
        if not path.is_file():
            raise FileNotFoundError(f"no SSP package at {path}")
        tmp = tempfile.TemporaryDirectory(prefix="clpv-ssp-")
        try:
            with zipfile.ZipFile(path) as z:
                z.extractall(tmp.name)
        except zipfile.BadZipFile as e:
            raise SspError(f"{path} is not an SSP package (not a zip archive: {e})") from None
        ssd = Path(tmp.name) / "SystemStructure.ssd"
    if not ssd.is_file():
        raise SspError(f"{path}: no SystemStructure.ssd")
    try:
        components, scenario = _interpret(ET.parse(ssd).getroot(), ssd.parent)
    except (SspError, ScenarioError) as e:
        raise SspError(f"{path}: {e}") from None
    except ET.ParseError as e:
        raise SspError(f"{path}: XML: {e}") from None
    return SspSystem(components, scenario, tmp)


def _interpret(root, base: Path):
    if not _is(root, SSD, "SystemStructureDescription"):
        raise SspError(f"the root element is {_label(root)}, not <ssd:SystemStructureDescription> of SSP 1.0")
    if _need(root, "version") != "1.0":
        raise SspError(f'<ssd:SystemStructureDescription version="{root.get("version")}">: only SSP 1.0 is supported')
    system, start, stop, step = None, 0.0, None, None
    for c in root:
        if _is(c, SSD, "System"):
            system = c
        elif _is(c, SSD, "DefaultExperiment"):
            if c.get("startTime") is not None:
                start = _number(c, "startTime")
            if c.get("stopTime") is not None:
                stop = _number(c, "stopTime")
            step = _step(c)
        elif not _ignorable(c):
            raise _unsupported(c, "<ssd:SystemStructureDescription>")
    if system is None:
        raise SspError("no <ssd:System>")
    components, connectors, parameters, connections = [], {}, {}, []
    for c in system:
        if _is(c, SSD, "Elements"):
            for el in c:
                if _is(el, SSD, "Component"):
                    name, fmu, conns = _component(el, base, parameters)
                    if name in connectors:
                        raise SspError(f"two components are named '{name}'")
                    connectors[name] = conns
                    components.append((name, fmu))
                elif _is(el, SSD, "System"):
                    raise SspError("a nested <ssd:System> (a subsystem) is not supported by this master: flatten the system")
                elif not _ignorable(el):
                    raise _unsupported(el, "<ssd:Elements>")
        elif _is(c, SSD, "Connections"):
            for k in c:
                if _is(k, SSD, "Connection"):
                    connections.append(_connection(k, connectors))
                elif not _ignorable(k):
                    raise _unsupported(k, "<ssd:Connections>")
        elif _is(c, SSD, "Connectors") and len(c):
            raise SspError("<ssd:Connectors> on the system (an open system with external inputs or outputs) is not supported: every input must be connected inside")
        elif _is(c, SSD, "ParameterBindings") and len(c):
            raise SspError("<ssd:ParameterBindings> on the system is not supported: bind parameter values to each <ssd:Component>")
        elif not (_ignorable(c) or _is(c, SSD, "Connectors") or _is(c, SSD, "ParameterBindings")):
            raise _unsupported(c, "<ssd:System>")
    if not components:
        raise SspError("the system has no <ssd:Component>")
    if stop is None:
        raise SspError("<ssd:DefaultExperiment stopTime=...> is needed: SSP gives this master no other stop time")
    if step is None:
        raise SspError(f'no communication step: add <ssc:Annotation type="{OSP_ANNOTATION}"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="..."/></osp:Algorithm></ssc:Annotation> to <ssd:DefaultExperiment>\'s <ssd:Annotations>')
    sc = Scenario(name=_need(system, "name"), stop_time=stop, start_time=start, step=step, parameters=parameters, connections=connections, auto_connect=False)
    sc.validate()
    return components, sc


def _step(de):
    step = None
    for a in de:
        if not _is(a, SSD, "Annotations"):
            raise _unsupported(a, "<ssd:DefaultExperiment>")
        for ann in a:
            if not (_is(ann, SSC, "Annotation") and ann.get("type") == OSP_ANNOTATION):
                continue
            for alg in ann:
                if _is(alg, OSP, "Algorithm"):
                    for f in alg:
                        if not _is(f, OSP, "FixedStepAlgorithm"):
                            raise SspError(f"{_label(f)}: only a fixed-step algorithm is supported")
                        h = _number(f, "baseStepSize")
                        if not h > 0:
                            raise SspError(f"{_label(f)} baseStepSize must be > 0")
                        step = h
    return step


def _component(el, base: Path, parameters: dict):
    name = _need(el, "name")
    at = f'<ssd:Component name="{name}">'
    t = el.get("type")
    if t is not None and t != "application/x-fmu-sharedlibrary":
        raise SspError(f'{at}: type "{t}" is not an FMU (application/x-fmu-sharedlibrary)')
    impl = el.get("implementation")
    if impl is not None and impl not in ("CoSimulation", "any"):
        raise SspError(f'{at}: implementation "{impl}": this master runs co-simulation FMUs only')
    source = el.get("source")
    if source is None:
        raise SspError(f"{at}: {_label(el)} needs the attribute 'source'")
    if "://" in source and not source.startswith("file://"):
        raise SspError(f'{at}: source "{source}": only files inside the package are supported')
    fmu = base / source.removeprefix("file://")
    if not fmu.is_file():
        raise SspError(f'{at}: source "{source}" is not in the package ({fmu})')
    conns = {}
    for c in el:
        if _is(c, SSD, "Connectors"):
            for k in c:
                if _is(k, SSD, "Connector"):
                    conns[_need(k, "name")] = _need(k, "kind")
                elif not _ignorable(k):
                    raise _unsupported(k, at)
        elif _is(c, SSD, "ParameterBindings"):
            for b in c:
                if _is(b, SSD, "ParameterBinding"):
                    _binding(b, name, at, base, parameters)
                elif not _ignorable(b):
                    raise _unsupported(b, at)
        elif not _ignorable(c):
            raise _unsupported(c, at)
    return name, fmu, conns


def _binding(b, component: str, at: str, base: Path, parameters: dict):
    t = b.get("type")
    if t is not None and t != "application/x-ssp-parameter-set":
        raise SspError(f'{at}: <ssd:ParameterBinding type="{t}"> is not an SSP parameter set')
    prefix = b.get("prefix", "")
    sets = []
    src = b.get("source")
    if src is not None:
        try:
            sets.append(ET.parse(base / src).getroot())
        except OSError as e:
            raise SspError(f'{at}: parameter binding source "{src}": {e}') from None
    for c in b:
        if _is(c, SSD, "ParameterValues"):
            sets.extend(list(c))
        elif _is(c, SSD, "ParameterMapping"):
            raise SspError(f"{at}: <ssd:ParameterMapping> is not supported by this master (name the parameters as the FMU does)")
        elif not _ignorable(c):
            raise _unsupported(c, at)
    for s in sets:
        if not _is(s, SSV, "ParameterSet"):
            raise SspError(f"{at}: a parameter binding holds {_label(s)}, not <ssv:ParameterSet>")
        for ps in s:
            if _is(ps, SSV, "Parameters"):
                for p in ps:
                    if not _is(p, SSV, "Parameter"):
                        raise _unsupported(p, "<ssv:Parameters>")
                    pname = _need(p, "name")
                    parameters[f"{component}.{prefix}{pname}"] = _value(p, pname)
            elif _split(ps.tag) not in ((SSV, "Annotations"), (SSV, "Units"), (SSV, "Enumerations")):
                raise _unsupported(ps, "<ssv:ParameterSet>")


def _value(p, name: str):
    at = f'<ssv:Parameter name="{name}">'
    vals = [c for c in p if _split(c.tag)[0] == SSV and _split(c.tag)[1] != "Annotations"]
    if not vals:
        raise SspError(f"{at} has no value element")
    v = vals[0]
    kind = _split(v.tag)[1]
    raw = v.get("value")
    if raw is None:
        raise SspError(f"{at}: {_label(v)} needs the attribute 'value'")
    if kind == "Real":
        return _number(v, "value")
    if kind == "Integer":
        try:
            return int(raw.strip())
        except ValueError:
            raise SspError(f'{at}: <ssv:Integer value="{raw}"> is not an integer') from None
    if kind == "Boolean":
        if raw.strip() in ("true", "1"):
            return True
        if raw.strip() in ("false", "0"):
            return False
        raise SspError(f'{at}: <ssv:Boolean value="{raw}"> is not true or false')
    if kind == "String":
        return raw
    raise SspError(f"{at}: {_label(v)} values are not supported by this master")


def _connection(k, connectors: dict):
    for c in k:
        if not _ignorable(c):
            raise SspError(f"{_label(c)} on a connection (a transformation) is not supported by this master")

    def end(el, conn):
        e = k.get(el)
        if e is None:
            raise SspError(f"<ssd:Connection> without {el}: a connection to the system's own connectors is not supported")
        c = _need(k, conn)
        if e not in connectors:
            raise SspError(f'<ssd:Connection {el}="{e}">: no component of that name')
        if c not in connectors[e]:
            raise SspError(f'<ssd:Connection {el}="{e}" {conn}="{c}">: {e} declares no connector \'{c}\'')
        return f"{e}.{c}"

    return (end("startElement", "startConnector"), end("endElement", "endConnector"))
