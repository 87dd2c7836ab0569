"""Command line of the harness.

- ``info``: list and validate the built FMUs;
- ``cosim``: co-simulate any FMI 2.0 CS FMUs over a scenario file through fmpy, write the CSV;
- ``paper``: the paper's comparison through fmpy (LPV1 vs PI, LPV2 vs PI): traces, the
  step-response table and Figs. 3-8;
- ``figures``: Figs. 3-8 from existing traces (e.g. the native master's), for the paper-window
  and the any-heading designs; with ``--scenario turning``, the turning figure.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import fmpy

from .fmus import REPO, dist_dir


def _info() -> int:
    fmus = sorted(dist_dir().glob("*.fmu"))
    if not fmus:
        print(f"no FMUs in {dist_dir()}", file=sys.stderr)
        return 1
    from fmpy.validation import validate_fmu

    bad = 0
    for f in fmus:
        md = fmpy.read_model_description(str(f))
        problems = validate_fmu(str(f))
        bad += bool(problems)
        print(f"{f.name}: {md.modelName} {md.guid} {'valid' if not problems else 'PROBLEMS: ' + '; '.join(problems)}")
    return 1 if bad else 0


def _paper(args) -> int:
    from .figures import paper_figures
    from .master import run
    from .metrics import format_table, scenario_metrics
    from .scenario import load_scenario
    from .traces import write_trace

    sc = load_scenario(args.scenario)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    plant = dist_dir() / "TwoRoverPlant.fmu"
    traces, rows = {}, []
    for c in args.controllers.split(","):
        fmu = dist_dir() / f"ClusterLpv_{c}.fmu"
        t0 = time.perf_counter()
        r = run([fmu, plant], sc, progress=not args.quiet)
        wall = time.perf_counter() - t0
        p = out / f"{sc.name}_{c.lower()}_fmpy.csv"
        write_trace(r.trace, p)
        print(f"{c:>5}: {sc.n_steps} steps through fmpy in {wall:.3f} s -> {p}")
        for m in r.messages[:3]:
            print(f"  [{c}] t = {m.time:.3f} {m.fmu}: {m.message}", file=sys.stderr)
        traces[c] = r.trace
        rows.append((c, scenario_metrics(r.trace, sc)))
    table = format_table(rows)
    print(f"\n{sc.name}: {sc.description}\n{table}")
    (out / f"{sc.name}_summary_fmpy.txt").write_text(f"{sc.name}: {sc.description}\n{table}")
    _draw(traces, sc.name, out)
    return 0


DEFAULT_CONTROLLERS = "LPV1_any_heading,LPV2_any_heading,LPV1,LPV2,PI"


def _draw(traces, scenario_name: str, out) -> None:
    from .figures import paper_figures, turning_figure

    if scenario_name == "turning":
        print(f"wrote {turning_figure(traces, out)}")
        return
    pairs = [(c, "PI") for c in traces if c != "PI" and "PI" in traces]
    if pairs:
        for p in paper_figures(traces, out, pairs=pairs):
            print(f"wrote {p}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cluster-lpv-harness")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("info", help="list the FMUs in the dist folder and validate them")
    co = sub.add_parser("cosim", help="co-simulate FMUs over a scenario through fmpy and write the trace (CSV)")
    co.add_argument("--fmu", action="append", required=True, help="an FMU of the run (repeatable)")
    co.add_argument("--scenario", default=str(REPO / "scenarios/paper.toml"))
    co.add_argument("--out", default="out/trace_fmpy.csv")
    co.add_argument("--quiet", action="store_true", help="no progress bar")
    pa = sub.add_parser("paper", help="the paper's comparison through fmpy: traces, table, Figs. 3-8")
    pa.add_argument("--scenario", default=str(REPO / "scenarios/paper.toml"))
    pa.add_argument("--controllers", default=DEFAULT_CONTROLLERS)
    pa.add_argument("--out", default="out")
    pa.add_argument("--quiet", action="store_true")
    fig = sub.add_parser("figures", help="draw the paper's Figs. 3-8 from traces <scenario>_<controller>.csv")
    fig.add_argument("--traces", default="out", help="folder with the trace CSVs (default: out)")
    fig.add_argument("--scenario", default="paper", help="scenario name, the traces' file prefix (default: paper)")
    fig.add_argument("--out", default="out", help="folder for the PNGs (default: out)")
    fig.add_argument("--controllers", default=DEFAULT_CONTROLLERS, help="controllers whose traces to draw, if present")
    args = parser.parse_args(argv)
    try:
        if args.command == "info":
            return _info()
        if args.command == "cosim":
            from .master import run
            from .traces import write_trace

            t0 = time.perf_counter()
            r = run(args.fmu, args.scenario, progress=not args.quiet)
            Path(args.out).parent.mkdir(parents=True, exist_ok=True)
            write_trace(r.trace, args.out)
            print("connections:\n  " + "\n  ".join(r.connections))
            print(f"wrote {args.out} ({len(r.trace)} rows) in {time.perf_counter() - t0:.3f} s")
            for m in r.messages[:5]:
                print(f"  t = {m.time:.3f} {m.fmu}: {m.message}", file=sys.stderr)
            return 0
        if args.command == "paper":
            return _paper(args)
        if args.command == "figures":
            from .traces import read_trace

            files = {n: Path(args.traces) / f"{args.scenario}_{n.lower()}.csv" for n in args.controllers.split(",")}
            traces = {n: read_trace(f) for n, f in files.items() if f.is_file()}
            if not traces:
                raise FileNotFoundError(f"no traces {args.scenario}_<controller>.csv in {args.traces}")
            _draw(traces, args.scenario, args.out)
            return 0
    except (FileNotFoundError, ValueError, RuntimeError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
