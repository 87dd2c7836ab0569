"""Scenario files (TOML), the same ones the Rust master reads (`scenarios/*.toml`; format in
`src/cosim/scenario.rs`): signals driving inputs by name, Real parameters by name, optional
explicit connections, a fixed communication step."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path


class ScenarioError(ValueError):
    """A scenario file that cannot be used, with the field named."""


@dataclass(frozen=True)
class Signal:
    kind: str  # constant, step, pulses, ramp
    args: dict

    def at(self, t: float) -> float:
        a = self.args
        if self.kind == "constant":
            return a["value"]
        if self.kind == "step":
            return a["to"] if t >= a["t"] else a["from"]
        if self.kind == "pulses":
            on = any(s <= t < s + a["width"] for s in a["start"])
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


_FIELDS = {
    "step": {"t", "from", "to"},
    "pulses": {"start", "width", "low", "high"},
    "ramp": {"t0", "t1", "from", "to"},
}


def _signal(name: str, v) -> Signal:
    where = f'signals."{name}"'
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        if not math.isfinite(v):
            raise ScenarioError(f"{where} = {v} must be finite")
        return Signal("constant", {"value": float(v)})
    if not isinstance(v, dict) or "kind" not in v:
        raise ScenarioError(f"{where}: a number or a table with kind = step | pulses | ramp")
    kind = v["kind"]
    if kind not in _FIELDS:
        raise ScenarioError(f"{where}: unknown kind '{kind}' (step, pulses, ramp)")
    keys = set(v) - {"kind"}
    if keys != _FIELDS[kind]:
        raise ScenarioError(f"{where}: kind {kind} takes {sorted(_FIELDS[kind])}, got {sorted(keys)}")
    args = {}
    for k in keys:
        x = v[k]
        vals = x if isinstance(x, list) else [x]
        if not all(isinstance(y, (int, float)) and math.isfinite(y) for y in vals):
            raise ScenarioError(f"{where}.{k} = {x} must be finite numbers")
        args[k] = [float(y) for y in x] if isinstance(x, list) else float(x)
    if kind == "pulses" and not args["width"] > 0:
        raise ScenarioError(f"{where}.width = {args['width']} must be positive")
    if kind == "ramp" and not args["t1"] > args["t0"]:
        raise ScenarioError(f"{where}: t1 = {args['t1']} must be after t0 = {args['t0']}")
    return Signal(kind, args)


@dataclass
class Scenario:
    name: str
    stop_time: float
    start_time: float = 0.0
    step: float = 1e-3
    description: str = ""
    signals: dict[str, Signal] = field(default_factory=dict)
    parameters: dict[str, float] = field(default_factory=dict)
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
        raise ScenarioError(f"scenario: unknown field(s) {sorted(unknown)}")
    for req in ("name", "stop_time"):
        if req not in d:
            raise ScenarioError(f"scenario: missing field '{req}'")
    params = {}
    for k, v in d.get("parameters", {}).items():
        if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)):
            raise ScenarioError(f'parameters."{k}" = {v} must be a finite number')
        params[k] = float(v)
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
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no scenario file at {path}")
    try:
        return parse_scenario(path.read_text())
    except ScenarioError as e:
        raise ScenarioError(f"{path}: {e}") from None
