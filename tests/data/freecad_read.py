"""Opens sharplines' CAD files in FreeCAD (Debian's freecad-python3, headless: freecadcmd -c) and
prints, on a line starting RESULT, the edges FreeCAD reads: STEP through Part.read, DXF through
its own C++ importer (Import.readDXF), the DXF's edges counted by curve type. The files come in
the environment (FC_STEP, FC_DXF; either may be empty). Run by tests/e2e/test_cad_cli.cpp."""
import json
import os

import FreeCAD
import Import
import Part

out = {}
if os.environ.get("FC_STEP"):
    shape = Part.read(os.environ["FC_STEP"])
    out["step_edges"] = len(shape.Edges)
    out["step_edge_types"] = {}
    for e in shape.Edges:
        t = type(e.Curve).__name__
        out["step_edge_types"][t] = out["step_edge_types"].get(t, 0) + 1
if os.environ.get("FC_DXF"):
    FreeCAD.newDocument("dxf")
    Import.readDXF(os.environ["FC_DXF"])
    types = {}
    for o in FreeCAD.ActiveDocument.Objects:
        shape = getattr(o, "Shape", None)
        if shape is None:
            continue
        for e in shape.Edges:
            t = type(e.Curve).__name__
            types[t] = types.get(t, 0) + 1
    out["dxf_edge_types"] = types
print("RESULT " + json.dumps(out), flush=True)
