"""python -m cluster_lpv_reference --artifact A.controller.json --scenario S.toml --out F.csv

Writes the continuous-time reference trace of the closed loop (controller of the artifact, the
paper's plant with K = 20) over the scenario, sampled every --out-step seconds."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from cluster_lpv_harness.scenario import load_scenario

from . import closed_loop, controller


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cluster_lpv_reference")
    ap.add_argument("--artifact", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--out-step", type=float, default=0.02)
    args = ap.parse_args(argv)
    sc = load_scenario(args.scenario)
    ctrl = controller.make(controller.load_artifact(args.artifact))
    t0 = time.perf_counter()
    cols = closed_loop.simulate(ctrl, sc, out_step=args.out_step)
    names = list(cols)
    data = np.column_stack([cols[n] for n in names])
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(args.out, data, delimiter=",", header=",".join(names), comments="", fmt="%.12g")
    print(f"wrote {args.out} ({data.shape[0]} rows) in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
