"""ParaView check and picture of a wallStresses or wear record (run with pvbatch, headless
under Xvfb):

    xvfb-run -a pvbatch tools/paraview/wallStresses.py WALL.xdmf OUT.png [--field shearPower]
        [--clip X Y Z NX NY NZ] [--camera X Y Z]

Opens WALL.xdmf (postProcessing/<function>/<time>/<wall>.xdmf) with ParaView's two XDMF readers,
checks that every time step is a surface of as many triangle cells as the XDMF says (> 0) with
the cell arrays its XML names, then renders the last step coloured by FIELD (log scale
where the field is positive) to OUT.png. Prints the field's area-weighted mean. Exits non-zero
on any failure, naming it.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

from paraview import simple as pv

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pvcommon import Checks, array_names, open_reader, save_and_close, scalar_bar, temporal_grids, timesteps, white_view  # noqa: E402

ARRAYS = []  # the cell arrays the XDMF names (wallStresses or wear records), read by main()
READERS = {
    "XDMF Reader": lambda f: pv.XDMFReader(FileNames=[f]),
    "Xdmf3ReaderS": lambda f: pv.Xdmf3ReaderS(FileName=[f]),
}
checks = Checks("wallStresses")
fail = checks.fail


def triangles_of(grid):
    return int(grid.find("Topology").get("NumberOfElements"))


def check(label, make, xdmf, grids):
    r = open_reader(checks, label, make, xdmf, "Cell")
    if r is None:
        return None
    times = timesteps(r)
    if len(times) != len(grids):
        fail("%s: %d time steps, the XDMF has %d" % (label, len(times), len(grids)))
    for k, t in enumerate(times):
        r.UpdatePipeline(t)
        info = r.GetDataInformation()
        cells = info.GetNumberOfCells()
        if k < len(grids) and cells != grids[k][1]:
            fail("%s: time %g: %d cells, the XDMF says %d triangles" % (label, t, cells, grids[k][1]))
        missing = [a for a in ARRAYS if a not in array_names(r, "Cell")]
        if missing:
            fail("%s: time %g: no cell array %s" % (label, t, ", ".join(missing)))
    print("wallStresses: %s: %d time steps, %d triangles" % (label, len(times), cells))
    return r, times


def render(reader, times, field, out, clip=None, camera=None):
    t = times[-1]
    reader.UpdatePipeline(t)
    # area-weighted mean of the field over the surface, from the data itself
    data = pv.servermanager.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    cd = data.GetCellData()
    f, a = cd.GetArray(field), cd.GetArray("area")
    total = sum(a.GetValue(i) for i in range(a.GetNumberOfTuples()))
    mean = sum(f.GetTuple1(i) * a.GetValue(i) for i in range(a.GetNumberOfTuples())) / total
    print("wallStresses: time %g: %s area-weighted mean %.6g over %.6g m^2" % (t, field, mean, total))

    view = white_view(t)
    shown = reader
    if clip is not None:
        # cut away what hides the inside (a mill's front end wall), keeping the side the
        # normal points to
        shown = pv.Clip(Input=reader, ClipType="Plane")
        shown.ClipType.Origin = clip[:3]
        shown.ClipType.Normal = [-c for c in clip[3:]]
        if hasattr(shown, "Crinkleclip"):
            shown.Crinkleclip = 1
        shown.UpdatePipeline(t)
    disp = pv.Show(shown, view)
    pv.ColorBy(disp, ("CELLS", field))
    disp.RescaleTransferFunctionToDataRange(True, False)
    lut = pv.GetColorTransferFunction(field)
    lo, hi = f.GetRange()
    if hi > 0:
        lut.RescaleTransferFunction(max(hi * 1e-3, lo if lo > 0 else hi * 1e-3), hi)
        lut.UseLogScale = 1
    disp.SetScalarBarVisibility(view, True)
    scalar_bar(view, field, field)
    view.CameraPosition = camera or [0.6, -1.2, 0.4]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    save_and_close(view, [disp], out, checks)
    print("wallStresses: rendered time %g to %s" % (t, out))


def main():
    p = argparse.ArgumentParser(prog="wallStresses.py")
    p.add_argument("xdmf")
    p.add_argument("png")
    p.add_argument("--field", default="shearPower", help="a scalar cell array to draw")
    p.add_argument("--clip", type=float, nargs=6, metavar=("X", "Y", "Z", "NX", "NY", "NZ"),
                   help="show only the side of this plane its normal points to")
    p.add_argument("--camera", type=float, nargs=3, help="camera position (looks at the origin)")
    args = p.parse_args()
    xdmf = os.path.abspath(args.xdmf)
    try:
        grids = temporal_grids(xdmf, triangles_of)
        first = ET.parse(xdmf).getroot().find("Domain/Grid/Grid")
        ARRAYS.extend(a.get("Name") for a in first.findall("Attribute"))
    except (OSError, ET.ParseError, RuntimeError, AttributeError, TypeError, ValueError) as e:
        print("wallStresses: FAIL: %s: %s" % (xdmf, e), file=sys.stderr)
        return 1
    if not grids:
        print("wallStresses: FAIL: %s holds no records" % xdmf, file=sys.stderr)
        return 1
    opened = [res for res in (check(k, m, xdmf, grids) for k, m in READERS.items()) if res]
    if opened:
        try:
            render(opened[0][0], opened[0][1], args.field, os.path.abspath(args.png),
                   args.clip, args.camera)
        except Exception as e:  # noqa: BLE001
            fail("rendering failed: %s" % e)
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
