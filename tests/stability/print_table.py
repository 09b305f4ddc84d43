#!/usr/bin/python3
"""Print the stability suite's README table from run folders (each holding run.json).

Usage: print_table.py RUN_DIR... (one row per run, in the order given)
Columns come from run.json "stability" (written by crater simulate): energy and momentum error
over the run, minimum cross-body distance and minimum same-body pair distance (clumping) over d,
rho/rho0 range per material, dt_min / dt_start, mirror mismatch, wall time.
"""
import json
import os
import sys


def fmt(value, spec):
    return "n/a" if value is None else format(value, spec)


def row(run_dir):
    with open(os.path.join(run_dir, "run.json")) as f:
        record = json.load(f)
    s = record.get("stability", {})
    density = "; ".join("%s %s-%s" % (name, fmt(r["min"], ".3f"), fmt(r["max"], ".3f"))
                        for name, r in s.get("density_ratio", {}).items())
    status = record.get("status", "?")
    if status == "failed":
        failure = record.get("failure", {})
        message = failure.get("message", "") if isinstance(failure, dict) else str(failure)
        status = "failed: " + message.split(" at step")[0]
    return [os.path.basename(os.path.normpath(run_dir)), str(record.get("particles", {}).get("total", "?")),
            status, fmt(s.get("energy_error_rel"), ".2e"), fmt(s.get("momentum_error_rel_to_sum_mv"), ".1e"),
            fmt(s.get("min_cross_body_distance_over_d"), ".3f"), density,
            fmt(s.get("min_same_body_distance_over_d"), ".3f"), fmt(s.get("dt_min_over_dt_start"), ".3f"),
            fmt(s.get("mirror_mismatch_max_over_d"), ".1e"), fmt(record.get("wall_time_s"), ".1f")]


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    header = ["case", "particles", "status", "energy error", "momentum error", "min cross-body distance / d",
              "rho/rho0 min-max", "min same-body distance / d", "dt_min / dt_start", "mirror mismatch / d",
              "wall s"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for run_dir in argv:
        print("| " + " | ".join(row(run_dir)) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
