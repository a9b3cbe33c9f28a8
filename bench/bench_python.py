#!/usr/bin/env python3
"""The Python binding's overhead: scribble.stipple against the CLI's `scribble stipple` on the
same job (camera.png, n points, seed 1), run alternately so both see the same machine load.

  PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [--points N]
      [--runs K] [--cli build/release/scribble]

Python's time is the call (loading the image from its path, stippling, the array back) in a
warm interpreter; the CLI's is its whole process (start, load, stipple, the points to stdout).
Prints one row per run and the ratio Python / CLI of each pair: median, min and max."""
import argparse
import pathlib
import statistics
import subprocess
import time

import scribble

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=10000)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--cli", default=str(ROOT / "build" / "release" / "scribble"))
    args = ap.parse_args()
    image = ROOT / "data" / "camera.png"
    # The points to stdout, thrown away: no file to write and rename.
    cli = [args.cli, "stipple", str(image), "-q", "-o", "-", "-n", str(args.points),
           "--seed", "1"]
    subprocess.run(cli, check=True, stdout=subprocess.DEVNULL)  # warm the cache, check the job
    reference = scribble.stipple(image, points=args.points, seed=1)
    print(f"stipple camera.png, {args.points} points, seed 1, {args.runs} runs alternately")
    print("| run | CLI s | Python s | Python / CLI |")
    print("| --- | --- | --- | --- |")
    ratios = []
    for run in range(args.runs):
        # Alternate which goes first, so a trend in the load favours neither.
        order = ["cli", "py"] if run % 2 == 0 else ["py", "cli"]
        seconds = {}
        for which in order:
            start = time.perf_counter()
            if which == "cli":
                subprocess.run(cli, check=True, stdout=subprocess.DEVNULL)
            else:
                points = scribble.stipple(image, points=args.points, seed=1)
            seconds[which] = time.perf_counter() - start
        assert (points == reference).all(), "the points must not depend on the run"
        ratios.append(seconds["py"] / seconds["cli"])
        print(f"| {run + 1} | {seconds['cli']:.3f} | {seconds['py']:.3f} | "
              f"{ratios[-1]:.3f} |")
    print(f"ratio Python / CLI: median {statistics.median(ratios):.3f}, "
          f"min {min(ratios):.3f}, max {max(ratios):.3f}")


if __name__ == "__main__":
    main()
