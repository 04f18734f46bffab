"""ParaView check and picture of a structured-grid record - coarseGraining's fields, or
collisionSpectra's dissipation field (run with pvbatch, headless under Xvfb):

    xvfb-run -a pvbatch tools/paraview/coarseGraining.py FIELDS.xdmf OUT.png
        [--field solidFraction] [--normal 0 1 0]

Opens FIELDS.xdmf (postProcessing/<function>/<time>/<function>.xdmf) with ParaView's two XDMF
readers, checks that every time step is a structured grid of as many points as the XDMF's
Dimensions say, with the point arrays its XML names, then renders the last step sliced
through the grid's centre (normal --normal) and coloured by FIELD to OUT.png. Prints the field's
volume-weighted mean and its integral (field x cellVolume summed: the grains' mass for density,
the dissipation rate for dissipationPower). Exits non-zero on any failure, naming it.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

from paraview import simple as pv

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pvcommon import Checks, array_names, open_reader, save_and_close, scalar_bar, temporal_grids, timesteps, white_view  # noqa: E402

ARRAYS = []  # the attributes the XDMF names, read by main()
READERS = {
    "XDMF Reader": lambda f: pv.XDMFReader(FileNames=[f]),
    "Xdmf3ReaderS": lambda f: pv.Xdmf3ReaderS(FileName=[f]),
}
checks = Checks("coarseGraining")
fail = checks.fail


def points_of(grid):
    n = 1
    for d in grid.find("Topology").get("Dimensions").split():
        n *= int(d)
    return n


def check(label, make, xdmf, grids):
    r = open_reader(checks, label, make, xdmf, "Point")
    if r is None:
        return None
    times = timesteps(r)
    if len(times) != len(grids):
        fail("%s: %d time steps, the XDMF has %d" % (label, len(times), len(grids)))
    points = 0
    for k, t in enumerate(times):
        r.UpdatePipeline(t)
        points = r.GetDataInformation().GetNumberOfPoints()
        if k < len(grids) and points != grids[k][1]:
            fail("%s: time %g: %d points, the XDMF says %d" % (label, t, points, grids[k][1]))
        missing = [a for a in ARRAYS if a not in array_names(r, "Point")]
        if missing:
            fail("%s: time %g: no point array %s" % (label, t, ", ".join(missing)))
    print("coarseGraining: %s: %d time steps, %d points" % (label, len(times), points))
    return r, times


def render(reader, times, field, normal, out):
    t = times[-1]
    reader.UpdatePipeline(t)
    data = pv.servermanager.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    pd = data.GetPointData()
    f, v = pd.GetArray(field), pd.GetArray("cellVolume")
    if f is None or f.GetNumberOfComponents() != 1:
        fail("no scalar point array %s to draw" % field)
        return
    n = v.GetNumberOfTuples()
    volume = sum(v.GetValue(i) for i in range(n))
    mean = sum(f.GetTuple1(i) * v.GetValue(i) for i in range(n)) / volume
    integral = sum(f.GetTuple1(i) * v.GetValue(i) for i in range(n))
    print("coarseGraining: time %g: %s volume-weighted mean %.6g over %.6g m^3" % (t, field, mean,
                                                                                   volume))
    print("coarseGraining: time %g: %s integral %.9g" % (t, field, integral))

    view = white_view(t)
    bounds = data.GetBounds()
    centre = [0.5 * (bounds[2 * k] + bounds[2 * k + 1]) for k in range(3)]
    extent = [bounds[2 * k + 1] - bounds[2 * k] for k in range(3)]
    if sum(abs(normal[k]) * extent[k] for k in range(3)) > 0.0:
        shown = pv.Slice(Input=reader)
        shown.SliceType = "Plane"
        shown.SliceType.Origin = centre
        shown.SliceType.Normal = normal
        shown.UpdatePipeline(t)
    else:  # one layer of points across the normal (a mill's cross-section): draw it whole
        shown = reader
    disp = pv.Show(shown, view)
    pv.ColorBy(disp, ("POINTS", field))
    disp.RescaleTransferFunctionToDataRange(True, False)
    disp.SetScalarBarVisibility(view, True)
    scalar_bar(view, field, field)
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[k] + 2.0 * normal[k] for k in range(3)]
    view.CameraViewUp = [0, 0, 1] if abs(normal[2]) < 0.9 else [0, 1, 0]
    view.ResetCamera()
    save_and_close(view, [disp], out, checks)
    print("coarseGraining: rendered time %g to %s" % (t, out))


def main():
    p = argparse.ArgumentParser(prog="coarseGraining.py")
    p.add_argument("xdmf")
    p.add_argument("png")
    p.add_argument("--field", default="solidFraction", help="a scalar point array to draw")
    p.add_argument("--normal", type=float, nargs=3, default=[0.0, 1.0, 0.0],
                   help="normal of the slice drawn through the grid's centre")
    args = p.parse_args()
    xdmf = os.path.abspath(args.xdmf)
    try:
        grids = temporal_grids(xdmf, points_of)
        first = ET.parse(xdmf).getroot().find("Domain/Grid/Grid")
        ARRAYS.extend(a.get("Name") for a in first.findall("Attribute"))
    except (OSError, ET.ParseError, RuntimeError, AttributeError, TypeError, ValueError) as e:
        print("coarseGraining: FAIL: %s: %s" % (xdmf, e), file=sys.stderr)
        return 1
    if not grids:
        print("coarseGraining: FAIL: %s holds no records" % xdmf, file=sys.stderr)
        return 1
    opened = [res for res in (check(k, m, xdmf, grids) for k, m in READERS.items()) if res]
    if opened:
        try:
            render(opened[0][0], opened[0][1], args.field, args.normal,
                   os.path.abspath(args.png))
        except Exception as e:  # noqa: BLE001
            fail("rendering failed: %s" % e)
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
