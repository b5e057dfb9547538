#!/usr/bin/python3
"""Writes a granmix bed (CSV: x,y,z,vx,vy,vz,wx,wy,wz,r) as a LAMMPS data file plus one input
script per normal law, with the paper scene's contact constants mapped onto LAMMPS's
pair gran/hooke/history and gran/hertz/history (LAMMPS 29 Sep 2021, Debian's 20220106).

  make_lammps.py --bed BED.csv --out DIR [--scene apps/scenes/paper.toml] [--replicas K]

Writes DIR/bed.data, DIR/in.hooke, DIR/in.hertz and DIR/mapping.json. Run e.g.
  lmp -in DIR/in.hooke -var warmup 500 -var steps 2000 -log none -nocite

The scene: box planes x-, x+, y-, z-, z+ (open top) as three `fix wall/gran` (xplane, yplane,
zplane); the stirrer bar as `fix wall/gran/region` on a `region block ... side out move v_bx
NULL NULL`, v_bx the paper's triangle wave (0.1 m stroke, 20 s period) from t = 0 at x = 0.03;
gravity `fix gravity`; velocity Verlet `fix nve/sphere`; dt, skin as in the scene.

Contact law mapping (granmix: include/granmix/contact_law.hpp; LAMMPS: pair_gran_*.cpp):
  granmix Hooke  F_n = k_n r h - m gamma_n v_n,         F_t = -(k_t sqrt(r h) d + m gamma_t v_t)
  LAMMPS  hooke  F_n = Kn h - m gamma_n v_n,            F_t = -(Kt d + m gamma_t v_t)
     => Kn = k_n <r>,  Kt = k_t <sqrt(r h)>,  gamma_n, gamma_t, xmu unchanged
  granmix Hertz  F_n = k_n h sqrt(r h) - m gamma_n v_n, F_t = -(k_t sqrt(r h) d + m gamma_t v_t)
  LAMMPS  hertz  F_n = sqrt(r h) (Kn h - m gamma_n v_n), F_t = -sqrt(r h) (Kt d + m gamma_t v_t)
     => Kn = k_n,  Kt = k_t,  gamma_n -> gamma_n / <sqrt(r h)>, gamma_t -> gamma_t / <sqrt(r h)>
with k_n = (4/3) E / (2 (1 - nu)), k_t = (8/3) G / (2 - nu), r the reduced radius (a pair) or the
particle radius (a wall; LAMMPS's walls also use m_eff = m_i and r_i), h the overlap, and <.> the
mean over the contacts of this bed (pairs for the pair style, plane and bar contacts for the
walls), so that the forces agree at a representative contact.
"""
import argparse
import json
import math
import os
import sys
import tomllib


def read_bed(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        col = {name: k for k, name in enumerate(header)}
        for line in f:
            if not line.strip():
                continue
            v = [float(t) for t in line.split(",")]
            rows.append(tuple(v[col[c]] for c in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "r")))
    return rows


def contact_stats(bed, planes, bar_lo, bar_hi):
    """Means over touching pairs and over touching walls/bar: r, sqrt(r h), h; and counts."""
    rmax = max(p[9] for p in bed)
    edge = 2 * rmax
    cells = {}
    for i, p in enumerate(bed):
        cells.setdefault((int(p[0] // edge), int(p[1] // edge), int(p[2] // edge)), []).append(i)
    pr = ps = ph = 0.0
    npair = 0
    for (cx, cy, cz), members in cells.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    other = cells.get((cx + dx, cy + dy, cz + dz))
                    if not other:
                        continue
                    for i in members:
                        xi, yi, zi, ri = bed[i][0], bed[i][1], bed[i][2], bed[i][9]
                        for j in other:
                            if j <= i:
                                continue
                            q = bed[j]
                            d2 = (xi - q[0]) ** 2 + (yi - q[1]) ** 2 + (zi - q[2]) ** 2
                            s = ri + q[9]
                            if d2 < s * s:
                                h = s - math.sqrt(d2)
                                r = ri * q[9] / s
                                pr += r
                                ps += math.sqrt(r * h)
                                ph += h
                                npair += 1
    wr = ws = wh = 0.0
    nwall = 0
    for p in bed:
        r = p[9]
        hs = []
        for axis, pos, inward in planes:
            dist = inward * (p[axis] - pos)
            if r - dist > 0:
                hs.append(r - dist)
        # bar: closest point of the box
        q = [min(max(p[a], bar_lo[a]), bar_hi[a]) for a in range(3)]
        dist = math.sqrt(sum((p[a] - q[a]) ** 2 for a in range(3)))
        if r - dist > 0:
            hs.append(r - dist)
        for h in hs:
            wr += r
            ws += math.sqrt(r * h)
            wh += h
            nwall += 1
    return {
        "pair_contacts": npair,
        "pair_mean_r": pr / npair,
        "pair_mean_sqrt_rh": ps / npair,
        "pair_mean_h": ph / npair,
        "wall_contacts": nwall,
        "wall_mean_r": wr / nwall,
        "wall_mean_sqrt_rh": ws / nwall,
        "wall_mean_h": wh / nwall,
    }


def material(m):
    kn = (4.0 / 3.0) * m["youngs_modulus"] / (2.0 * (1.0 - m["poisson_ratio"]))
    kt = (8.0 / 3.0) * m["shear_modulus"] / (2.0 - m["poisson_ratio"])
    return {"kn": kn, "kt": kt, "gamma_n": m["damping_normal"], "gamma_t": m["damping_tangential"], "mu": m["friction"]}


def lammps_params(law, c, mean_r, mean_sqrt_rh):
    if law == "hooke":
        return {"Kn": c["kn"] * mean_r, "Kt": c["kt"] * mean_sqrt_rh, "gamma_n": c["gamma_n"], "gamma_t": c["gamma_t"],
                "xmu": c["mu"]}
    return {"Kn": c["kn"], "Kt": c["kt"], "gamma_n": c["gamma_n"] / mean_sqrt_rh, "gamma_t": c["gamma_t"] / mean_sqrt_rh,
            "xmu": c["mu"]}


def fmt(p):
    return "%.10g %.10g %.10g %.10g %.10g 1" % (p["Kn"], p["Kt"], p["gamma_n"], p["gamma_t"], p["xmu"])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--scene", default=os.path.join(here, "..", "..", "apps", "scenes", "paper.toml"))
    ap.add_argument("--replicas", type=int, default=1, help="copies of the paper box along z in the bed")
    a = ap.parse_args()

    with open(a.scene, "rb") as f:
        sc = tomllib.load(f)
    bed = read_bed(a.bed)
    lo = list(sc["domain"]["min"])
    hi = list(sc["domain"]["max"])
    hi[2] = lo[2] + (hi[2] - lo[2]) * a.replicas
    walls = sc["domain"]["walls"]
    wm = dict(sc["material"])
    wm.update(sc.get("wall_material", {}))
    pm, wallm = material(sc["material"]), material(wm)
    dt = sc["time"]["dt"]
    skin = sc["integrator"]["skin"]
    rho = sc["material"]["density"]
    g = sc["physics"]["gravity"]
    gmag = math.sqrt(sum(x * x for x in g))
    st = sc["stirrer"]
    bar_lo = [st["start"][0], st["start"][1], lo[2]]
    bar_hi = [st["start"][0] + st["size"][0], st["start"][1] + st["size"][1], hi[2]]
    half = 0.5 * st["period"]
    speed = st["stroke"] / half

    planes = []
    for k, name in enumerate(["x-", "x+", "y-", "y+", "z-", "z+"]):
        if name in walls:
            planes.append((k // 2, lo[k // 2] if k % 2 == 0 else hi[k // 2], 1.0 if k % 2 == 0 else -1.0))
    stats = contact_stats(bed, planes, bar_lo, bar_hi)

    os.makedirs(a.out, exist_ok=True)
    top = max(hi[1], max(p[1] + p[9] for p in bed)) + 0.1
    with open(os.path.join(a.out, "bed.data"), "w") as f:
        f.write("granmix settled paper bed (%d particles, %d replica(s) along z), from %s\n\n" % (len(bed), a.replicas, a.bed))
        f.write("%d atoms\n1 atom types\n\n" % len(bed))
        f.write("%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n" % (lo[0], hi[0], lo[1], top, lo[2], hi[2]))
        f.write("Atoms # sphere\n\n")
        for i, p in enumerate(bed):
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (i + 1, 2 * p[9], rho, p[0], p[1], p[2]))
        f.write("\nVelocities\n\n")
        for i, p in enumerate(bed):
            f.write("%d %.17g %.17g %.17g %.17g %.17g %.17g\n" % (i + 1, p[3], p[4], p[5], p[6], p[7], p[8]))

    mapping = {"bed": os.path.abspath(a.bed), "particles": len(bed), "replicas": a.replicas, "contact_stats": stats,
               "granmix_particle": pm, "granmix_wall": wallm, "lammps": {}}
    for law in ("hooke", "hertz"):
        pp = lammps_params(law, pm, stats["pair_mean_r"], stats["pair_mean_sqrt_rh"])
        wp = lammps_params(law, wallm, stats["wall_mean_r"], stats["wall_mean_sqrt_rh"])
        mapping["lammps"][law] = {"pair": pp, "wall": wp}
        style = "gran/%s/history" % law
        fstyle = "%s/history" % law
        xw = ("%.17g" % lo[0] if "x-" in walls else "NULL", "%.17g" % hi[0] if "x+" in walls else "NULL")
        yw = ("%.17g" % lo[1] if "y-" in walls else "NULL", "%.17g" % hi[1] if "y+" in walls else "NULL")
        zw = ("%.17g" % lo[2] if "z-" in walls else "NULL", "%.17g" % hi[2] if "z+" in walls else "NULL")
        with open(os.path.join(a.out, "in." + law), "w") as f:
            f.write("""# Generated by perf/lammps/make_lammps.py: the granmix paper bed, %(law)s, see mapping.json.
# lmp -in in.%(law)s -var warmup W -var steps S -log none -nocite
variable        warmup index 500
variable        steps index 2000
units           si
atom_style      sphere
dimension       3
boundary        f f f
newton          off
comm_modify     vel yes
read_data       %(data)s
neighbor        %(skin).17g bin
neigh_modify    delay 0 every 1 check yes
pair_style      %(style)s %(pp)s
pair_coeff      * *
timestep        %(dt).17g
fix             grav all gravity %(gmag).17g vector %(gx).17g %(gy).17g %(gz).17g
fix             integrate all nve/sphere
fix             wallx all wall/gran %(fstyle)s %(wp)s xplane %(x0)s %(x1)s
fix             wally all wall/gran %(fstyle)s %(wp)s yplane %(y0)s %(y1)s
fix             wallz all wall/gran %(fstyle)s %(wp)s zplane %(z0)s %(z1)s
# The bar: the paper's triangle wave of its left face, from x = %(bx0)g at t = 0.
variable        phase equal "time - %(period).17g*floor(time/%(period).17g)"
variable        bx equal "(v_phase<%(half).17g)*%(speed).17g*v_phase + (v_phase>=%(half).17g)*(%(stroke).17g-%(speed).17g*(v_phase-%(half).17g))"
region          bar block %(bx0).17g %(bx1).17g %(by0).17g %(by1).17g %(bz0).17g %(bz1).17g side out units box move v_bx NULL NULL
fix             wallbar all wall/gran/region %(fstyle)s %(wp)s region bar
thermo_style    custom step time atoms ke
thermo          0
run             ${warmup}
run             ${steps}
""" % {"law": law, "data": os.path.abspath(os.path.join(a.out, "bed.data")), "skin": skin, "style": style,
               "pp": fmt(pp), "dt": dt, "gmag": gmag, "gx": g[0] / gmag, "gy": g[1] / gmag, "gz": g[2] / gmag,
               "fstyle": fstyle, "wp": fmt(wp), "x0": xw[0], "x1": xw[1], "y0": yw[0], "y1": yw[1], "z0": zw[0],
               "z1": zw[1], "period": st["period"], "half": half, "speed": speed, "stroke": st["stroke"],
               "bx0": bar_lo[0], "bx1": bar_hi[0], "by0": bar_lo[1], "by1": bar_hi[1], "bz0": bar_lo[2], "bz1": bar_hi[2]})
    with open(os.path.join(a.out, "mapping.json"), "w") as f:
        json.dump(mapping, f, indent=2)
    json.dump(mapping, sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()
