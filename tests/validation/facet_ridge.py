#!/usr/bin/env python3
"""LIGGGHTS 3.8 against the analytic force of one sphere pressed onto a convex faceted edge.

Two flat strips meet at a convex 4-degree edge along y (the facets of a flight rim are of this
kind). A sphere of radius r is held at height r - delta above the edge line, offset x0 from it.
Its overlap with the solid is r minus its distance to the nearest surface point: the face of
the strip below it, or the edge. One touch, one Hertz force: that is the analytic answer, and
auger-dem's (tests/validation/test_mesh_contact.cpp). LIGGGHTS also counts the edge as a
contact of the other strip's triangle, which owns it (the higher triangle id), so near the edge
it adds a second Hertz force: this script runs LIGGGHTS one step from rest at each offset and
checks its force against both answers. It fails when LIGGGHTS gives the single touch (then
auger-dem's per_facet rule no longer describes LIGGGHTS) or anything else.
Exit 77 (a skip) without LIGGGHTS. Usage: facet_ridge.py WORK_DIR
"""
import math
import os
import shutil
import subprocess
import sys

E, NU, R, RHO = 2.5e7, 0.25, 0.003, 2500.0
E_STAR = 1.0 / (2.0 * (1.0 - NU * NU) / E)
THETA = math.radians(4.0)
DELTA = 1e-4
A = 0.01


def hertz(d):
    return 4.0 / 3.0 * E_STAR * math.sqrt(R) * d ** 1.5 if d > 0 else 0.0


def ridge():
    z = -A * math.tan(THETA / 2)
    return [((0, -A, 0), (A, -A, z), (A, A, z)), ((0, -A, 0), (A, A, z), (0, A, 0)),
            ((0, -A, 0), (0, A, 0), (-A, A, z)), ((0, -A, 0), (-A, A, z), (-A, -A, z))]


def analytic(x0):
    """(single touch, LIGGGHTS's per-facet sum) force vectors on the sphere."""
    h = R - DELTA
    n = (math.sin(THETA / 2), 0.0, math.cos(THETA / 2))  # normal of the x > 0 strip
    d_face = x0 * n[0] + h * n[2]
    foot_x = x0 - d_face * n[0]
    d_edge = math.hypot(x0, h)
    e = (x0 / d_edge, 0.0, h / d_edge)
    face = [hertz(R - d_face) * c for c in n]
    edge = [hertz(R - d_edge) * c for c in e]
    if foot_x <= 0:  # the edge is the nearest feature: one contact in both rules
        return edge, edge
    return face, [face[k] + edge[k] for k in range(3)]


def run_liggghts(work, x0):
    d = os.path.join(work, "x%g" % (x0 * 1e6))
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "ridge.stl"), "w") as f:
        f.write("solid ridge\n")
        for tri in ridge():
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for v in tri:
                f.write("   vertex %.12g %.12g %.12g\n" % v)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid ridge\n")
    with open(os.path.join(d, "sphere.data"), "w") as f:
        f.write("one sphere\n\n1 atoms\n2 atom types\n\n-0.02 0.02 xlo xhi\n-0.02 0.02 ylo yhi\n"
                "-0.02 0.02 zlo zhi\n\nAtoms\n\n1 1 %.12g %.12g %.12g 0 %.12g\n" % (2 * R, RHO, x0, R - DELTA))
    with open(os.path.join(d, "in.ridge"), "w") as f:
        f.write("""atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data sphere.data
neighbor 0.001 bin
fix m1 all property/global youngsModulus peratomtype {E} {E}
fix m2 all property/global poissonsRatio peratomtype {NU} {NU}
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-9
fix ridge all mesh/surface/stress file ridge.stl type 2
fix walls all wall/gran model hertz tangential history mesh n_meshes 1 meshes ridge
variable fx equal f_ridge[1]
variable fy equal f_ridge[2]
variable fz equal f_ridge[3]
fix out all print 1 "${{fx}} ${{fy}} ${{fz}}" file force.txt screen no
run 1
""".format(E=E, NU=NU))
    p = subprocess.run([os.environ.get("LIGGGHTS", "liggghts"), "-in", "in.ridge", "-log", "log.ridge"], cwd=d,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.exit("FAIL: LIGGGHTS stopped at x0 = %g: %s" % (x0, p.stdout[-400:]))
    rows = [l.split() for l in open(os.path.join(d, "force.txt")) if l.strip() and not l.startswith("#")]
    # The force of the sphere on the mesh; the mesh's on the sphere is its opposite.
    return [-float(v) for v in rows[-1]]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    if not shutil.which(os.environ.get("LIGGGHTS", "liggghts")):
        print("SKIP: liggghts not installed")
        sys.exit(77)
    work = sys.argv[1]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failed = False
    print("offset um  single touch N  per-facet N  LIGGGHTS N  LIGGGHTS / single")
    for x0 in (0.0, 1.5e-4, 3e-4, 5e-4, 1e-3):
        single, per_facet = analytic(x0)
        got = run_liggghts(work, x0)
        mag = math.sqrt(sum(c * c for c in got))
        ok = all(abs(got[k] - per_facet[k]) <= 1e-4 * max(1e-9, abs(per_facet[2])) + 1e-9 for k in range(3))
        failed = failed or not ok
        ones = math.sqrt(sum(c * c for c in single))
        print("%9.0f %15.5f %12.5f %11.5f %18.3f %s" % (x0 * 1e6, ones, math.sqrt(sum(c * c for c in per_facet)), mag,
                                                        mag / ones, "" if ok else "  <- not the per-facet sum"))
    if failed:
        sys.exit("FAIL: LIGGGHTS's force is not the per-facet sum at every offset")
    print("facet_ridge: LIGGGHTS counts the face and the edge near a convex facet edge (up to %.2fx the force of the "
          "overlap)" % max(math.sqrt(sum(c * c for c in analytic(x)[1])) / math.sqrt(sum(c * c for c in analytic(x)[0]))
                           for x in (1.5e-4, 3e-4, 5e-4)))


if __name__ == "__main__":
    main()
