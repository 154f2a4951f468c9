#!/usr/bin/env python3
"""Builds mg-hcp-cluster.xyz, the magnesium of the paper's Table 1: a small hcp cluster cut
from the crystal in Debian's `libavogadro-data` (crystals/elements/Mg-Magnesium.cif, COD
9008506, Wyckoff 1963). Run once by hand; the output is committed (jcf-render reads no CIF).

    python3 data/molecules/make_mg_hcp_cluster.py > data/molecules/mg-hcp-cluster.xyz

Open Babel (`obabel --fillUC strict`) applies the space group P 63/m m c and gives the unit
cell's atoms in fractional coordinates; this script replicates the cell and keeps the atoms
within CUT_RADIUS of the centre of a mid-cell atom, so the cluster is round and centred.
"""
import math
import subprocess
import sys

CIF = "/usr/share/avogadro2/crystals/elements/Mg-Magnesium.cif"
CUT_RADIUS = 6.6  # angstrom: 3 neighbour shells, about 60 atoms
REPEAT = 4


def main() -> int:
    cif = subprocess.run(["obabel", CIF, "-ocif", "--fillUC", "strict"], check=True,
                         capture_output=True, text=True).stdout
    cell, fractional = {}, []
    for line in cif.splitlines():
        parts = line.split()
        if parts and parts[0].startswith("_cell_length_") or parts and parts[0].startswith("_cell_angle_"):
            cell[parts[0]] = float(parts[1])
        elif len(parts) == 6 and parts[1] == "Mg":
            fractional.append(tuple(float(v) for v in parts[2:5]))
    a, b, c = (cell["_cell_length_" + k] for k in "abc")
    gamma = math.radians(cell["_cell_angle_gamma"])
    if cell["_cell_angle_alpha"] != 90 or cell["_cell_angle_beta"] != 90 or len(fractional) != 2:
        sys.exit("unexpected cell: want hexagonal with 2 atoms")
    va = (a, 0.0, 0.0)
    vb = (b * math.cos(gamma), b * math.sin(gamma), 0.0)
    vc = (0.0, 0.0, c)

    def cartesian(f):
        return tuple(f[0] * va[i] + f[1] * vb[i] + f[2] * vc[i] for i in range(3))

    atoms = []
    for i in range(-REPEAT, REPEAT + 1):
        for j in range(-REPEAT, REPEAT + 1):
            for k in range(-REPEAT, REPEAT + 1):
                for f in fractional:
                    atoms.append(cartesian((f[0] + i, f[1] + j, f[2] + k)))
    centre = cartesian(fractional[0])
    kept = sorted((p for p in atoms if math.dist(p, centre) <= CUT_RADIUS),
                  key=lambda p: (round(p[2], 4), round(p[1], 4), round(p[0], 4)))
    print(len(kept))
    print(f"Mg hcp cluster: atoms within {CUT_RADIUS} A of an atom of {CIF.split('/')[-1]} "
          f"(a={a} c={c} A), by data/molecules/make_mg_hcp_cluster.py")
    for p in kept:
        x, y, z = (v - centre[n] for n, v in enumerate(p))
        print(f"Mg {x:10.5f} {y:10.5f} {z:10.5f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
