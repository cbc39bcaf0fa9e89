"""Reads a DXF with ezdxf (Debian's python3-ezdxf) and prints what the CAD tests check, as JSON:
the entity count per type and layer, the end points of every LINE, ARC (in world
coordinates, through its OCS) and SPLINE, the extrusion of every ARC and CIRCLE, the closed
splines, and the errors of ezdxf's audit. Run by tests/e2e/test_cad_cli.cpp."""
import json
import sys

import ezdxf

doc = ezdxf.readfile(sys.argv[1])
auditor = doc.audit()
out = {"types": {}, "layers": {}, "ends": [], "extrusions": [], "closed_splines": 0,
       "radii": [], "audit_errors": len(auditor.errors), "version": doc.dxfversion}
for e in doc.modelspace():
    t = e.dxftype()
    out["types"][t] = out["types"].get(t, 0) + 1
    out["layers"][e.dxf.layer] = out["layers"].get(e.dxf.layer, 0) + 1
    if t == "LINE":
        out["ends"] += [list(e.dxf.start), list(e.dxf.end)]
    elif t == "ARC":
        out["ends"] += [list(e.start_point), list(e.end_point)]
        out["extrusions"].append(list(e.dxf.extrusion))
        out["radii"].append(e.dxf.radius)
    elif t == "CIRCLE":
        out["extrusions"].append(list(e.dxf.extrusion))
        out["radii"].append(e.dxf.radius)
    elif t == "SPLINE":
        cp = [list(p) for p in e.control_points]
        if max(abs(a - b) for a, b in zip(cp[0], cp[-1])) < 1e-12:
            out["closed_splines"] += 1
        else:
            out["ends"] += [cp[0], cp[-1]]
print(json.dumps(out))
