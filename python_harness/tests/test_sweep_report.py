"""A study's report: the one-screen table counts stable and tracking cases per controller as
defined (stable: ran, did not diverge; tracks: stable with end errors within 5 deg and
0.25 m), lists the failing cases, and writes its figures."""

from __future__ import annotations

import numpy as np
import pandas as pd

from cluster_lpv_harness.sweep_report import classify, figures, summary_table, worst_cases


def _df():
    rng = np.random.default_rng(0)
    rows = []
    for c, bad in (("A", 0.0), ("B", 0.5)):
        for i in range(40):
            k = float(rng.uniform(5, 40))
            fails = i < 40 * bad
            rows.append({"case": f"{c}{i}", "controller": c, "factor:parameters.K": k, "factor:parameters.m1": float(rng.uniform(0.5, 2)), "ok": True,
                         "diverged": bool(fails and i % 2 == 0), "end_error_angle_max": 0.5 if fails else 0.01, "end_error_distance_max": 0.01,
                         "rise_max": 1.0, "peak_v_cmd": 5.0, "time_out_of_design": 0.0, "error": "", "terminated_by": "", "wall_s": 0.1})
    return pd.DataFrame(rows)


def test_the_table_counts_as_defined(tmp_path):
    df = _df()
    c = classify(df)
    assert c.groupby("controller")["tracks"].mean().to_dict() == {"A": 1.0, "B": 0.5}
    assert c.groupby("controller")["stable"].mean().to_dict() == {"A": 1.0, "B": 0.75}
    table = summary_table(df)
    line_b = next(l for l in table.splitlines() if l.startswith("B "))
    assert " 75.0%" in line_b and " 50.0%" in line_b, table
    assert "B: 20 of 40 cases do not track" in worst_cases(df)
    written = figures(df, tmp_path)
    assert {p.name for p in written} == {"success_by_factor.png", "success_heatmap.png", "metric_histograms.png"}
    assert all(p.stat().st_size > 5_000 for p in written)
