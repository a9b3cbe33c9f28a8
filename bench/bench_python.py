#!/usr/bin/env python3
"""The Python binding's overhead: scribble.stipple against the CLI's `scribble stipple` on the
same job (camera.png, n points, seed 1), run alternately so both see the same machine load.

  PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [--points N]
      [--runs K] [--threads T] [--cli build/release/scribble]

Like for like, each side is timed in a fresh process, so both first touch their memory (page
faults: on a VM ~0.1-0.2 s of a 1 s job): the CLI's whole process (start, load the image,
stipple, the points to stdout) against the first scribble.stipple(path, ...) call in a fresh
`python3` (load, stipple, the array back; timed inside, after `import scribble, numpy`). Also
shown: that process's whole time (plus the interpreter's start and numpy's import, ~0.13 s) and
the same call again in this warm interpreter. Prints one row per run and the ratios of each
run to its CLI time: median, min and max."""
import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import time

import scribble

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=10000)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0, help="stippling threads (0: per core)")
    ap.add_argument("--cli", default=str(ROOT / "build" / "release" / "scribble"))
    args = ap.parse_args()
    image = ROOT / "data" / "camera.png"
    n, threads = args.points, args.threads
    # The points to stdout, thrown away: no file to write and rename.
    cli = [args.cli, "stipple", str(image), "-q", "-o", "-", "-n", str(n), "--seed", "1",
           "--threads", str(threads)]
    script = ("import time, numpy, scribble\n"
              "start = time.perf_counter()\n"
              f"scribble.stipple({str(image)!r}, points={n}, seed=1, threads={threads})\n"
              "print(time.perf_counter() - start)\n")
    python = [sys.executable, "-c", script]
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(scribble.__file__).parents[1]))
    reference = scribble.stipple(image, points=n, seed=1, threads=threads)  # warms the cache

    def timed(which, s):
        start = time.perf_counter()
        if which == "cli":
            subprocess.run(cli, check=True, stdout=subprocess.DEVNULL)
        elif which == "python":
            run = subprocess.run(python, check=True, env=env, capture_output=True, text=True)
            s["call"] = float(run.stdout)
        else:
            points = scribble.stipple(image, points=n, seed=1, threads=threads)
            assert (points == reference).all(), "the points must not depend on the run"
        s[which] = time.perf_counter() - start

    print(f"stipple camera.png, {n} points, seed 1, threads {threads}, {args.runs} runs "
          "alternately")
    print("| run | CLI process s | Python first call s | its process s | warm call s | "
          "first call / CLI | process / CLI | warm / CLI |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    ratios = {"first call / CLI": [], "Python process / CLI": [], "warm call / CLI": []}
    kinds = ["cli", "python", "warm"]
    for run in range(args.runs):
        # Rotate which goes first, so a trend in the load favours none.
        s = {}
        for which in kinds[run % 3:] + kinds[:run % 3]:
            timed(which, s)
        row = [s["call"] / s["cli"], s["python"] / s["cli"], s["warm"] / s["cli"]]
        for r, name in zip(row, ratios):
            ratios[name].append(r)
        print(f"| {run + 1} | {s['cli']:.3f} | {s['call']:.3f} | {s['python']:.3f} | "
              f"{s['warm']:.3f} | " + " | ".join(f"{r:.3f}" for r in row) + " |")
    for name, r in ratios.items():
        print(f"{name}: median {statistics.median(r):.3f}, min {min(r):.3f}, max {max(r):.3f}")


if __name__ == "__main__":
    main()
