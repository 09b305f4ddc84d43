"""Synthetic inputs for the plot tests, in the layouts the solver and the study engine write.

make_snapshots(path, spacing_mm)  writes a snapshots.h5: a 5 mm disc moving at 3100 m/s
                                  into a 2 mm x 50 mm plate, four output times.
make_report(path)                 writes a report.json: 2 materials x 2 velocities,
                                  2 parameters, 3 outputs, with a few nulls.
"""

import json

import h5py
import numpy as np

TIMES_US = (0.0, 2.0, 4.0, 6.0)
METRICS = ("crater_diameter_mm", "longitudinal_diameter_mm", "penetration_mm")


def lattice(xmin, xmax, ymin, ymax, d):
    """Square lattice of particle centres (m) filling a rectangle (m)."""
    xs = np.arange(xmin + d / 2, xmax, d)
    ys = np.arange(ymin + d / 2, ymax, d)
    gx, gy = np.meshgrid(xs, ys)
    return np.column_stack([gx.ravel(), gy.ravel()])


def make_snapshots(path, spacing_mm=0.5, strength=True):
    """Write a small snapshots.h5 in the solver's layout; returns the particle count."""
    d = spacing_mm * 1e-3
    disc = lattice(-10e-3, 0.0, -5e-3, 5e-3, d)
    disc = disc[np.hypot(disc[:, 0] + 5e-3, disc[:, 1]) <= 5e-3]
    plate = lattice(0.0, 2e-3, -25e-3, 25e-3, d)
    pos0 = np.vstack([disc, plate])
    body = np.concatenate([np.zeros(len(disc), np.int32), np.ones(len(plate), np.int32)])
    n = len(pos0)
    rho0 = 2785.0
    mass = np.full(n, rho0 * d * d)
    with h5py.File(path, "w") as h5:
        h5.attrs["crater_version"] = "0.1.0-test"
        h5.attrs["scene_name"] = "synthetic"
        h5.attrs["spacing_m"] = d
        h5.attrs["smoothing_length_m"] = 1.5 * d
        h5.attrs["body_names"] = "projectile,plate"
        h5.attrs["body_materials"] = "aluminium,aluminium"
        snaps = h5.create_group("snapshots")
        for k, t_us in enumerate(TIMES_US):
            t = t_us * 1e-6
            # A crude picture of an impact: the disc slows and spreads, the plate bulges.
            hit = np.exp(-(pos0[:, 1] / 6e-3) ** 2)
            vx = np.where(body == 0, 3100.0 * (1 - 0.4 * hit * t_us / 6), 1500.0 * hit * t_us / 6)
            vy = 300.0 * np.tanh(pos0[:, 1] / 3e-3) * t_us / 6
            pos = pos0 + np.column_stack([vx, vy]) * t * np.where(body == 0, 1.0, 0.5)[:, None]
            rho = rho0 * (1 + 0.2 * hit * t_us / 6)
            pressure = 40e9 * hit * np.exp(-((pos[:, 0] - 1e-3) / 3e-3) ** 2) * t_us / 6
            g = snaps.create_group("%04d" % k)
            g.attrs["time_s"] = np.float64(t)
            g.attrs["step"] = np.int64(100 * k)
            data = {"position": (pos, "m"), "velocity": (np.column_stack([vx, vy]), "m/s"),
                    "density": (rho, "kg/m3"), "pressure": (pressure, "Pa"),
                    "internal_energy": (1e6 * hit * t_us / 6, "J/kg"), "mass": (mass, "kg/m"),
                    "body": (body, None), "id": (np.arange(n, dtype=np.int64), None),
                    "artificial_stress": (np.zeros((n, 3)), "Pa")}
            if strength:
                data["deviatoric_stress"] = (np.zeros((n, 4)), "Pa")
                data["plastic_strain"] = (0.8 * hit * t_us / 6, "1")
            for name, (values, unit) in data.items():
                ds = g.create_dataset(name, data=values)
                ds.attrs["unit"] = unit if unit else "1"
                if name == "deviatoric_stress":
                    ds.attrs["components"] = "xx,yy,xy,zz"
    return n


def parameter_entry(ei, pc):
    """One parameter's record inside an output."""
    return {"QL": 1.0, "QH": 1.2, "SI": 0.1, "EI": ei, "PC": pc,
            "slope_low": 0.1, "slope_high": 0.12, "flags": []}


def make_report(path):
    """Write a small report.json in the study engine's schema; returns the dict."""
    base_points = []
    for m, material in enumerate(("aluminium", "steel")):
        for v, velocity in enumerate((2000, 3100)):
            outputs = {}
            for k, metric in enumerate(METRICS):
                q0 = 5.0 + 2.0 * k + 0.002 * velocity + 1.5 * m
                ei_v = 0.2 + 0.1 * k + 0.05 * v
                ei_t = -0.5 + 0.1 * m
                outputs[metric] = {"Q0": q0, "parameters": {
                    "velocity": parameter_entry(ei_v, 100 * abs(ei_v) / (abs(ei_v) + abs(ei_t))),
                    "thickness": parameter_entry(ei_t, 100 * abs(ei_t) / (abs(ei_v) + abs(ei_t)))}}
            base_points.append({"factors": {"material": material, "velocity": velocity},
                                "point": {"velocity": velocity, "thickness": 2},
                                "outputs": outputs})
    # A failed run: missing numbers must be drawn as missing, not crash the script.
    base_points[3]["outputs"]["penetration_mm"]["Q0"] = None
    base_points[3]["outputs"]["penetration_mm"]["parameters"]["thickness"]["EI"] = None
    base_points[3]["outputs"]["penetration_mm"]["parameters"]["thickness"]["PC"] = None
    report = {"schema_version": 1, "base_points": base_points}
    with open(path, "w") as f:
        json.dump(report, f, indent=1)
    return report


def make_reference(path):
    """Write a partial reference file (Q0 for both materials, EI/PC for aluminium only)."""
    base_points = []
    for m, material in enumerate(("aluminium", "steel")):
        for velocity in (2000, 3100):
            outputs = {}
            for k, metric in enumerate(METRICS):
                out = {"Q0": 5.5 + 2.0 * k + 0.002 * velocity + 1.0 * m}
                if material == "aluminium":
                    out["parameters"] = {"velocity": {"EI": 0.3 + 0.1 * k},
                                         "thickness": {"EI": -0.4, "PC": 40.0}}
                outputs[metric] = out
            base_points.append({"factors": {"material": material, "velocity": velocity},
                                "outputs": outputs})
    with open(path, "w") as f:
        json.dump({"schema_version": 1, "base_points": base_points}, f, indent=1)
