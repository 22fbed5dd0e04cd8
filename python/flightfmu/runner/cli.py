"""The command line: ``python -m flightfmu.runner SYSTEM.ssp [options]`` (``--help``)."""

from __future__ import annotations

import argparse
import sys
import warnings

from .. import bundle
from ..files import output_file_problem, ssp_problem
from .errors import RunError, RunWarning
from .master import ALGORITHMS
from .simulation import ENGINES, run


def main(argv: list[str] | None = None, prog: str = "python -m flightfmu.runner") -> int:
    parser = argparse.ArgumentParser(prog=prog,
                                     description="Runs an SSP 1.0 system of FMI 2.0 and 3.0 Co-Simulation FMUs with "
                                                 "fmpy (the master algorithm: the docstring of "
                                                 "flightfmu.runner.master).")
    parser.add_argument("ssp", help="the .ssp (or an unpacked SSP directory, or an .ssd), or a bundled system's "
                                      "name such as F16PaperPath (flightfmu fmus lists them)")
    parser.add_argument("--start", type=float, help="start time, s (default: the SSD's, else 0)")
    parser.add_argument("--stop", type=float, help="stop time, s (default: the SSD's)")
    parser.add_argument("--step", type=float, help="communication step size, s (default: the SSD's)")
    parser.add_argument("--algorithm", choices=ALGORITHMS, default="gauss-seidel", help="master algorithm")
    parser.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE",
                        help="a parameter or input start value, after the SSD's bindings (repeatable)")
    parser.add_argument("--scale", action="append", default=[], metavar="COMP.VAR=K[@T]",
                        help="the connection into input COMP.VAR passes its value at the end of initialization (or at "
                             "time T) plus K times its deviation from it (a loop gain scaled there; the Python "
                             "engine's; repeatable)")
    parser.add_argument("--record", metavar="COMP.VAR,...",
                        help="record only these variables (default: every output of every component)")
    parser.add_argument("--out", help="write the results to this CSV file")
    parser.add_argument("--real-time", type=float, nargs="?", const=1.0, metavar="FACTOR",
                        help="hold simulated time to the wall clock times FACTOR (default 1: real time); prints how "
                             "many steps overran and the worst lag at the end")
    parser.add_argument("--replay", metavar="HTML", help="write the run's 3-D replay page (docs/replay.md)")
    parser.add_argument("--acmi", metavar="FILE", help="write the run as Tacview ACMI 2.2 text (docs/replay.md)")
    parser.add_argument("--engine", choices=ENGINES, default="python",
                        help="python (the reference), native (the loop in Rust: docs/engine.md) or auto")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    try:
        args.ssp = bundle.resolve(args.ssp, ".ssp", bundle.ssp_path)
    except bundle.NotBundled as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    wrong = ssp_problem(args.ssp) or (args.out and output_file_problem(args.out, "the CSV file to write"))
    if wrong:
        print(f"error: {wrong}", file=sys.stderr)
        return 2
    if args.real_time is not None and not args.real_time > 0:
        parser.error(f"--real-time {args.real_time}: the factor must be positive (1 = real time)")
    record = [r.strip() for r in args.record.split(",") if r.strip()] if args.record else None
    scales = {}
    for item in args.scale:
        target, sep, k = item.partition("=")
        if not sep:
            parser.error(f"--scale {item}: write COMP.VAR=K or COMP.VAR=K@T")
        scales[target.strip()] = k.strip()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RunWarning)  # the runner reports each message once
        try:
            rows, error = run(args.ssp, stop=args.stop, step=args.step, algorithm=args.algorithm, overrides=args.set,
                              record=record, start=args.start, progress=not args.quiet, out=args.out,
                              real_time=args.real_time, engine=args.engine, scales=scales), None
        except RunError as e:
            rows, error = None, e
    for w in caught:
        if issubclass(w.category, RunWarning):
            print(f"warning: {w.message}", file=sys.stderr)
        else:
            sys.stderr.write(warnings.formatwarning(w.message, w.category, w.filename, w.lineno, w.line))
    if error is not None:
        print(f"error: {error}", file=sys.stderr)
        if error.results is None:
            return 2
        if args.out and len(error.results):
            print(f"the {len(error.results)} rows computed before the error are in {args.out}", file=sys.stderr)
        return 1
    if args.out:
        if not args.quiet:
            print(f"{len(rows)} rows, {len(rows.dtype.names) - 1} variables -> {args.out}", file=sys.stderr)
    if args.replay or args.acmi:
        from ..replay import ReplayError, acmi
        from ..replay.cli import written

        try:
            overrides = dict(item.split("=", 1) for item in args.set)
            for path in written(rows, args.replay, args.ssp, args.acmi, acmi.Origin(), overrides=overrides):
                if not args.quiet:
                    print(f"replay -> {path}", file=sys.stderr)
        except ReplayError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    return 0
