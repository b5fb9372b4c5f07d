#!/usr/bin/python3
"""Opens a deckflow.xdmf in ParaView (pvpython, under xvfb-run when it is there) and checks it
against its deckflow.h5 read with h5py: the grid lies in the deck's x-y plane at the deck's
coordinates (bounds from /grid/x, /grid/y and the bed), the time steps are /fields/time, and at
one wet cell and time the depth is /fields/h and the velocity vector is (hu/h, hv/h, 0).

    /usr/bin/python3 paraview_check.py deckflow.h5     # exit 0 pass, 1 fail, 77 skip (no pvpython)

tests/deckflow/stage_paraview.cpp runs it; docs/deckflow.md ("Viewing in ParaView") says how.
"""
import json
import os
import shutil
import subprocess
import sys

SKIP = 77


def in_paraview(xdmf, k, i, j):
    # Runs inside pvpython: the reader ParaView picks for .xdmf by default, data at time index k.
    from paraview import simple
    r = simple.OpenDataFile(xdmf)
    times = list(r.TimestepValues)
    r.UpdatePipeline(times[k])
    d = r.GetClientSideObject().GetOutputDataObject(0)
    nx = d.GetDimensions()[0] - 1
    cell = i + j * nx  # VTK structured cells: x fastest
    cd = d.GetCellData()
    out = {"reader": r.GetXMLName(), "class": d.GetClassName(), "bounds": list(d.GetBounds()),
           "dims": list(d.GetDimensions()), "times": times, "arrays": [cd.GetArrayName(n) for n in range(cd.GetNumberOfArrays())],
           "h": cd.GetArray("h").GetTuple1(cell) if cd.GetArray("h") else None,
           "velocity": list(cd.GetArray("velocity").GetTuple3(cell)) if cd.GetArray("velocity") else None,
           "velocity_components": cd.GetArray("velocity").GetNumberOfComponents() if cd.GetArray("velocity") else 0}
    print("PVJSON " + json.dumps(out))


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "--in-paraview":
        in_paraview(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]))
        return 0
    h5 = os.path.abspath(sys.argv[1])
    pv = shutil.which("pvpython")
    if not pv:
        print("pvpython not found (apt-get install paraview xvfb): ParaView check skipped")
        return SKIP
    import h5py
    import numpy as np
    with h5py.File(h5, "r") as f:
        x, y = f["/grid/x"][...], f["/grid/y"][...]
        mask, zb = f["/grid/mask"][...], f["/grid/z_bed"][...]
        ft = f["/fields/time"][...]
        h, hu, hv = f["/fields/h"][...], f["/fields/hu"][...], f["/fields/hv"][...]
        dx, dy = float(f.attrs["dx"]), float(f.attrs["dy"])
        node_z = f["/grid/node_xyz"][..., 2]
    # The wettest moving cell of the field with the most water (not the first: times must map).
    k = int(np.argmax(h.reshape(len(ft), -1).sum(axis=1)))
    speed = np.where(h[k] > 1e-3, np.hypot(hu[k], hv[k]) / np.maximum(h[k], 1e-30), 0.0)
    j, i = np.unravel_index(int(np.argmax(speed)), speed.shape)
    if k == 0 or speed[j, i] <= 0:
        print(f"FAIL: {h5} holds no moving water to compare")
        return 1
    xdmf = os.path.splitext(h5)[0] + ".xdmf"
    cmd = [pv, os.path.abspath(__file__), "--in-paraview", xdmf, str(k), str(i), str(j)]
    if shutil.which("xvfb-run") and not os.environ.get("DISPLAY"):
        cmd = ["xvfb-run", "-a"] + cmd
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    lines = [l for l in run.stdout.splitlines() if l.startswith("PVJSON ")]
    if run.returncode or not lines:
        print(f"FAIL: pvpython exit {run.returncode}\n{run.stdout}\n{run.stderr}")
        return 1
    pvd = json.loads(lines[-1][7:])
    fails = []

    def near(name, got, want, tol):
        if got is None or abs(got - want) > tol:
            fails.append(f"{name}: ParaView {got}, deckflow.h5 {want} (tolerance {tol:g})")

    # z: the deck surface, node heights averaged from the deck cells' beds, so within their range.
    deck_z = zb[mask == 1]
    if node_z.min() < deck_z.min() - 1e-12 or node_z.max() > deck_z.max() + 1e-12:
        fails.append(f"node z {node_z.min()}..{node_z.max()} outside the deck bed {deck_z.min()}..{deck_z.max()}")
    want = [x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2, node_z.min(), node_z.max()]
    for n, name in enumerate(["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"]):
        near(name, pvd["bounds"][n], want[n], 1e-6 * (1 + abs(want[n])))
    if pvd["dims"] != [len(x) + 1, len(y) + 1, 1]:
        fails.append(f"node dimensions {pvd['dims']}, expected {[len(x) + 1, len(y) + 1, 1]} (x, y, z)")
    if len(pvd["times"]) != len(ft) or max(abs(a - b) for a, b in zip(pvd["times"], ft)) > 1e-9:
        fails.append(f"time steps {len(pvd['times'])}, expected /fields/time ({len(ft)})")
    for a in ("h", "velocity", "hu", "hv", "z_bed", "mask"):
        if a not in pvd["arrays"]:
            fails.append(f"cell array {a} missing (ParaView read {pvd['arrays']})")
    near("h", pvd["h"], float(h[k, j, i]), 1e-7 * float(h[k, j, i]))
    if pvd["velocity_components"] != 3:
        fails.append(f"velocity has {pvd['velocity_components']} components, expected 3")
    else:
        u, v = float(hu[k, j, i]) / float(h[k, j, i]), float(hv[k, j, i]) / float(h[k, j, i])
        near("u", pvd["velocity"][0], u, 1e-6 * (1 + abs(u)))
        near("v", pvd["velocity"][1], v, 1e-6 * (1 + abs(v)))
        near("w", pvd["velocity"][2], 0.0, 0.0)
    print(f"{pvd['reader']} {pvd['class']}: bounds {['%.4g' % b for b in pvd['bounds']]}, {len(pvd['times'])} times; "
          f"cell (i {i}, j {j}) at t = {ft[k]:.3f} s: h {pvd['h']} m, velocity {pvd['velocity']} m/s")
    for msg in fails:
        print("FAIL: " + msg)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
