"""A learning generation on MuJoCo Warp (``learning: {device: warp}``) against the CPU batch
path, on the spider, for N = 64 ... 8192 candidates: candidates per second, simulated seconds
per wall second, physics steps per second, and how well the two agree.

For each N the same N random CPG weight sets run as one Warp batch (twice: the first run also
compiles or loads the kernels and captures the step graph for that N; the second is the
steady state a learner sees generation after generation) and on the CPU path (one
`mujoco.batch.Batch` per thread). Agreement: per-candidate |fitness difference| as a share of
the generation's best CPU fitness (max and median), the rank correlation of the two
fitness lists, and whether both pick the same best candidate.

    python bench/learning_warp.py                              # a GPU machine: N = 64 ... 8192
    python bench/learning_warp.py --sizes 16 64 --seconds 5     # Warp's CPU device (no GPU)

Needs the [warp] extra (``pip install -e '.[warp]'``). ``REVOLVE_WARP_DEVICE=cpu`` forces
Warp's CPU device on a GPU machine; ``WARP_CACHE_PATH`` is where compiled kernels are kept.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
import warnings
from pathlib import Path

import numpy as np

from pyrevolve.experiment.evaluation import SimulationSettings
from pyrevolve.experiment.learning import _Setup

REPO = Path(__file__).resolve().parents[1]


def _ranks(values: np.ndarray) -> np.ndarray:
    ranks = np.empty(len(values))
    ranks[np.argsort(values)] = np.arange(len(values))
    return ranks


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--sizes", type=int, nargs="+", default=[64, 128, 256, 512, 1024, 2048, 4096, 8192]
    )
    parser.add_argument("--seconds", type=float, default=30.0, help="evaluation time")
    parser.add_argument("--nthread", type=int, default=os.cpu_count(), help="CPU path threads")
    parser.add_argument(
        "--cpu-max", type=int, default=8192, help="largest N also run on the CPU path"
    )
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()

    warnings.simplefilter("ignore")  # WarpDeviceWarning on a machine without a GPU
    from pyrevolve.experiment import warp_batch

    robot = (REPO / "experiments/examples/yaml/spider.yaml").read_text()
    settings = SimulationSettings(
        world=str(REPO / "worlds/plane.world"),
        model_path=(str(REPO / "models"),),
        evaluation_time=args.seconds,
    )
    start = time.perf_counter()
    device = warp_batch.warp_device()
    import warp as wp

    name = wp.get_device(device).name if device != "cpu" else platform.processor() or "CPU"
    cpu_setup = _Setup(robot, settings)
    warp_setup = _Setup(robot, settings, "warp")
    steps = round(warp_setup.duration() / warp_setup.world.model.opt.timestep)
    print(
        f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; Warp "
        f"{wp.config.version} on {device!r} ({name}); kernel cache {wp.config.kernel_cache_dir}"
    )
    print(
        f"spider, {args.seconds:g} s evaluations ({steps} steps of "
        f"{warp_setup.world.model.opt.timestep * 1e3:g} ms), CPU path on {args.nthread} threads"
    )
    header = (
        f"{'N':>6} {'warp 1st s':>10} {'warp s':>8} {'cand/s':>9} {'sim s/s':>9} "
        f"{'steps/s':>10} | {'cpu s':>8} {'cand/s':>8} {'sim s/s':>8} | {'speed-up':>8} "
        f"{'max|d|':>7} {'med|d|':>7} {'rank r':>6} {'best':>4}"
    )
    print(header)
    rng = np.random.default_rng(args.seed)
    count = len(warp_setup.initial_weights)
    first_call = True
    for n in args.sizes:
        weight_sets = rng.uniform(0.0, 1.0, (n, count)).tolist()
        t0 = time.perf_counter()
        warp_setup.evaluate(weight_sets, batch=True, nthread=None)
        first = time.perf_counter() - t0
        if first_call:
            first += t0 - start  # Warp's import and start-up
            first_call = False
        t0 = time.perf_counter()
        on_warp = warp_setup.evaluate(weight_sets, batch=True, nthread=None)
        wall = time.perf_counter() - t0
        duration = warp_setup.duration()
        line = (
            f"{n:>6} {first:>10.2f} {wall:>8.2f} {n / wall:>9.1f} "
            f"{n * duration / wall:>9.1f} {n * steps / wall:>10.3g} |"
        )
        if n <= args.cpu_max:
            t0 = time.perf_counter()
            on_cpu = cpu_setup.evaluate(weight_sets, batch=True, nthread=args.nthread)
            cpu_wall = time.perf_counter() - t0
            ok = [
                i
                for i, (a, b) in enumerate(zip(on_cpu, on_warp, strict=True))
                if a is not None and b is not None
            ]
            cpu = np.array([on_cpu[i] for i in ok])
            warp = np.array([on_warp[i] for i in ok])
            share = np.abs(warp - cpu) / np.abs(cpu).max()
            rank = float(np.corrcoef(_ranks(cpu), _ranks(warp))[0, 1]) if len(ok) > 1 else 1.0
            same_best = "yes" if np.argmax(cpu) == np.argmax(warp) else "no"
            line += (
                f" {cpu_wall:>8.2f} {n / cpu_wall:>8.1f} {n * duration / cpu_wall:>8.1f}"
                f" | {cpu_wall / wall:>7.2f}x {share.max():>7.2%} {np.median(share):>7.2%}"
                f" {rank:>6.3f} {same_best:>4}"
            )
            if len(ok) < n:
                line += f" ({n - len(ok)} diverged on one side)"
        print(line, flush=True)
    print(
        "warp 1st: the first run of that N (kernels compiled or loaded, step graph captured); "
        "warp s: the next run of the same candidates; max|d|, med|d|: |fitness difference| "
        "as a share of the generation's best CPU fitness; rank r: rank correlation"
    )


if __name__ == "__main__":
    main()
