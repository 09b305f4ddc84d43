#!/usr/bin/python3
"""Metrics against particle spacing for a convergence campaign (provisional: issue 4).

The convergence report's schema is not fixed yet, so this script is defensive: it looks for
a list of entries (report["levels"], report["runs"], report["resolutions"] or
report["base_points"]), each with a spacing (one of "spacing_mm", "spacing", "d_mm", "d", also
inside "factors" or "point"; a {"value", "unit"} object is read in its unit, m or mm) and metric
values (entry[metric], entry["metrics"][metric], or entry["outputs"][metric]["Q0"/"value"]).
It writes convergence.png next to the report (or in --out): one panel per metric, the metric
against spacing d [mm], one line per material, and prints its path.  Entries it cannot read are
skipped with a warning; a report with nothing readable gives a picture saying so.

Run with Debian's interpreter:  /usr/bin/python3 plot/plot_convergence.py REPORT_JSON
"""

import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRICS = ("crater_diameter_mm", "longitudinal_diameter_mm", "penetration_mm")
LIST_KEYS = ("levels", "runs", "resolutions", "base_points")
SPACING_KEYS = ("spacing_mm", "spacing", "d_mm", "d")
SIZE_IN = (13.0, 4.6)


def parse_args(argv):
    """Command line of the script."""
    p = argparse.ArgumentParser(description="Draw convergence.png (metrics against spacing) "
                                            "from a convergence campaign's report.json.")
    p.add_argument("report", metavar="REPORT_JSON", help="the campaign's report.json")
    p.add_argument("--out", metavar="DIR", help="output folder (default: the report's folder)")
    p.add_argument("--dpi", type=int, default=150, help="resolution (default 150)")
    return p.parse_args(argv)


def number(value):
    """A finite float, or None."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) else None


def spacing_mm(entry):
    """The entry's particle spacing in mm, or None."""
    for where in (entry, entry.get("factors"), entry.get("point")):
        if not isinstance(where, dict):
            continue
        for key in SPACING_KEYS:
            value = where.get(key)
            if isinstance(value, dict):
                unit, value = value.get("unit", "mm"), number(value.get("value"))
                if value is not None:
                    return value * 1e3 if unit == "m" else value
            elif number(value) is not None:
                # Bare numbers: "spacing" below 0.01 is taken to be in metres.
                return number(value) * (1e3 if number(value) < 0.01 else 1.0)
    return None


def metric_value(entry, metric):
    """The entry's value of one metric, or None."""
    for where in (entry, entry.get("metrics")):
        if isinstance(where, dict) and number(where.get(metric)) is not None:
            return number(where.get(metric))
    out = entry.get("outputs", {}).get(metric) if isinstance(entry.get("outputs"), dict) else None
    if isinstance(out, dict):
        for key in ("Q0", "value"):
            if number(out.get(key)) is not None:
                return number(out.get(key))
    return None


def series(report):
    """{material: [(d_mm, {metric: value})]} of every readable entry."""
    entries = next((report[k] for k in LIST_KEYS
                    if isinstance(report, dict) and isinstance(report.get(k), list)), [])
    found = {}
    for i, entry in enumerate(entries):
        d = spacing_mm(entry) if isinstance(entry, dict) else None
        if d is None:
            print("plot_convergence: entry %d has no spacing; skipped" % i, file=sys.stderr)
            continue
        factors = entry.get("factors") if isinstance(entry.get("factors"), dict) else {}
        material = str(factors.get("material", entry.get("material", "")))
        found.setdefault(material, []).append((d, {m: metric_value(entry, m) for m in METRICS}))
    return {k: sorted(v, key=lambda r: r[0]) for k, v in found.items()}


def plot(data, path, dpi):
    """convergence.png: each metric against spacing, one line per material."""
    fig, axes = plt.subplots(1, len(METRICS), figsize=SIZE_IN, layout="constrained")
    for ax, metric in zip(axes, METRICS):
        for material, rows in data.items():
            pts = [(d, v[metric]) for d, v in rows if v[metric] is not None]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o",
                        label=material or None)
        ax.set_xlabel("particle spacing d [mm]")
        ax.set_ylabel(metric[:-3].replace("_", " ") + " [mm]")
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.invert_xaxis()  # finer resolution to the right
            if any(line.get_label() and not line.get_label().startswith("_")
                   for line in ax.lines):
                ax.legend(fontsize="small")
        else:
            ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
    fig.suptitle("Convergence: metrics against particle spacing")
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        with open(args.report) as f:
            report = json.load(f)
        out_dir = args.out or os.path.dirname(os.path.abspath(args.report))
        os.makedirs(out_dir, exist_ok=True)
        path = plot(series(report), os.path.join(out_dir, "convergence.png"), args.dpi)
    except (OSError, ValueError) as err:
        print("plot_convergence: error: %s" % err, file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
