#!/usr/bin/python3
"""Tests of plot/plot_snapshots.py and plot/plot_study.py (ctest label `plot`).

Each test writes small synthetic inputs in the solver's and the study engine's layouts
(synthetic.py), runs a script as a user would (a subprocess of /usr/bin/python3), and checks
that every PNG it printed exists, has the expected size in pixels and is not blank
(pngcheck.py).  Run all:  /usr/bin/python3 tests/plot/test_plots.py
one group:               /usr/bin/python3 tests/plot/test_plots.py SnapshotTests
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, HERE)

import pngcheck  # noqa: E402
import synthetic  # noqa: E402

SNAPSHOTS = os.path.join(REPO, "plot", "plot_snapshots.py")
STUDY = os.path.join(REPO, "plot", "plot_study.py")
CONVERGENCE = os.path.join(REPO, "plot", "plot_convergence.py")
# Default figure sizes in inches (documented in the scripts' --help and docstrings).
SINGLE_HEIGHT_IN = 6.0
SHEET_HEIGHT_IN = 9.0
STUDY_SIZES_IN = {"ei.png": (12.0, 9.0), "pc.png": (13.0, 5.0), "metrics.png": (13.0, 4.6)}


def run(script, *args):
    """Run a plot script; returns (exit code, printed paths, stderr)."""
    proc = subprocess.run([sys.executable, script, *args], capture_output=True, text=True,
                          timeout=300)
    paths = [line for line in proc.stdout.splitlines() if line.strip()]
    return proc.returncode, paths, proc.stderr


def pixels(width_in, height_in, dpi):
    """Size in pixels of a figure saved at dpi."""
    return (round(width_in * dpi), round(height_in * dpi))


class PngCheckTests(unittest.TestCase):
    """The blank-picture check itself must reject blank pictures."""

    def test_blank_image_fails(self):
        import matplotlib.image as mpimg
        with tempfile.TemporaryDirectory() as tmp:
            for grey in (1.0, 0.0, 0.5):
                path = os.path.join(tmp, "blank.png")
                mpimg.imsave(path, np.full((60, 80, 3), grey))
                self.assertTrue(any("blank" in p for p in pngcheck.problems(path, (80, 60))))
            noisy = os.path.join(tmp, "noisy.png")
            mpimg.imsave(noisy, np.random.default_rng(1).random((60, 80, 3)))
            self.assertEqual(pngcheck.problems(noisy, (80, 60), pngcheck.COLOURED_MIN), [])

    def test_wrong_size_and_missing_file_fail(self):
        import matplotlib.image as mpimg
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "img.png")
            mpimg.imsave(path, np.random.default_rng(2).random((60, 80, 3)))
            self.assertTrue(pngcheck.problems(path, (81, 70)))
            self.assertTrue(pngcheck.problems(os.path.join(tmp, "none.png")))

    def test_colourless_image_fails_the_colour_check(self):
        import matplotlib.image as mpimg
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "grey.png")
            grey = np.random.default_rng(3).random((60, 80, 1))
            mpimg.imsave(path, np.repeat(grey, 3, axis=2))
            self.assertEqual(pngcheck.problems(path, (80, 60)), [])
            self.assertTrue(pngcheck.problems(path, (80, 60), pngcheck.COLOURED_MIN))


class SnapshotTests(unittest.TestCase):
    """plot_snapshots.py on a synthetic snapshots.h5 (4 times, ~1100 particles)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.run_dir = os.path.join(cls.tmp.name, "run")
        os.makedirs(cls.run_dir)
        synthetic.make_snapshots(os.path.join(cls.run_dir, "snapshots.h5"), spacing_mm=0.4)
        cls.bare_dir = os.path.join(cls.tmp.name, "no_strength")
        os.makedirs(cls.bare_dir)
        synthetic.make_snapshots(os.path.join(cls.bare_dir, "snapshots.h5"), spacing_mm=0.5,
                                 strength=False)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def out_dir(self, name):
        return os.path.join(self.tmp.name, "out", name)

    def assertPictures(self, paths, size=None, height=None):
        self.assertTrue(paths, "the script printed no paths")
        for path in paths:
            self.assertTrue(path.endswith(".png"), path)
            self.assertEqual(pngcheck.problems(path, size, pngcheck.COLOURED_MIN), [])
            if height is not None:
                self.assertAlmostEqual(pngcheck.read_rgb(path).shape[0], height, delta=1)

    def test_help(self):
        code, out, _ = run(SNAPSHOTS, "--help")
        self.assertEqual(code, 0)
        self.assertIn("--upper-half", "\n".join(out))

    def test_default_is_vx_at_every_time(self):
        code, paths, err = run(SNAPSHOTS, self.run_dir, "--out", self.out_dir("default"),
                               "--dpi", "60")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(paths), len(synthetic.TIMES_US))
        self.assertTrue(all("_vx_" in os.path.basename(p) for p in paths), paths)
        self.assertPictures(paths, height=SINGLE_HEIGHT_IN * 60)
        self.assertIn("[4/4]", err, "no progress on stderr")

    def test_size_option_sets_pixels(self):
        code, paths, err = run(SNAPSHOTS, self.run_dir, "--time", "4", "--size", "6", "4",
                               "--dpi", "50", "--out", self.out_dir("size"))
        self.assertEqual(code, 0, err)
        self.assertEqual(len(paths), 1)
        self.assertPictures(paths, size=pixels(6, 4, 50))

    def test_sheet_of_four(self):
        code, paths, err = run(SNAPSHOTS, self.run_dir, "--sheet", "--dpi", "50",
                               "--out", self.out_dir("sheet"))
        self.assertEqual(code, 0, err)
        self.assertEqual([os.path.basename(p) for p in paths], ["sheet_vx.png"])
        self.assertPictures(paths, height=SHEET_HEIGHT_IN * 50)

    def test_upper_half_sheet_with_given_times(self):
        code, paths, err = run(SNAPSHOTS, self.run_dir, "--sheet", "--upper-half",
                               "--time", "0", "2", "4", "6", "--field", "pressure",
                               "--size", "8", "6", "--dpi", "50", "--out", self.out_dir("upper"))
        self.assertEqual(code, 0, err)
        self.assertPictures(paths, size=pixels(8, 6, 50))

    def test_every_field(self):
        for field in ("vx", "vy", "speed", "pressure", "density", "plastic_strain", "body",
                      "internal_energy"):
            with self.subTest(field=field):
                code, paths, err = run(SNAPSHOTS, self.run_dir, "--field", field, "--time", "6",
                                       "--upper-half", "--dpi", "40",
                                       "--out", self.out_dir("fields"))
                self.assertEqual(code, 0, err)
                self.assertIn(field, os.path.basename(paths[0]))
                self.assertPictures(paths)

    def test_missing_field_is_a_clear_error(self):
        code, paths, err = run(SNAPSHOTS, self.bare_dir, "--field", "plastic_strain",
                               "--out", self.out_dir("bare"))
        self.assertNotEqual(code, 0)
        self.assertEqual(paths, [])
        self.assertIn("strength", err)

    def test_missing_file_is_a_clear_error(self):
        code, _, err = run(SNAPSHOTS, os.path.join(self.tmp.name, "nowhere"))
        self.assertNotEqual(code, 0)
        self.assertIn("snapshots.h5", err)


class StudyTests(unittest.TestCase):
    """plot_study.py on a synthetic report (2 materials x 2 velocities, 2 parameters, 3 outputs)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.report = os.path.join(cls.tmp.name, "campaign", "report.json")
        os.makedirs(os.path.dirname(cls.report))
        synthetic.make_report(cls.report)
        cls.reference = os.path.join(cls.tmp.name, "paper.json")
        synthetic.make_reference(cls.reference)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assertStudyPictures(self, paths, dpi):
        self.assertEqual(sorted(os.path.basename(p) for p in paths),
                         sorted(STUDY_SIZES_IN))
        for path in paths:
            size = pixels(*STUDY_SIZES_IN[os.path.basename(path)], dpi)
            # Line charts have fewer coloured pixels than bar charts.
            coloured = pngcheck.COLOURED_MIN / (5 if "metrics" in path else 1)
            self.assertEqual(pngcheck.problems(path, size, coloured), [])

    def test_help(self):
        code, out, _ = run(STUDY, "--help")
        self.assertEqual(code, 0)
        self.assertIn("--reference", "\n".join(out))

    def test_next_to_the_report(self):
        code, paths, err = run(STUDY, self.report, "--dpi", "60")
        self.assertEqual(code, 0, err)
        self.assertTrue(all(os.path.dirname(p) == os.path.dirname(self.report) for p in paths))
        self.assertStudyPictures(paths, 60)

    def test_with_reference_and_out(self):
        out = os.path.join(self.tmp.name, "pictures")
        code, paths, err = run(STUDY, self.report, "--reference", self.reference, "--out", out,
                               "--dpi", "60")
        self.assertEqual(code, 0, err)
        self.assertTrue(all(os.path.dirname(p) == out for p in paths))
        self.assertStudyPictures(paths, 60)

    def test_sparse_reports_do_not_crash(self):
        sparse = {"schema_version": 1, "base_points": [
            {"factors": {"material": "aluminium"}, "point": {"velocity": 3100},
             "outputs": {"penetration_mm": {"Q0": None, "parameters": {"thickness": {}}}}},
            {"outputs": {"crater_diameter_mm": {"Q0": 3.0}}}, "not a base point"]}
        for name, report in (("sparse", sparse), ("empty", {}), ("no_points", {"base_points": 7})):
            with self.subTest(report=name):
                path = os.path.join(self.tmp.name, name, "report.json")
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w") as f:
                    json.dump(report, f)
                code, paths, err = run(STUDY, path, "--reference", path, "--dpi", "30")
                self.assertEqual(code, 0, err)
                self.assertEqual(len(paths), 3)
                for p in paths:
                    self.assertTrue(os.path.isfile(p), p)

    def test_bad_json_is_a_clear_error(self):
        path = os.path.join(self.tmp.name, "broken.json")
        with open(path, "w") as f:
            f.write("{not json")
        code, paths, err = run(STUDY, path)
        self.assertNotEqual(code, 0)
        self.assertEqual(paths, [])
        self.assertIn("broken.json", err)


def convergence_report(verdicts):
    """A convergence report (study/report/convergence_report.cpp's schema) with one ladder per
    entry of `verdicts` ("monotone" or "oscillating"), the metrics as synthetic.METRICS."""
    ladder = ["0.4", "0.2", "0.1"]
    points = []
    for i, verdict in enumerate(verdicts):
        rungs = {k: {"spacing_mm": float(k), "wall_time_s": 0.5 * float(k) ** -3,
                     "particles": 1000 * float(k) ** -2, "steps": 100 / float(k),
                     "status": "completed"} for k in ladder}
        outputs = {}
        for j, metric in enumerate(synthetic.METRICS):
            limit = 5.0 + j + i
            if verdict == "monotone":
                values = {k: limit + 2.0 * float(k) ** 2 for k in ladder}
                ref, name = limit, "richardson"
            else:
                values = {"0.4": limit, "0.2": limit + 1, "0.1": limit + 0.5}
                ref, name = values["0.1"], "finest_rung"
            outputs[metric] = {
                "label": "Q%d" % j, "verdict": verdict, "error_reference": name,
                "extrapolated": limit if verdict == "monotone" else None,
                "observed_order": 2.0 if verdict == "monotone" else None,
                "rungs": {k: {"value": v, "error": v - ref, "relative_error": (v - ref) / ref}
                          for k, v in values.items()}}
        points.append({"index": i, "factors": {"material": "m%d" % i}, "h_over_d": 1.5,
                       "ladder": ladder, "rungs": rungs, "outputs": outputs})
    return {"kind": "convergence", "schema_version": 1, "base_points": points,
            "design": {"name": "synthetic",
                       "outputs": [{"metric": m, "label": "Q%d" % j}
                                   for j, m in enumerate(synthetic.METRICS)]}}


class ConvergenceTests(unittest.TestCase):
    """plot_convergence.py on convergence reports: sizes, not blank, bad input refused."""

    def test_ladders(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name, verdicts in (("one", ["monotone"]), ("two", ["monotone", "oscillating"])):
                with self.subTest(report=name):
                    path = os.path.join(tmp, name, "report.json")
                    os.makedirs(os.path.dirname(path))
                    with open(path, "w") as f:
                        json.dump(convergence_report(verdicts), f)
                    code, paths, err = run(CONVERGENCE, path, "--dpi", "40")
                    self.assertEqual(code, 0, err)
                    self.assertEqual([os.path.basename(p) for p in paths], ["convergence.png"])
                    cols = 1 + len(synthetic.METRICS)
                    size = pixels(4.2 * cols, 3.8 * len(verdicts), 40)
                    self.assertEqual(pngcheck.problems(paths[0], size, pngcheck.COLOURED_MIN / 5), [])

    def test_not_a_convergence_report(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "report.json")
            with open(path, "w") as f:
                json.dump({"kind": "oat", "base_points": []}, f)
            code, paths, err = run(CONVERGENCE, path)
            self.assertEqual(code, 2)
            self.assertEqual(paths, [])
            self.assertIn("not a convergence report", err)


if __name__ == "__main__":
    unittest.main(verbosity=2)
