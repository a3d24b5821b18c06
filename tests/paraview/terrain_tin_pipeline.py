"""The TerrainTIN plugin in a ParaView pipeline, as a user runs it.

Usage: pvbatch|pvpython terrain_tin_pipeline.py PLUGIN POINTS.xyz REFERENCE.off OUTDIR MODE
  PLUGIN     the built TerrainTIN.so
  POINTS     terrain points made by tin-datagen (x y z lines, '#' comments)
  REFERENCE  `tin build POINTS -o REFERENCE.off` (the CLI, tested against CGAL)
  MODE       serial: check the output, the edit script and Undo/Redo, save a .vtp
             mpi:    the same TIN under `mpiexec -n 2 pvbatch` (gathered to rank 0)
             render: a picture of the TIN coloured by elevation (needs an X server)
             gui:    run inside the paraview client (--script): the filter is found
Exits non-zero (with the reason) when a check fails. The paraview client
passes no arguments to a --script: there they come from the environment
variable TIN_PV_ARGS, separated by '|'.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (ParaView's scripting API)
from paraview import servermanager


def fail(message):
    print("FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def points_as_csv(xyz_path, csv_path):
    """The points with a header, which ParaView's CSV reader wants."""
    with open(xyz_path) as source, open(csv_path, "w") as target:
        target.write("x,y,z\n")
        for line in source:
            line = line.split("#")[0].strip()
            if line:
                target.write(",".join(line.split()) + "\n")


def reference_triangles(off_path):
    with open(off_path) as f:
        words = [line.split() for line in f if line.strip() and not line.startswith("#")]
    assert words[0] == ["OFF"], "not an OFF file"
    nv, nf = int(words[1][0]), int(words[1][1])
    vertices = [(float(w[0]), float(w[1])) for w in words[2:2 + nv]]
    return {canonical([vertices[int(i)] for i in w[1:4]]) for w in words[2 + nv:2 + nv + nf]}


def canonical(corners):
    k = corners.index(min(corners))
    return tuple(corners[k:] + corners[:k])


def output_triangles(mesh):
    polys = mesh.GetPolys()
    ids = polys.GetConnectivityArray()
    offsets = polys.GetOffsetsArray()
    points = mesh.GetPoints()
    triangles = set()
    for c in range(polys.GetNumberOfCells()):
        begin, end = int(offsets.GetValue(c)), int(offsets.GetValue(c + 1))
        if end - begin != 3:
            fail("cell %d has %d points" % (c, end - begin))
        corners = [points.GetPoint(int(ids.GetValue(k)))[:2] for k in range(begin, end)]
        triangles.add(canonical(corners))
    return triangles


def field(mesh, name):
    array = mesh.GetFieldData().GetAbstractArray(name)
    if array is None:
        fail("no field data array " + name)
    return array.GetValue(0)


def pipeline(plugin, xyz, outdir):
    LoadPlugin(plugin, remote=False, ns=globals())
    csv = os.path.join(outdir, "points.csv")
    points_as_csv(xyz, csv)
    reader = CSVReader(FileName=[csv])
    points = TableToPoints(Input=reader, XColumn="x", YColumn="y", ZColumn="z", KeepAllDataArrays=1)
    tin = TerrainTIN(Input=points)  # noqa: F405 (made by LoadPlugin)
    return points, tin


def check_serial(plugin, xyz, reference, outdir):
    _, tin = pipeline(plugin, xyz, outdir)
    tin.UpdatePipeline()
    mesh = servermanager.Fetch(tin)
    expected = reference_triangles(reference)
    got = output_triangles(mesh)
    if got != expected:
        fail("the TIN differs from tin build's: %d triangles against %d, %d in common"
             % (len(got), len(expected), len(got & expected)))
    if mesh.GetCellData().GetArray("Slope") is None:
        fail("no Slope cell array")
    built_version = field(mesh, "TIN_Version")

    # Survey edits through the edit script, then Undo and Redo buttons.
    tin.EditScript = "add S1 0.5 0.5 1.0\nadd S2 0.25 0.75 0.5\n"
    tin.UpdatePipeline()
    mesh = servermanager.Fetch(tin)
    if field(mesh, "TIN_Version") != built_version + 2:
        fail("the edit script did not make two versions")
    if field(mesh, "TIN_LastOperation") != "script":
        fail("the last operation is not the script")
    edited_points = field(mesh, "TIN_Points")
    tin.SMProxy.InvokeCommand("Undo")
    tin.UpdatePipeline()
    mesh = servermanager.Fetch(tin)
    if field(mesh, "TIN_Points") != edited_points - 1:
        fail("Undo did not remove the last added point")
    tin.SMProxy.InvokeCommand("Undo")
    tin.UpdatePipeline()
    if output_triangles(servermanager.Fetch(tin)) != expected:
        fail("two Undos do not give the original TIN back")
    tin.SMProxy.InvokeCommand("Redo")
    tin.UpdatePipeline()
    mesh = servermanager.Fetch(tin)
    if field(mesh, "TIN_Points") != edited_points - 1:
        fail("Redo did not bring the first point back")
    # Saved like any ParaView output.
    saved = os.path.join(outdir, "terrain-tin.vtp")
    SaveData(saved, proxy=tin)
    if not os.path.getsize(saved):
        fail("nothing saved")
    print("serial: %d triangles equal to tin build's; edit script, Undo, Redo and SaveData work" % len(expected))


def check_mpi(plugin, xyz, reference, outdir):
    controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
    ranks = controller.GetNumberOfProcesses()
    if ranks < 2:
        fail("expected to run under mpiexec -n 2, found %d rank(s)" % ranks)
    _, tin = pipeline(plugin, xyz, outdir)
    tin.UpdatePipeline()
    mesh = servermanager.Fetch(tin)  # Gathered to rank 0.
    expected = reference_triangles(reference)
    got = output_triangles(mesh)
    if got != expected:
        fail("under MPI the TIN differs from the serial one: %d triangles against %d" % (len(got), len(expected)))
    print("mpi: %d ranks, %d triangles equal to the serial TIN" % (ranks, len(expected)))


def check_render(plugin, xyz, outdir, view=None):
    _, tin = pipeline(plugin, xyz, outdir)
    if view is None:
        view = CreateView("RenderView")
        view.ViewSize = [1024, 768]
    view.OrientationAxesVisibility = 0
    display = Show(tin, view)
    ColorBy(display, ("POINTS", "z"))
    display.RescaleTransferFunctionToDataRange(True)
    display.SetScalarBarVisibility(view, True)
    lut = GetColorTransferFunction("z")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    view.CameraPosition = [0.5, -1.2, 1.6]
    view.CameraFocalPoint = [0.5, 0.5, 0.0]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    Render(view)
    picture = os.path.join(outdir, "terrain-tin.png")
    SaveScreenshot(picture, view, ImageResolution=[1024, 768])
    if not os.path.exists(picture) or os.path.getsize(picture) < 20000:
        fail("the picture is missing or nearly empty")
    print("render: wrote " + picture)


def check_gui(plugin, xyz, outdir):
    # PV_PLUGIN_PATH made the client load the plugin at start-up. The client
    # ignores a script's exit status, so success leaves a marker file.
    marker = os.path.join(outdir, "gui-passed")
    if os.path.exists(marker):
        os.remove(marker)
    if "TerrainTIN" not in dir(servermanager.filters):
        fail("the TerrainTIN filter is not known to the GUI")
    check_render(plugin, xyz, outdir, GetActiveViewOrCreate("RenderView"))
    with open(marker, "w") as f:
        f.write("the TerrainTIN filter ran in the paraview client\n")
    print("gui: the TerrainTIN filter is in the client")


def main(argv):
    if len(argv) < 6 and "TIN_PV_ARGS" in os.environ:
        argv = [argv[0] if argv else "terrain_tin_pipeline.py"] + os.environ["TIN_PV_ARGS"].split("|")
    if len(argv) != 6:
        fail(__doc__)
    plugin, xyz, reference, outdir, mode = argv[1:]
    os.makedirs(outdir, exist_ok=True)
    if mode == "serial":
        check_serial(plugin, xyz, reference, outdir)
    elif mode == "mpi":
        check_mpi(plugin, xyz, reference, outdir)
    elif mode == "render":
        check_render(plugin, xyz, outdir)
    elif mode == "gui":
        check_gui(plugin, xyz, outdir)
    else:
        fail("unknown mode " + mode)


main(sys.argv)
