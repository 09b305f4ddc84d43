#!/usr/bin/python3
"""Run the real solver on a tiny scene and plot it (ctest `plot_real_run`, label `plot`).

usage: real_run.py CRATER_BINARY SCENE_JSON OUT_DIR

Runs `crater simulate SCENE --set /resolution/spacing/value=0.5 --set /end_time/value=1
--set /output/snapshots/value=[0,0.5,1] --out OUT_DIR --threads 1` (the snapshot times must lie
within the shortened end time, else the scene is rejected), then plot/plot_snapshots.py on OUT_DIR (every time, the 2x2 sheet,
and the upper half coloured by pressure) and checks each PNG it prints with pngcheck.py.
"""

import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, HERE)

import pngcheck  # noqa: E402

SNAPSHOTS = os.path.join(REPO, "plot", "plot_snapshots.py")


def simulate(crater, scene, out_dir):
    """The solver run; exits the test when it fails."""
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    cmd = [crater, "simulate", scene, "--set", "/resolution/spacing/value=0.5",
           "--set", "/end_time/value=1", "--set", "/output/snapshots/value=[0,0.5,1]",
           "--out", out_dir, "--threads", "1"]
    print("+ " + " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, timeout=1200)
    if proc.returncode != 0:
        sys.exit("crater simulate failed with exit code %d" % proc.returncode)
    if not os.path.isfile(os.path.join(out_dir, "snapshots.h5")):
        sys.exit("crater simulate wrote no snapshots.h5 in %s" % out_dir)


def plot(out_dir, *options):
    """Run plot_snapshots.py; returns the PNG paths it printed, after checking them."""
    cmd = [sys.executable, SNAPSHOTS, out_dir, "--out", os.path.join(out_dir, "plots"),
           "--dpi", "80", *options]
    print("+ " + " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    sys.stderr.write(proc.stderr)
    if proc.returncode != 0:
        sys.exit("plot_snapshots.py failed with exit code %d" % proc.returncode)
    paths = [line for line in proc.stdout.splitlines() if line.strip()]
    if not paths:
        sys.exit("plot_snapshots.py printed no paths")
    found = [p for path in paths for p in pngcheck.problems(path, None, pngcheck.COLOURED_MIN)]
    if found:
        sys.exit("\n".join(found))
    print("\n".join(paths))
    return paths


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    crater, scene, out_dir = argv[1:]
    simulate(crater, scene, out_dir)
    if len(plot(out_dir)) != 3:
        sys.exit("expected one picture per snapshot time (0, 0.5, 1 us)")
    plot(out_dir, "--sheet")
    plot(out_dir, "--upper-half", "--field", "pressure", "--sheet")
    plot(out_dir, "--field", "plastic_strain", "--time", "1")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
