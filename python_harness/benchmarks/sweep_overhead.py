"""Sweep engine figures, each a ratio measured in one run (absolute times vary 3x between
machines and days):

- per-case overhead of `cluster-lpv batch`: (wall time of one batch process - the sum of the
  cases' own run times, as the Rust master measures them) / cases, as a fraction of one case's
  run (the paper scenario, 25,000 steps);
- Dask scaling: the same study on an embedded LocalCluster of 2 workers against the serial run.

    .venv/bin/python python_harness/benchmarks/sweep_overhead.py --dist dist --tool target/release/cluster-lpv
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
import time
from pathlib import Path

from cluster_lpv_harness.sweep import run_study

STUDY = """
name = "bench"
scenario = "paper"
controllers = ["LPV2_any_heading", "PI"]
[grid]
"parameters.K" = [8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 40.0]
"signals.c_ref.theta_c.width" = [1.5, 2.0, 2.5, 3.0, 4.0, 5.0]
"""


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--dist", default="dist")
    ap.add_argument("--tool", default="target/release/cluster-lpv")
    ap.add_argument("--cases", type=int, default=12)
    a = ap.parse_args()
    scenario = (Path(__file__).resolve().parents[2] / "scenarios/paper.toml").read_text()
    line = json.dumps({"id": "x", "fmus": [f"{a.dist}/ClusterLpv_LPV2_any_heading.fmu", f"{a.dist}/TwoRoverPlant.fmu"], "scenario": scenario})
    t0 = time.perf_counter()
    out = subprocess.run([a.tool, "batch"], input="\n".join([line] * a.cases) + "\n", capture_output=True, text=True, check=True).stdout
    wall = time.perf_counter() - t0
    own = [json.loads(x)["wall_s"] for x in out.splitlines()]
    per_case = sum(own) / len(own)
    overhead = (wall - sum(own)) / len(own)
    print(f"batch of {a.cases} paper-scenario cases: {per_case * 1e3:.1f} ms per case run, overhead {overhead * 1e3:.2f} ms per case = {overhead / per_case * 100:.2f} % of a case")
    with tempfile.TemporaryDirectory() as d:
        study = Path(d) / "bench.toml"
        study.write_text(STUDY)
        t0 = time.perf_counter()
        run_study(study, dist=a.dist, out=Path(d) / "serial", serial=True, progress=False, tool=a.tool)
        serial = time.perf_counter() - t0
        from dask.distributed import Client, LocalCluster

        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
        start = time.perf_counter() - t0
        t0 = time.perf_counter()
        run_study(study, dist=a.dist, out=Path(d) / "dask", scheduler=cluster.scheduler_address, progress=False, tool=a.tool)
        dask = time.perf_counter() - t0
        client.close()
        cluster.close()
    print(f"96-case study: serial {serial:.2f} s, on a running 2-worker LocalCluster {dask:.2f} s: {serial / dask:.2f}x the serial throughput (the cluster's start, {start:.2f} s, apart)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
