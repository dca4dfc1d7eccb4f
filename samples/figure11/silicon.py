#!/usr/bin/python3
"""The paper's Figure 11 data: the valence charge density of bulk silicon, computed by Quantum
ESPRESSO (pw.x, then pp.x; the reference output quantum-espresso-data ships), on a 20^3 grid
over the fcc primitive cell, resampled onto 32 x 32 x 96 points of 1 x 1 x 3 conventional
(cubic) cells and written as a Gaussian cube.

The density is a sum of plane waves, so the resampling is exact Fourier interpolation: the
grid's discrete Fourier coefficients evaluated at the new points (not a blend of neighbours).

usage: silicon.py SICHARGE[.gz] OUT.cube
"""
import gzip
import sys

import numpy as np


def read_filplot(path):
    """QE's pp.x intermediate file: header, species, atoms (in units of the lattice constant),
    then nr1 * nr2 * nr3 values, the first index fastest."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = f.read().split("\n")
    dims = [int(x) for x in lines[1].split()]
    nr = dims[3:6]
    nat, ntyp = dims[6], dims[7]
    cell = lines[2].split()
    ibrav, alat = int(cell[0]), float(cell[1])
    if ibrav != 2:
        sys.exit(f"{path}: ibrav {ibrav}; this converter knows the fcc lattice (ibrav 2) only")
    values = np.array(" ".join(lines[4 + ntyp + nat:]).split(), dtype=float)
    if values.size != nr[0] * nr[1] * nr[2]:
        sys.exit(f"{path}: {values.size} values for a {nr} grid")
    return alat, values.reshape(nr[2], nr[1], nr[0]).transpose(2, 1, 0)  # [i, j, k]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, rho = read_filplot(sys.argv[1])
    n = rho.shape[0]
    # QE's fcc primitive vectors (ibrav 2), as columns.
    prim = a / 2 * np.array([[-1, 0, -1], [0, 1, 1], [1, 1, 0]], dtype=float)
    recip = 2 * np.pi * np.linalg.inv(prim)  # rows: reciprocal vectors b_i, b_i . a_j = 2 pi delta
    coeff = np.fft.fftn(rho) / rho.size
    m = np.fft.fftfreq(n, 1.0 / n)  # integer frequencies
    mi, mj, mk = np.meshgrid(m, m, m, indexing="ij")
    g = (mi.ravel()[:, None] * recip[0] + mj.ravel()[:, None] * recip[1] + mk.ravel()[:, None] * recip[2])
    c = coeff.ravel()

    size = (32, 32, 96)  # points over 1 x 1 x 3 conventional cells
    axes = [np.arange(s) * a / 32 for s in size]
    ex = np.exp(1j * np.outer(g[:, 0], axes[0]))  # [G, i]
    ey = np.exp(1j * np.outer(g[:, 1], axes[1]))
    ez = np.exp(1j * np.outer(g[:, 2], axes[2]))
    out = np.empty(size)
    for k in range(size[2]):
        out[:, :, k] = ((ex * (c * ez[:, k])[:, None]).T @ ey).real

    # The diamond structure: fcc sites and the same shifted by a quarter of the diagonal.
    atoms = []
    for cz in range(3):
        for base in [(0, 0, 0), (0, .5, .5), (.5, 0, .5), (.5, .5, 0)]:
            for shift in [(0, 0, 0), (.25, .25, .25)]:
                atoms.append([a * (base[0] + shift[0]), a * (base[1] + shift[1]), a * (base[2] + shift[2] + cz)])
    with open(sys.argv[2], "w") as f:
        f.write(" bulk silicon, valence charge density (Quantum ESPRESSO, PP example 1)\n")
        f.write(" 1 x 1 x 3 conventional cells, Fourier-resampled from the fcc primitive cell\n")
        f.write(f"{len(atoms):5d} {0:12.6f} {0:12.6f} {0:12.6f}\n")
        for axis, s in enumerate(size):
            v = [0.0, 0.0, 0.0]
            v[axis] = a / 32
            f.write(f"{s:5d} {v[0]:12.6f} {v[1]:12.6f} {v[2]:12.6f}\n")
        for p in atoms:
            f.write(f"   14 {14.0:12.6f} {p[0]:12.6f} {p[1]:12.6f} {p[2]:12.6f}\n")
        flat = out.reshape(-1)  # z fastest, as a cube stores it
        for start in range(0, flat.size, 6):
            f.write(" ".join(f"{x:13.5E}" for x in flat[start:start + 6]) + "\n")
    print(f"{sys.argv[2]}: {size[0]}x{size[1]}x{size[2]}, values {out.min():.4f} to {out.max():.4f}")


if __name__ == "__main__":
    main()
