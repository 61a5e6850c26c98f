#!/usr/bin/python3
"""VTK itself (the library ParaView reads with, Debian's python3-vtk9) reads the frames blunt
writes: the compressed frame of the steel bar has every array, the right cell type, and the tip's
displacement that of histories.csv at the frame's time, to the Float32 it is stored in.

usage: vtk_reads_frames.py BLUNT SOURCE_DIR SCRATCH"""
import csv
import os
import shutil
import subprocess
import sys

import vtk

blunt, source, scratch = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
out = os.path.join(scratch, "bar")
subprocess.run([blunt, "run", os.path.join(source, "cases/examples/steel_bar.toml"), "-o", out,
                "-q", "--no-figures"], check=True)
failures = []

def check(ok, what):
    if not ok:
        failures.append(what)

frame = os.path.join(out, "frames", "frame_0003.vtu")
with open(frame, "rb") as f:
    check(b'compressor="vtkZLibDataCompressor"' in f.read(400), "the frame is not compressed")
reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(frame)
reader.Update()
check(reader.GetErrorCode() == 0, "VTK reported an error")
grid = reader.GetOutput()
check(grid.GetNumberOfCells() == 480 and grid.GetNumberOfPoints() == 189,
      "cells / points: %d / %d" % (grid.GetNumberOfCells(), grid.GetNumberOfPoints()))
check(all(grid.GetCellType(i) == 10 for i in range(grid.GetNumberOfCells())), "not all tetrahedra")
cells = grid.GetCellData()
for name in ("part", "alive", "plastic_strain", "pressure", "von_mises", "cauchy_stress"):
    check(cells.GetArray(name) is not None, "no cell array " + name)
check(cells.GetArray("cauchy_stress").GetNumberOfComponents() == 6, "stress is not 6 components")
points = grid.GetPointData()
displacement = points.GetArray("displacement")
check(displacement is not None and displacement.GetDataTypeAsString() == "float",
      "no Float32 displacement")
check(points.GetArray("velocity") is not None, "no velocity")
time = grid.GetFieldData().GetArray("TimeValue").GetValue(0)

# The tip node (100, 5, 5) mm: its ux in the frame against the history row at that time.
tip = min(range(grid.GetNumberOfPoints()),
          key=lambda i: sum((a - b) ** 2 for a, b in
                            zip([grid.GetPoint(i)[k] - displacement.GetTuple3(i)[k]
                                 for k in range(3)], (0.1, 0.005, 0.005))))
with open(os.path.join(out, "histories.csv")) as f:
    rows = {float(r["time"]): float(r["tip.ux"]) for r in csv.DictReader(f)}
nearest = min(rows, key=lambda t: abs(t - time))
check(abs(nearest - time) < 1e-12, "no history row at the frame's time %g" % time)
check(abs(displacement.GetTuple3(tip)[0] - rows[nearest]) <= 1e-7 * abs(rows[nearest]),
      "tip ux %r in the frame, %r in histories.csv" % (displacement.GetTuple3(tip)[0],
                                                       rows[nearest]))
shutil.rmtree(scratch, ignore_errors=True)
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("VTK %s read %s: %d cells, tip ux %.6g m at %.6g s" %
      (vtk.vtkVersion.GetVTKVersion(), frame, grid.GetNumberOfCells(), rows[nearest], time))
