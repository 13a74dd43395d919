"""``revolve evolve EXPERIMENT.yaml`` and ``revolve report OUTPUT_DIR``."""

from __future__ import annotations

import argparse
import contextlib
import shlex
import sys
from typing import Any

from ._common import EXIT_INTERRUPTED, port_number

__all__ = ["add_parser", "run"]

EPILOG = """\
Ctrl-C stops a run within moments (a second Ctrl-C at once) and says how to resume it.
Stopping a run (Ctrl-C or SIGKILL) and giving the same command again continues it exactly:
what was evaluated is read back from the database, and the finished experiment equals an
uninterrupted run with the same seed. A finished experiment says so and exits. One run at a
time holds an experiment: a second is refused, naming the host and PID of the first.

exit status: 0 finished (or already finished), 2 bad experiment file, experiment held by
another run, or a file or database that cannot be written (e.g. a full disk), 130 Ctrl-C"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    evolve = subparsers.add_parser(
        "evolve",
        help="run (or resume) an evolution experiment",
        epilog=EPILOG,
        description="Run the experiment an experiment file describes (see experiments/demo.yaml).",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    evolve.add_argument("experiment", metavar="EXPERIMENT.yaml")
    evolve.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    evolve.add_argument(
        "--no-report", action="store_true", help="do not write the report at the end"
    )
    evolve.add_argument("--no-video", action="store_true", help="report without the MP4")
    evolve.add_argument(
        "--dashboard",
        nargs="?",
        const=8000,
        type=port_number,
        metavar="PORT",
        help="also serve the dashboard ('revolve dashboard') on 127.0.0.1:PORT (default 8000) "
        "while the run goes on, and after it until Ctrl-C",
    )
    evolve.set_defaults(run=run)
    report = subparsers.add_parser(
        "report",
        help="write an experiment's report (plots, best robot, video)",
        description="Write OUTPUT_DIR/report/: fitness.png, best_individuals.txt, the best robot "
        "as YAML, SDF and PNGs, trajectories.png (the three best robots' paths over the "
        "experiment's terrain), and an MP4 of the best when headless rendering works.",
    )
    report.add_argument("output", metavar="OUTPUT_DIR")
    report.add_argument(
        "--database", default=None, help="database URL (default: OUTPUT_DIR/experiment.sqlite)"
    )
    report.add_argument("--no-video", action="store_true")
    report.set_defaults(run=run_report)
    return evolve


def run(args: argparse.Namespace) -> int:
    from ..experiment.config import load_experiment
    from ..experiment.interrupts import exit_at_once_on_sigint
    from ..experiment.runner import ExperimentRun, RunInterrupted

    config = load_experiment(args.experiment)
    kind = ExperimentRun
    if config.online is not None:
        from ..online.experiment import OnlineExperimentRun

        kind = OnlineExperimentRun
    # first the run lock and the database: a run refused prints only why
    run = kind(
        config,
        report=lambda line: print(line, flush=True),
        progress=not args.quiet and sys.stderr.isatty(),
        resume_hint=f"`revolve evolve {shlex.quote(str(args.experiment))}` resumes it",
    )
    print(_headline(config), flush=True)
    dashboard = None
    try:
        if args.dashboard is not None:
            dashboard = _start_dashboard(config, args.dashboard)
        try:
            ran = run.run()
        except RunInterrupted as exc:
            exit_at_once_on_sigint()  # a second Ctrl-C while the process ends: no traceback
            print(str(exc), file=sys.stderr, flush=True)
            return EXIT_INTERRUPTED
        finally:
            run.store.close()
        if ran and not args.no_report:
            _report(str(config.output_dir), None, not args.no_video)
        if dashboard is not None:
            _serve_until_ctrl_c(dashboard)
    finally:
        if dashboard is not None:
            dashboard.stop()
    return 0


def _headline(config: Any) -> str:
    if config.online is not None:
        o = config.online.settings
        return (
            f"experiment '{config.name}': online evolution ({config.online.scheme}), "
            f"{config.online.repetitions} run(s) starting with {o.population_size} robots, "
            f"{o.timestep:g} s steps, output {config.output_dir}"
        )
    return (
        f"experiment '{config.name}': population {config.population.size}, offspring "
        f"{config.offspring_size}, {config.population.generations} generations, "
        f"{config.simulation.evaluation_time:g} s evaluations, evaluator {config.evaluator.type}, "
        f"output {config.output_dir}"
    )


def _start_dashboard(config: Any, port: int) -> Any:
    """The run's dashboard process, its URL printed (its database exists by now)."""
    from ..dashboard.process import DashboardProcess
    from ..simulation.web_viewer import tunnel_hint

    dashboard = DashboardProcess(config.output_dir, database=config.database, port=port)
    print(f"dashboard: {dashboard.url}", flush=True)
    print(f"  {tunnel_hint(int(dashboard.url.rstrip('/').rsplit(':', 1)[1]))}", flush=True)
    return dashboard


def _serve_until_ctrl_c(dashboard: Any) -> None:
    """After the run: the dashboard keeps serving until Ctrl-C (or until it stops)."""
    print(f"the run is over; the dashboard at {dashboard.url} serves until Ctrl-C", flush=True)
    with contextlib.suppress(KeyboardInterrupt):
        dashboard.wait()


def run_report(args: argparse.Namespace) -> int:
    _report(args.output, args.database, not args.no_video)
    return 0


def _report(output: str, database: str | None, video: bool) -> None:
    from ..experiment.report import write_report

    files = write_report(output, database=database, video=video)
    print(
        f"report written to {output}/report: " + ", ".join(p.name for p in files.values()),
        flush=True,
    )
    if video and "video" not in files:
        print("note: no video (headless rendering is not available here)", flush=True)
