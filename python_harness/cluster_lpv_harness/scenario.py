"""Scenario files (TOML), the same ones the Rust master reads (format: ``docs/scenario-file.md``):
signals driving inputs by name, parameters by name (Real, Integer, Boolean or String, as the FMU
declares them), optional explicit connections, a fixed communication step. The messages for bad
input are the Rust reader's."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path


class ScenarioError(ValueError):
    """A scenario file that cannot be used, with the field named."""


EVENT_TOLERANCE = 1e-9


def reached(t: float, te: float) -> bool:
    """Whether time t has reached the event at te."""
    return t >= te - EVENT_TOLERANCE * max(1.0, abs(te))


@dataclass(frozen=True)
class Signal:
    kind: str  # constant, step, pulses, ramp
    args: dict

    def at(self, t: float) -> float:
        """The value at t; an event counts as reached EVENT_TOLERANCE * max(1, |t_event|) before
        it (as the Rust reader: computed and accumulated times differ in the last bits)."""
        a = self.args
        if self.kind == "constant":
            return a["value"]
        if self.kind == "step":
            return a["to"] if reached(t, a["t"]) else a["from"]
        if self.kind == "pulses":
            on = any(reached(t, s) and not reached(t, s + a["width"]) for s in a["start"])
            return a["high"] if on else a["low"]
        if self.kind == "ramp":
            if t <= a["t0"]:
                return a["from"]
            if t >= a["t1"]:
                return a["to"]
            return a["from"] + (a["to"] - a["from"]) * (t - a["t0"]) / (a["t1"] - a["t0"])
        raise AssertionError(self.kind)

    def events(self) -> list[float]:
        a = self.args
        return {
            "constant": lambda: [],
            "step": lambda: [a["t"]],
            "pulses": lambda: [x for s in a["start"] for x in (s, s + a["width"])],
            "ramp": lambda: [a["t0"], a["t1"]],
        }[self.kind]()


_ORDER = {
    "step": ["t", "from", "to"],
    "pulses": ["start", "width", "low", "high"],
    "ramp": ["t0", "t1", "from", "to"],
}
_FIELDS = {k: set(v) for k, v in _ORDER.items()}


_KINDS = " | ".join(_FIELDS)


def _toml(x) -> str:
    """A value as TOML (and the Rust reader's messages) write it."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, str):
        return '"' + x.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(x, list):
        return "[" + ", ".join(_toml(y) for y in x) + "]"
    if isinstance(x, dict):
        return "{ " + ", ".join(f"{k} = {_toml(v)}" for k, v in x.items()) + " }"
    return repr(x)


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _signal(name: str, v) -> Signal:
    where = f'signals."{name}"'
    if _is_number(v):
        if not math.isfinite(v):
            raise ScenarioError(f"{where}.value = {v} must be finite")
        return Signal("constant", {"value": float(v)})
    if not isinstance(v, dict):
        raise ScenarioError(f"{where} = {_toml(v)}: a signal is a number or a table {{ kind = {_KINDS}, ... }}")
    if "kind" not in v:
        raise ScenarioError(f"{where}: missing field 'kind' ({_KINDS})")
    kind = v["kind"]
    if not isinstance(kind, str):
        raise ScenarioError(f"{where}.kind = {_toml(kind)}: must be one of {_KINDS}")
    if kind not in _FIELDS:
        raise ScenarioError(f'{where}.kind = "{kind}": unknown signal kind (one of {_KINDS})')
    fields = _ORDER[kind]
    for k in v:
        if k != "kind" and k not in _FIELDS[kind]:
            raise ScenarioError(f"{where}.{k}: not a field of a {kind} signal (its fields: {', '.join(fields)})")
    args = {}
    for k in fields:
        if k not in v:
            raise ScenarioError(f"{where}: missing field '{k}' (a {kind} signal needs {', '.join(fields)})")
        x = v[k]
        if k == "start":
            vals = x if isinstance(x, list) else [x]
            for y in vals:
                if not _is_number(y):
                    raise ScenarioError(f"{where}.start: {_toml(y)} is not a number")
            args[k] = [float(y) for y in vals]
        else:
            if not _is_number(x):
                raise ScenarioError(f"{where}.{k} = {_toml(x)}: must be a number")
            args[k] = float(x)
    for k, x in args.items():
        for y in x if isinstance(x, list) else [x]:
            if not math.isfinite(y):
                raise ScenarioError(f"{where}.{k} = {y} must be finite")
    if kind == "pulses" and not args["width"] > 0:
        raise ScenarioError(f"{where}.width = {args['width']} must be positive")
    if kind == "ramp" and not args["t1"] > args["t0"]:
        raise ScenarioError(f"{where}: t1 = {args['t1']} must be after t0 = {args['t0']}")
    return Signal(kind, args)


def _parameter(name: str, v):
    """A parameter value as given: float, int, bool or str (checked against the variable's type
    by the master)."""
    if isinstance(v, bool) or isinstance(v, str):
        return v
    if isinstance(v, int):
        return v
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ScenarioError(f'parameters."{name}" = {v} must be finite')
        return v
    raise ScenarioError(f'parameters."{name}" = {_toml(v)}: a parameter is a number, true/false or a string')


@dataclass
class Scenario:
    name: str
    stop_time: float
    start_time: float = 0.0
    step: float = 1e-3
    description: str = ""
    signals: dict[str, Signal] = field(default_factory=dict)
    parameters: dict[str, float | int | bool | str] = field(default_factory=dict)
    connections: list[tuple[str, str]] = field(default_factory=list)
    auto_connect: bool = True

    @property
    def n_steps(self) -> int:
        return round((self.stop_time - self.start_time) / self.step)

    def time(self, k: int) -> float:
        """Time of communication point k (computed, not accumulated, as the Rust master)."""
        return self.start_time + k * self.step

    def validate(self) -> None:
        if not math.isfinite(self.start_time):
            raise ScenarioError(f"start_time = {self.start_time} must be finite")
        if not (math.isfinite(self.stop_time) and self.stop_time > self.start_time):
            raise ScenarioError(f"stop_time = {self.stop_time} must be after start_time = {self.start_time}")
        if not (math.isfinite(self.step) and self.step > 0):
            raise ScenarioError(f"step = {self.step} must be positive")
        n = (self.stop_time - self.start_time) / self.step
        if abs(n - round(n)) > 1e-6 * max(n, 1.0):
            raise ScenarioError(f"step = {self.step}: the span is not a whole number of steps ({n})")
        for a, b in self.connections:
            for end in (a, b):
                if "." not in end:
                    raise ScenarioError(f"connection end '{end}' must be '<model identifier>.<variable>'")


_TOP = {"name", "description", "start_time", "stop_time", "step", "signals", "parameters", "connections", "auto_connect"}


def parse_scenario(text: str) -> Scenario:
    try:
        d = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"scenario: {e}") from None
    unknown = set(d) - _TOP
    if unknown:
        raise ScenarioError(f"scenario: unknown field(s) {sorted(unknown)} (fields: {', '.join(sorted(_TOP))})")
    for req in ("name", "stop_time"):
        if req not in d:
            raise ScenarioError(f"scenario: missing field '{req}'")
    for k in ("start_time", "stop_time", "step"):
        if k in d and not _is_number(d[k]):
            raise ScenarioError(f"scenario: {k} = {_toml(d[k])} must be a number")
    params = {k: _parameter(k, v) for k, v in d.get("parameters", {}).items()}
    sc = Scenario(
        name=d["name"],
        description=d.get("description", ""),
        start_time=float(d.get("start_time", 0.0)),
        stop_time=float(d["stop_time"]),
        step=float(d.get("step", 1e-3)),
        signals={k: _signal(k, v) for k, v in d.get("signals", {}).items()},
        parameters=params,
        connections=[tuple(c) for c in d.get("connections", [])],
        auto_connect=bool(d.get("auto_connect", True)),
    )
    sc.validate()
    return sc


def load_scenario(path: str | Path) -> Scenario:
    """Reads a scenario file; a bare name that is not a file (``paper``, ``turning``) is a
    scenario shipped with the package."""
    from .fmus import scenario_path

    path = scenario_path(path)
    try:
        return parse_scenario(path.read_text())
    except ScenarioError as e:
        raise ScenarioError(f"{path}: {e}") from None
