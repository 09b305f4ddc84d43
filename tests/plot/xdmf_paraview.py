"""Opens a run's snapshots.xdmf with ParaView's Xdmf3ReaderS (run under pvbatch) and checks that
every snapshot time, every particle and the expected arrays arrive. Usage:
    pvbatch --force-offscreen-rendering xdmf_paraview.py RUN_DIR
"""
import json
import os
import sys

from paraview.simple import Xdmf3ReaderS, servermanager  # noqa: E402 (pvbatch provides paraview)


def main():
    run_dir = sys.argv[1]
    record = json.load(open(os.path.join(run_dir, "run.json")))
    reader = Xdmf3ReaderS(FileName=[os.path.join(run_dir, "snapshots.xdmf")])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    expected_times = [s["time_s"] for s in record["diagnostics"]["snapshots"]]
    assert len(times) == len(expected_times), (times, expected_times)
    for t, e in zip(times, expected_times):
        assert abs(t - e) <= 1e-12 + 1e-9 * abs(e), (t, e)
    reader.UpdatePipeline(times[-1])
    data = servermanager.Fetch(reader)
    assert data.GetNumberOfPoints() == record["particles"]["total"], data.GetNumberOfPoints()
    arrays = {data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())}
    for name in ("velocity", "density", "pressure", "internal_energy", "mass", "body", "id"):
        assert name in arrays, (name, arrays)
    assert data.GetPointData().GetArray("velocity").GetNumberOfComponents() == 2
    print("xdmf_paraview: %d times, %d particles, arrays %s" % (len(times), data.GetNumberOfPoints(), sorted(arrays)))


if __name__ == "__main__":
    main()
