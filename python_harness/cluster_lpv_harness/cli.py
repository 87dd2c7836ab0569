"""Command line of the harness: `info` lists and validates the built FMUs; `figures` draws the
paper's Figs. 3-8 from co-simulation traces."""

from __future__ import annotations

import argparse
import sys

import fmpy

from .fmus import dist_dir


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cluster-lpv-harness")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("info", help="list the FMUs in the dist folder and validate them")
    fig = sub.add_parser("figures", help="draw the paper's Figs. 3-8 from traces <scenario>_<controller>.csv")
    fig.add_argument("--traces", default="out", help="folder with the trace CSVs (default: out)")
    fig.add_argument("--scenario", default="paper", help="scenario name, the traces' file prefix (default: paper)")
    fig.add_argument("--out", default="out", help="folder for the PNGs (default: out)")
    args = parser.parse_args(argv)
    if args.command == "figures":
        from pathlib import Path

        from .figures import paper_figures
        from .traces import read_trace

        traces = {}
        for name in ["LPV1", "LPV2", "PI"]:
            p = Path(args.traces) / f"{args.scenario}_{name.lower()}.csv"
            try:
                traces[name] = read_trace(p)
            except FileNotFoundError as e:
                print(f"error: {e} (run `cluster-lpv paper` first)", file=sys.stderr)
                return 1
        for p in paper_figures(traces, args.out):
            print(f"wrote {p}")
        return 0
    if args.command == "info":
        fmus = sorted(dist_dir().glob("*.fmu"))
        if not fmus:
            print(f"no FMUs in {dist_dir()}", file=sys.stderr)
            return 1
        from fmpy.validation import validate_fmu

        for f in fmus:
            md = fmpy.read_model_description(str(f))
            problems = validate_fmu(str(f))
            print(f"{f.name}: {md.modelName} {md.guid} "
                  f"{'valid' if not problems else 'PROBLEMS: ' + '; '.join(problems)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
