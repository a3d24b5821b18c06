"""A picture of a terrain TIN, made with the TerrainTIN plugin in pvbatch.

  xvfb-run -a pvbatch --force-offscreen-rendering plugin/examples/terrain_picture.py \
      POINTS.xyz OUT.png [PLUGIN.so]

POINTS: x y z lines ('#' comments), as tin-datagen writes them. Without
PLUGIN the plugin must already be loaded (PV_PLUGIN_PATH). The TIN is
coloured by elevation and shaded; its statistics are printed.
"""
import os
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

if len(sys.argv) not in (3, 4):
    sys.exit(__doc__)
points_path, picture = sys.argv[1], sys.argv[2]
if len(sys.argv) == 4:
    LoadPlugin(sys.argv[3], remote=False, ns=globals())

# ParaView's CSV reader wants a header and one delimiter.
csv = os.path.join(tempfile.mkdtemp(), "points.csv")
with open(points_path) as source, open(csv, "w") as target:
    target.write("x,y,elevation\n")
    for line in source:
        line = line.split("#")[0].strip()
        if line:
            target.write(",".join(line.split()) + "\n")

points = TableToPoints(Input=CSVReader(FileName=[csv]), XColumn="x", YColumn="y", ZColumn="elevation",
                       KeepAllDataArrays=1)
tin = TerrainTIN(Input=points, ElevationArray="elevation")  # noqa: F405
tin.UpdatePipeline()
fields = servermanager.Fetch(tin).GetFieldData()
print("TIN: %d points, %d triangles, %d edge swaps" % tuple(
    fields.GetArray(name).GetValue(0) for name in ("TIN_Points", "TIN_Triangles", "TIN_EdgeSwaps")))

view = CreateView("RenderView")
view.ViewSize = [1280, 800]
view.OrientationAxesVisibility = 0
display = Show(tin, view)
ColorBy(display, ("POINTS", "elevation"))
display.RescaleTransferFunctionToDataRange(True)
display.SetScalarBarVisibility(view, True)
GetColorTransferFunction("elevation").ApplyPreset("Viridis (matplotlib)", True)
bounds = servermanager.Fetch(tin).GetBounds()
cx, cy = (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2])
view.CameraFocalPoint = [cx, cy, 0]
view.CameraPosition = [cx, cy - 1.4 * size, 1.1 * size]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
SaveScreenshot(picture, view, ImageResolution=[1280, 800])
print("wrote " + picture)
