"""The Python scenario reader gives the values and events of the shared signal fixture
(tests/fixtures/signals.toml, written by hand from the documented definitions; the Rust reader
is held to the same file, tests/signal_fixture.rs)."""

import tomllib

from cluster_lpv_harness import parse_scenario
from repo import REPO


def test_every_signal_kind_gives_the_fixture_values():
    cases = tomllib.loads((REPO / "tests/fixtures/signals.toml").read_text())["case"]
    assert len(cases) >= 8
    for case in cases:
        sig = case["signal"]
        if isinstance(sig, dict):
            fields = ", ".join(f"{k} = {v!r}".replace("'", '"') for k, v in sig.items())
            text = f"x = {{ {fields} }}"
        else:
            text = f"x = {sig}"
        sc = parse_scenario(f"name = 'fixture'\nstop_time = 1.0\n[signals]\n{text}\n")
        s = sc.signals["x"]
        for t, want in zip(case["times"], case["values"]):
            assert s.at(t) == want, (case["name"], t)
        assert s.events() == case["events"], case["name"]
