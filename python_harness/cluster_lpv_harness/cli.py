"""Command line of the harness: `cluster-lpv-harness info` lists the built FMUs."""

from __future__ import annotations

import argparse
import sys

import fmpy

from .fmus import dist_dir


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cluster-lpv-harness")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("info", help="list the FMUs in the dist folder and validate them")
    args = parser.parse_args(argv)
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
