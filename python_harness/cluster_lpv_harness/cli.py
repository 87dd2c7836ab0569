"""Command line of the harness.

- ``info``: list and validate the built FMUs (``--dist``);
- ``cosim``: co-simulate any FMI 2.0 CS FMUs over a scenario file through fmpy, write the CSV;
- ``paper``: the paper's comparison through fmpy (each controller with the plant): traces, the
  step-response table and Figs. 3-8;
- ``presets``: the preset controller artifacts that ship with the package, as ``--controller
  FILE`` arguments of ``cluster-lpv build-fmus``;
- ``figures``: Figs. 3-8 from existing traces (e.g. the native master's) for any set of
  controllers, each against the first one given; with ``--scenario turning``, the turning figure.

Every error is one line on stderr and exit status 1; ``CLUSTER_LPV_DEBUG=1`` shows tracebacks.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from .fmus import dist_dir

DEFAULT_CONTROLLERS = "LPV1_any_heading,LPV2_any_heading,LPV1,LPV2,PI"
FIGURE_CONTROLLERS = "PI,LPV1_any_heading,LPV2_any_heading,LPV1,LPV2"


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    # the developer install (python_harness) or the wheel with the CLI (packaging/wheel)
    for dist in ("cluster-lpv-harness", "cluster-lpv"):
        try:
            return version(dist)
        except PackageNotFoundError:
            pass
    return "unknown (not installed)"


def _info(args) -> int:
    import fmpy
    from fmpy.validation import validate_fmu

    d = dist_dir(args.dist)
    fmus = sorted(d.glob("*.fmu"))
    if not fmus:
        raise FileNotFoundError(f"no FMUs in {d} (give --dist, or set CLUSTER_LPV_DIST)")
    bad = 0
    for f in fmus:
        md = fmpy.read_model_description(str(f))
        problems = validate_fmu(str(f))
        bad += bool(problems)
        print(f"{f.name}: {md.modelName} {md.guid} {'valid' if not problems else 'PROBLEMS: ' + '; '.join(problems)}")
    return 1 if bad else 0


def _paper(args) -> int:
    from .master import run
    from .metrics import format_table, scenario_metrics
    from .scenario import load_scenario
    from .traces import write_trace

    sc = load_scenario(args.scenario)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    d = dist_dir(args.dist)
    plant = d / "TwoRoverPlant.fmu"
    if not plant.is_file():
        raise FileNotFoundError(f"{plant} does not exist (give --dist, or set CLUSTER_LPV_DIST)")
    traces, rows = {}, []
    for c in args.controllers.split(","):
        fmu = d / f"ClusterLpv_{c}.fmu"
        t0 = time.perf_counter()
        r = run([fmu, plant], sc, progress=not args.quiet, output_interval=args.output_interval)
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
    summary = out / f"{sc.name}_summary_fmpy.txt"
    summary.write_text(f"{sc.name}: {sc.description}\n{table}")
    print(f"wrote {summary}")
    order = [c for c in ("PI",) if c in traces] + [c for c in traces if c != "PI"]
    _draw({c: traces[c] for c in order}, sc.name, out)
    return 0


def _draw(traces, scenario_name: str, out) -> list[Path]:
    """Figures of the traces (in the order given): the turning figure for the turning scenario,
    else Figs. 3-8 of every controller against the first one (or of it alone)."""
    from .figures import paper_figures, turning_figure

    if scenario_name == "turning":
        written = [turning_figure(traces, out)]
    else:
        names = list(traces)
        base, others = names[0], names[1:]
        pairs = [(c, base) for c in others] if others else [(base, None)]
        written = paper_figures(traces, out, pairs=pairs)
    for p in written:
        print(f"wrote {p}")
    return written


def _figures(args) -> int:
    from .traces import read_trace

    names = [n for n in args.controllers.split(",") if n]
    files = {n: Path(args.traces) / f"{args.scenario}_{n.lower()}.csv" for n in names}
    missing = [str(f) for f in files.values() if not f.is_file()]
    if args.controllers != FIGURE_CONTROLLERS and missing:
        # an explicit list must be drawn whole
        raise FileNotFoundError(f"no trace for {', '.join(missing)} (run `cluster-lpv paper` or `cosim` first)")
    traces = {n: read_trace(f) for n, f in files.items() if f.is_file()}
    if not traces:
        raise FileNotFoundError(f"no traces {args.scenario}_<controller>.csv in {args.traces} for {', '.join(names)}")
    if missing:
        print(f"(no trace, not drawn: {', '.join(missing)})", file=sys.stderr)
    _draw(traces, args.scenario, args.out)
    return 0


def _cosim(args) -> int:
    from .master import run
    from .traces import write_trace

    t0 = time.perf_counter()
    if args.ssp:
        if args.fmu or args.scenario:
            raise ValueError("--ssp brings its own FMUs and experiment: give no --fmu or --scenario with it")
        r = run(args.ssp, progress=not args.quiet, output_interval=args.output_interval)
    else:
        if not args.fmu:
            raise ValueError("give --fmu (repeatable) or --ssp")
        r = run(args.fmu, args.scenario or "paper", progress=not args.quiet, output_interval=args.output_interval)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    write_trace(r.trace, args.out)
    print("connections:\n  " + "\n  ".join(r.connections))
    print(f"wrote {args.out} ({len(r.trace)} rows) in {time.perf_counter() - t0:.3f} s")
    if r.terminated is not None:
        e = r.terminated
        print(f"{e.fmu} ended the simulation at t = {e.time} (last successful time {e.last_successful_time}): the trace stops there")
    for m in r.messages[:5]:
        print(f"  t = {m.time:.3f} {m.fmu}: {m.message}", file=sys.stderr)
    return 0


def _sweep(args) -> int:
    import resource

    from .sweep import run_study

    t0 = time.perf_counter()
    df = run_study(args.study, dist=args.dist, out=args.out, scheduler=args.scheduler, workers=args.workers, serial=args.serial, progress=not args.quiet, tool=args.tool)
    from .sweep_report import classify, summary_table

    out = args.out or str(Path(args.study).with_suffix(".sweep"))
    n = len(df)
    if n:
        c = classify(df)
        print(f"{n} cases in {out}/results (Parquet): {int(c['stable'].sum())} stable, {int(c['tracks'].sum())} track, {int(df['diverged'].sum())} diverged, {int((~df['ok']).sum())} failed to run")
        print(summary_table(df), end="")
        peak = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss) / 1024
        print(f"wall time {time.perf_counter() - t0:.1f} s; peak memory {peak:.0f} MB (the largest of this process and its waited-for children; Dask workers are their own processes)")
        errors = df.loc[~df["ok"], "error"].value_counts()
        for e, k in errors.head(3).items():
            print(f"  {k} cases failed: {e}", file=sys.stderr)
    return 0


def _report(args) -> int:
    from .sweep import load_results
    from .sweep_report import figures, summary_table, worst_cases

    df = load_results(args.folder)
    if df.empty:
        raise FileNotFoundError(f"no results in {args.folder}/results")
    out = Path(args.out or args.folder)
    text = summary_table(df) + "\n" + worst_cases(df)
    print(text, end="")
    (out / "summary.txt").parent.mkdir(parents=True, exist_ok=True)
    (out / "summary.txt").write_text(text)
    for p in figures(df, out, traces_dir=Path(args.folder) / "traces"):
        print(f"wrote {p}")
    print(f"wrote {out / 'summary.txt'}")
    return 0


def _presets(args) -> int:
    from .fmus import data_file, data_names

    for n in data_names("controllers"):
        if n.endswith(".controller.json"):
            print(f"--controller {data_file('controllers', n)}")
    return 0


def _positive_int(text: str) -> int:
    try:
        k = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if k < 1:
        raise argparse.ArgumentTypeError(f"{k}: record every k-th point with k >= 1")
    return k


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cluster-lpv-harness", description="Co-simulate the cluster-lpv FMUs with fmpy.")
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    dist_help = "folder with the built FMUs (default: $CLUSTER_LPV_DIST, else ./dist)"
    scen_help = "a scenario file, or the name of a shipped one: paper, turning, triangle (default: paper)"
    interval_help = "record every k-th communication point and the last (default: 1)"
    inf = sub.add_parser("info", help="list the FMUs in the dist folder and validate them")
    inf.add_argument("--dist", help=dist_help)
    co = sub.add_parser("cosim", help="co-simulate FMUs over a scenario through fmpy and write the trace (CSV)")
    co.add_argument("--fmu", action="append", help="an FMU of the run (repeatable)")
    co.add_argument("--ssp", help="run an SSP package (its components, connections, parameters and experiment) instead of --fmu/--scenario")
    co.add_argument("--scenario", default=None, help=scen_help)
    co.add_argument("--out", default="out/trace_fmpy.csv")
    co.add_argument("--output-interval", type=_positive_int, default=1, help=interval_help)
    co.add_argument("--quiet", action="store_true", help="no progress bar")
    pa = sub.add_parser("paper", help="the paper's comparison through fmpy: traces, table, Figs. 3-8")
    pa.add_argument("--dist", help=dist_help)
    pa.add_argument("--scenario", default="paper", help=scen_help)
    pa.add_argument("--controllers", default=DEFAULT_CONTROLLERS)
    pa.add_argument("--out", default="out")
    pa.add_argument("--output-interval", type=_positive_int, default=1, help=interval_help)
    pa.add_argument("--quiet", action="store_true")
    fig = sub.add_parser("figures", help="draw Figs. 3-8 from traces <scenario>_<controller>.csv, each controller against the first")
    fig.add_argument("--traces", default="out", help="folder with the trace CSVs (default: out)")
    fig.add_argument("--scenario", default="paper", help="scenario name, the traces' file prefix (default: paper)")
    fig.add_argument("--out", default="out", help="folder for the PNGs (default: out)")
    fig.add_argument(
        "--controllers",
        default=FIGURE_CONTROLLERS,
        help=f"controllers to draw, the first is the baseline of the comparisons (default: {FIGURE_CONTROLLERS}, those with traces)",
    )
    sw = sub.add_parser("sweep", help="run (or resume) a sweep / Monte Carlo study on Dask: results as Parquet")
    sw.add_argument("study", help="the study file (TOML)")
    sw.add_argument("--dist", help=dist_help)
    sw.add_argument("--out", help="the study's folder (default: <study>.sweep beside the study file)")
    sw.add_argument("--scheduler", help="address of an existing Dask scheduler (default: an embedded LocalCluster)")
    sw.add_argument("--workers", type=_positive_int, help="worker processes of the embedded cluster (default: one per core)")
    sw.add_argument("--serial", action="store_true", help="no Dask: run the cases one chunk after another in this process")
    sw.add_argument("--tool", help="the native cluster-lpv (default: $CLUSTER_LPV_BIN, else on PATH)")
    sw.add_argument("--quiet", action="store_true", help="no progress bar")
    rp = sub.add_parser("sweep-report", help="a study's table per controller, worst cases and figures (PNG)")
    rp.add_argument("folder", help="the study's folder (<study>.sweep)")
    rp.add_argument("--out", help="folder for the figures and summary.txt (default: the study's folder)")
    sub.add_parser("presets", help="the preset controller artifacts shipped with the package, as arguments of `cluster-lpv build-fmus` (--controller FILE)")
    args = parser.parse_args(argv)
    commands = {"info": _info, "cosim": _cosim, "paper": _paper, "figures": _figures, "sweep": _sweep, "sweep-report": _report, "presets": _presets}
    try:
        return commands[args.command](args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # one line for the user; the traceback on request
        if os.environ.get("CLUSTER_LPV_DEBUG"):
            raise
        msg = str(e) or type(e).__name__
        if not isinstance(e, (FileNotFoundError, ValueError, RuntimeError, KeyError)):
            msg = f"{type(e).__name__}: {msg}"
        print(f"error: {msg.splitlines()[0] if msg else msg}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
