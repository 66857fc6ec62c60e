#!/usr/bin/env python3
"""Writes CalculiX decks for the tissue cube and its load cases, runs ccx, and stores
the reference displacements and natural frequencies the FEM tests compare against.

The mesh is needlesteer's `Mesh::cube(0.1, cells)`, rebuilt here node for node: the
cube [0, 0.1]^3 m with `cells` hexahedra per side, node (i, j, k) at index
(i n + j) n + k with n = cells + 1, each hex split into 6 tetrahedra around its main
diagonal (Freudenthal), oriented to a positive volume (CalculiX C3D4 ordering). The
bottom face y = 0 is fixed in all three directions. The material is the Figure 8
scene's: E = 60 kPa, nu = 0.45, rho = 1000 kg/m^3. SI units throughout.

Load cases (static, linear):
  point    a force (0, -1, 0) N on the top-centre node (0.05, 0.1, 0.05) m;
  gravity  the body force rho g, g = 9.81 m/s^2 along -y (*DLOAD GRAV);
  corner   a lateral force (1, 0, 0.5) N on the corner node (0.1, 0.1, 0.1) m.
Then the lowest 6 natural frequencies (*FREQUENCY). CalculiX 2.20 integrates the C3D4
mass matrix at the element centroid (rho V / 16 for every pair of element nodes): the
tests reproduce its frequencies with that rule to 1e-5, and compare the simulator's
lumped masses separately.

Regenerate the committed data (needs `ccx`, Debian package calculix-ccx 2.20):

    python3 validation/calculix/make_reference.py --cells 8 \
        --out crates/needlesteer-fem/tests/data/calculix
    python3 validation/calculix/make_reference.py --cells 12 \
        --out crates/needlesteer-fem/tests/data/calculix/cells12

It writes u_point.csv, u_gravity.csv, u_corner.csv (node, ux, uy, uz as ccx prints
them, m) and frequencies.csv (mode, frequency in Hz), and keeps the decks and ccx's
output in a scratch folder (--work).
"""

import argparse
import os
import re
import shutil
import subprocess
import tempfile

SIZE = 0.1
E, NU, RHO, G = 60000.0, 0.45, 1000.0, 9.81
PERMS = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]


def cube(cells):
    n = cells + 1
    h = SIZE / cells
    nid = lambda i, j, k: (i * n + j) * n + k
    nodes = [(i * h, j * h, k * h) for i in range(n) for j in range(n) for k in range(n)]
    tets = []
    for i in range(cells):
        for j in range(cells):
            for k in range(cells):
                for p in PERMS:
                    c = [i, j, k]
                    t = [nid(*c)]
                    for axis in p:
                        c[axis] += 1
                        t.append(nid(*c))
                    if volume(nodes, t) < 0.0:
                        t[2], t[3] = t[3], t[2]
                    tets.append(t)
    return nodes, tets


def volume(nodes, t):
    a, b, c, d = (nodes[v] for v in t)
    u = [b[m] - a[m] for m in range(3)]
    v = [c[m] - a[m] for m in range(3)]
    w = [d[m] - a[m] for m in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
            + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0


def nearest(nodes, p):
    return min(range(len(nodes)), key=lambda i: sum((nodes[i][m] - p[m]) ** 2 for m in range(3)))


def deck(nodes, tets, step):
    out = ["*HEADING", "needlesteer tissue cube", "*NODE, NSET=NALL"]
    out += [f"{i + 1}, {x:.17g}, {y:.17g}, {z:.17g}" for i, (x, y, z) in enumerate(nodes)]
    out.append("*ELEMENT, TYPE=C3D4, ELSET=EALL")
    out += [f"{e + 1}, {t[0] + 1}, {t[1] + 1}, {t[2] + 1}, {t[3] + 1}" for e, t in enumerate(tets)]
    bottom = [i + 1 for i, p in enumerate(nodes) if p[1] <= 1e-12]
    out.append("*NSET, NSET=BOTTOM")
    out += [", ".join(str(b) for b in bottom[k:k + 8]) for k in range(0, len(bottom), 8)]
    out += ["*BOUNDARY", "BOTTOM, 1, 3",
            "*MATERIAL, NAME=TISSUE", "*ELASTIC", f"{E}, {NU}", "*DENSITY", f"{RHO}",
            "*SOLID SECTION, ELSET=EALL, MATERIAL=TISSUE"]
    out += step
    return "\n".join(out) + "\n"


def static_step(loads):
    return ["*STEP", "*STATIC"] + loads + ["*NODE PRINT, NSET=NALL", "U", "*END STEP"]


def run(work, name, text):
    with open(os.path.join(work, name + ".inp"), "w") as f:
        f.write(text)
    subprocess.run(["ccx", "-i", name], cwd=work, check=True, capture_output=True)
    with open(os.path.join(work, name + ".dat")) as f:
        return f.read()


NUM = r"[-+]?\d\.\d+E[-+]\d+"


def displacements(dat):
    rows = re.findall(rf"^\s*(\d+)\s+({NUM})\s+({NUM})\s+({NUM})\s*$", dat, re.M)
    return [(int(n) - 1, ux, uy, uz) for n, ux, uy, uz in rows]


def frequencies(dat):
    block = dat.split("E I G E N V A L U E   O U T P U T")[1]
    rows = re.findall(rf"^\s*(\d+)\s+({NUM})\s+({NUM})\s+({NUM})\s+({NUM})\s*$", block, re.M)
    return [(int(m), hz) for m, _, _, hz, _ in rows]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, default=8)
    ap.add_argument("--out", required=True)
    ap.add_argument("--work", default=None, help="scratch folder for decks and ccx output")
    a = ap.parse_args()
    if shutil.which("ccx") is None:
        raise SystemExit("ccx not found: apt-get install calculix-ccx")
    work = a.work or tempfile.mkdtemp(prefix="needlesteer-ccx-")
    os.makedirs(work, exist_ok=True)
    os.makedirs(a.out, exist_ok=True)
    nodes, tets = cube(a.cells)
    top = nearest(nodes, (0.05, 0.1, 0.05)) + 1
    corner = nearest(nodes, (0.1, 0.1, 0.1)) + 1
    cases = {
        "point": ["*CLOAD", f"{top}, 2, -1.0"],
        "gravity": ["*DLOAD", f"EALL, GRAV, {G}, 0., -1., 0."],
        "corner": ["*CLOAD", f"{corner}, 1, 1.0", f"{corner}, 3, 0.5"],
    }
    for name, loads in cases.items():
        u = displacements(run(work, name, deck(nodes, tets, static_step(loads))))
        assert len(u) == len(nodes), f"{name}: {len(u)} rows for {len(nodes)} nodes"
        with open(os.path.join(a.out, f"u_{name}.csv"), "w") as f:
            f.write("node,ux,uy,uz\n")
            f.writelines(f"{n},{x},{y},{z}\n" for n, x, y, z in u)
    freq = frequencies(run(work, "frequency", deck(nodes, tets, ["*STEP", "*FREQUENCY", "6", "*END STEP"])))
    assert len(freq) == 6, freq
    with open(os.path.join(a.out, "frequencies.csv"), "w") as f:
        f.write("mode,frequency_hz\n")
        f.writelines(f"{m},{hz}\n" for m, hz in freq)
    print(f"wrote {a.out} (ccx work folder {work})")


if __name__ == "__main__":
    main()
