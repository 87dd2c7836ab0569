"""`cluster-lpv-harness figures` draws any set of controllers, each against the first one
given (or one alone), says what it wrote, and refuses an explicit list whose traces are
missing with a one-line error."""

from __future__ import annotations

import numpy as np

from cluster_lpv_harness.cli import main
from cluster_lpv_harness.figures import CLUSTER, ROBOT
from cluster_lpv_harness.traces import write_trace


def _trace(path, gain):
    t = np.linspace(0.0, 5.0, 51)
    cols = ["time"] + [f"{p}.{c}" for p in ("c_ref", "c", "v_cmd_cluster") for c in CLUSTER] + [f"v_cmd.{r}" for r in ROBOT]
    tr = np.zeros(t.size, dtype=[(c, "f8") for c in cols])
    tr["time"] = t
    tr["c_ref.theta_c"] = np.where(t >= 1.0, np.pi / 2, 0.0)
    tr["c.theta_c"] = np.pi / 2 * (1 - np.exp(-gain * np.maximum(t - 1.0, 0.0)))
    write_trace(tr, path)


def test_any_set_of_controllers_against_the_first(tmp_path, capsys):
    _trace(tmp_path / "paper_mylpv.csv", 2.0)
    _trace(tmp_path / "paper_lpv1.csv", 1.0)
    assert main(["figures", "--traces", str(tmp_path), "--out", str(tmp_path), "--controllers", "MyLPV,LPV1"]) == 0
    out = capsys.readouterr().out
    written = sorted(p.name for p in tmp_path.glob("*.png"))
    assert written == ["fig3_lpv1_vs_mylpv_c.png", "fig4_lpv1_vs_mylpv_v_cmd_cluster.png", "fig5_lpv1_vs_mylpv_v_cmd.png"], written
    for w in written:
        assert f"wrote {tmp_path / w}" in out
    assert all((tmp_path / w).stat().st_size > 10_000 for w in written)


def test_one_controller_alone(tmp_path, capsys):
    _trace(tmp_path / "paper_mylpv.csv", 2.0)
    assert main(["figures", "--traces", str(tmp_path), "--out", str(tmp_path), "--controllers", "MyLPV"]) == 0
    assert sorted(p.name for p in tmp_path.glob("*.png")) == ["fig3_mylpv_c.png", "fig4_mylpv_v_cmd_cluster.png", "fig5_mylpv_v_cmd.png"]


def test_an_explicit_list_with_a_missing_trace_is_refused(tmp_path, capsys):
    _trace(tmp_path / "paper_mylpv.csv", 2.0)
    assert main(["figures", "--traces", str(tmp_path), "--out", str(tmp_path), "--controllers", "MyLPV,Nope"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "paper_nope.csv" in err, err
    assert not list(tmp_path.glob("*.png"))
