"""FreeCAD TechDraw's projectEx on the four views of a `trazo sheet` (front, top, left, iso).

The README's comparison: the mesh is turned into a shape (one planar face per triangle, as
FreeCAD does with a mesh) and each view is one `TechDraw.projectEx` (OpenCascade's exact
hidden-line removal). Prints the seconds of each step (wall clock).

usage: freecadcmd -c "import sys; sys.argv=['x', 'MESH.obj']; exec(open('benches/techdraw_views.py').read())"
"""
import sys, time
import FreeCAD, Mesh, Part, TechDraw
path = sys.argv[-1]
t0 = time.time()
mesh = Mesh.Mesh(path)
shape = Part.Shape()
shape.makeShapeFromMesh(mesh.Topology, 0.05)
try:
    shape = Part.makeSolid(shape)
except Exception as e:
    print("solid failed:", e)
t1 = time.time()
print("faces", len(shape.Faces), "convert s %.2f" % (t1 - t0), flush=True)
dirs = [(0, -1, 0), (0, 0, 1), (-1, 0, 0), (1, -1, 1)]
for d in dirs:
    t = time.time()
    r = TechDraw.projectEx(shape, FreeCAD.Vector(*d))
    print("view", d, "s %.2f" % (time.time() - t), "edge groups", [len(x.Edges) if hasattr(x, 'Edges') else 0 for x in r], flush=True)
print("total s %.2f" % (time.time() - t0))
