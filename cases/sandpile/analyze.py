#!/usr/bin/python3
"""Sandpile measurements from the LIGGGHTS dumps of one variant.

    analyze.py RESULTS_DIR VARIANT [--check]

Base stress: the vertical contact forces that grains exert on the glued base grains,
binned by distance r from the hopper axis in rings of 2 d1 (geometry.py: in the slot
r = |x|, both sides folded, a ring's area 2 dr t_slot; in 3D r = sqrt(x^2 + y^2), an
annulus), divided by the ring's area, averaged over the last `--samples` dumps (the
settled window). Dip ratio = sigma at the centre (two innermost strips) / maximum of the
profile smoothed over three strips; biased low by the noise (the maximum of a noisy profile
lies above its mean). Ring dip ratio = sigma at the centre / its mean over R/8 <= r <= R/3
(R the pile's half-width): two averages, so a flat profile reads 1. Pile height = top grain above the base; angle of
repose = slope of the free surface between 20 % and 80 % of the pile's half-width (low for a
pile with a flat or cratered top); flank repose = its slope outside the highest column, where
it falls from 80 % to 20 % of the height; height ring ratio = the local height's ring ratio
(centre / R/8-R/3), what the base stress would read with no arching.
Total base stress (wet): the effective stress above plus the pore water's pressure on the
base, its hydrostatic part rho_f g depth stated apart and its excess from the CFD (probed in
each base cell, folded like the strips; integrated over the base for the force).
Checks: integral of sigma over the base = weight of the grains less the fluid's force on
them (buoyancy and any drag of water still moving), within 2 % (the pile is at rest, so
this is its momentum balance); no grain lost; wet, the total base load (contacts, plus the
water's pressure on the floor, less the water's force on the glued base grains) against the
pile's weight plus the water's, without the hydrostatic part (which is 10-20 times the
pile's weight and would hide the rest), within 2 % (the tank's momentum balance at rest;
water still moving adds its dynamic head, docs/validation/sandpile.md). The ratio with the
hydrostatic part and the buoyant weight alone are reported too.
Homogeneity and fabric (fabric.py): the local void ratio's CoV, the contact forces' CoV and
exponential tail, the fabric tensor's anisotropy in the core and on the flanks.
Writes RESULTS_DIR/VARIANT/{profile.csv, summary.json, force_chains.png}.
"""
import argparse
import glob
import json
import math
import os
import re
import sys

sys.path.insert(0, os.environ.get("SOILCFD_TOOLS") or
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import plotting  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fabric  # noqa: E402
import geometry  # noqa: E402


def step_of(path):
    return int(re.findall(r"\.(\d+)\.", os.path.basename(path))[-1])


def read_grains(path):
    lines = open(path).read().split("\n")
    n = int(lines[3])
    cols = lines[8].split()[2:]
    return [dict(zip(cols, map(float, l.split()))) for l in lines[9:9 + n]]


def read_contacts(path):
    rows = []
    lines = open(path).read().split("\n")
    n = int(lines[3])
    for l in lines[9:9 + n]:
        v = l.split()
        if len(v) >= 11:
            rows.append(list(map(float, v)))
    # as dumped: x1 y1 z1 x2 y2 z2 id1 id2 fx fy fz -> id1 id2 x1 y1 z1 x2 y2 z2 fx fy fz
    return [[r[6], r[7]] + r[0:6] + r[8:11] for r in rows]


def sample_rows(rows, times):
    """The rows of a function object's output nearest to each of the given times."""
    return [min(rows, key=lambda r: abs(r[0] - t)) for t in times]


def total_stress(vdir, p, geom, sampled, grains):
    """The water's share of the base's load, wet runs: the pore pressure on the floor (the
    hydrostatic rho_f g depth, stated apart, plus the CFD's excess, integrated over the base
    and probed in each base cell), and the fluid's force on the glued base grains, averaged
    over the sampled dumps. Their sum with the grains' contacts is the base's total load;
    at rest it equals the pile's weight plus the water's: the momentum balance of the tank."""
    from foam_results import function_object, probe_points
    cfd = os.path.join(vdir, "run", "CFD")
    n = len(sampled)
    times = [step * p["dt_dem"] for step, _ in sampled]
    rho_f, g = p["rho_f"], p["g"]
    area = geom.floor_area()
    excess = sum(r[1] for r in sample_rows(function_object(cfd, "baseExcessPressure", "surfaceFieldValue.dat"), times)) / n
    probes = [r[1:] for r in sample_rows(function_object(cfd, "basePressure", "p"), times)]
    excess_cells = [rho_f * sum(col) / n for col in zip(*probes)]
    # where Allrun put the probes (the first start time's file names them)
    first = sorted(os.listdir(os.path.join(cfd, "postProcessing", "basePressure")), key=float)[0]
    cells_r = [geom.radius(x, y) for x, y, _ in probe_points(os.path.join(cfd, "postProcessing", "basePressure", first, "p"))]
    base_fluid_z = sum(q["f_cfd[3]"] for _, dump in sampled for q in dump if int(q["type"]) == 2) / n
    volume = {t: sum(4 / 3 * math.pi * q["radius"] ** 3 for q in grains if int(q["type"]) == t) for t in (1, 2)}
    depth = p["water_depth"]
    return {
        "area": area, "hydrostatic_pressure": rho_f * g * depth,
        "hydrostatic_force": rho_f * g * depth * area, "excess_pressure_force": rho_f * excess,
        "excess_pressure_cells": excess_cells, "excess_pressure_cells_r": cells_r,
        "fluid_force_on_base_grains_z": base_fluid_z,
        "water_weight": rho_f * g * (area * depth - volume[1] - volume[2]),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("variant")
    ap.add_argument("--samples", type=int, default=3)
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    vdir = os.path.join(a.results, a.variant)
    p = json.load(open(os.path.join(vdir, "parameters.json")))
    g, geom = p["g"], geometry.of(p)

    grain_files = sorted(glob.glob(os.path.join(vdir, "grains.*.dump")), key=step_of)
    contact_files = sorted(glob.glob(os.path.join(vdir, "contacts.*.local")), key=step_of)
    if not grain_files or not contact_files:
        sys.exit(f"ERROR: {vdir}: no grains.*.dump or contacts.*.local written")
    window = [read_contacts(f) for f in contact_files[-a.samples:]]   # read once, used thrice

    sampled = [(step_of(f), read_grains(f)) for f in grain_files[-a.samples:]]   # read once
    grains = sampled[-1][1]
    base_ids = {int(q["id"]) for q in grains if int(q["type"]) == 2}
    pile = [q for q in grains if int(q["type"]) == 1]
    z_base = max(q["z"] + q["radius"] for q in grains if int(q["type"]) == 2)
    lost = p["N"] - len(pile)
    rho_f = p["rho_f"] if p["wet"] else 0.0
    weight = sum((q["mass"] - rho_f * 4 / 3 * math.pi * q["radius"] ** 3) * g for q in pile)
    gravity = sum(q["mass"] * g for q in pile)
    # fluid force on the pile (f_cfd[3] of the wet runs), over the same window
    fluid_z = 0.0
    if p["wet"]:
        fluid_z = sum(q["f_cfd[3]"] for _, dump in sampled for q in dump if int(q["type"]) == 1) / len(sampled)
    supported = gravity - fluid_z if p["wet"] else gravity
    water = total_stress(vdir, p, geom, sampled, grains) if p["wet"] else None
    in_hopper = sum(1 for q in pile if q["z"] > p["z_out"])

    dr = 2 * p["d1"]
    nbins = int(p["X"] / dr)
    sigma = [0.0] * nbins
    total = 0.0
    for contacts in window:
        for c in contacts:
            i1, i2 = int(c[0]), int(c[1])
            if (i1 in base_ids) == (i2 in base_ids):
                continue
            xb, yb = (c[2], c[3]) if i1 in base_ids else (c[5], c[6])
            fz = abs(c[10])
            total += fz / len(window)
            k = int(geom.radius(xb, yb) / dr)
            if k < nbins:      # (3D: the square floor's corners lie beyond the round base)
                sigma[k] += fz / geom.ring_area(k, dr) / len(window)
    r = [(k + 0.5) * dr for k in range(nbins)]

    def force_on(rings):
        """The base force the profile holds over the given rings, and their area."""
        return (sum(sigma[k] * geom.ring_area(k, dr) for k in rings), sum(geom.ring_area(k, dr) for k in rings))

    def mean_over(rings):
        force, area = force_on(rings)
        return force / area if area > 0 else float("nan")

    # how much of the base force the profile holds (3D: the square floor's corners are off
    # the round base) and how far the pile's centre of mass lies from the hopper's axis
    in_profile = force_on(range(nbins))[0] / total if total > 0 else float("nan")
    mass = sum(q["mass"] for q in pile)
    centroid_offset = geom.radius(sum(q["mass"] * q["x"] for q in pile) / mass,
                                  sum(q["mass"] * q["y"] for q in pile) / mass) if mass > 0 else float("nan")

    # free surface: highest grain top in columns of width dr; pile extent where above 1 d
    cols = [max([q["z"] + q["radius"] - z_base for q in pile if k * dr <= geom.radius(q["x"], q["y"]) < (k + 1) * dr] or [0.0])
            for k in range(nbins)]
    height = max(cols)
    extent = max((r[k] for k in range(nbins) if cols[k] > p["d2"]), default=0.0)
    repose, flank_repose = repose_angles(r, cols, extent)
    # Centre: the two innermost strips (r < 4 d1), their force over their area; maximum: of the profile
    # smoothed over three strips (one strip holds a few base grains only, so it is noisy),
    # outside the two centre strips.
    smooth = [sum(sigma[max(0, k - 1):k + 2]) / len(sigma[max(0, k - 1):k + 2]) for k in range(nbins)]
    s_centre = mean_over(range(2))
    smax = max(smooth[2:])        # off the centre strips: a pile without a dip reads above 1
    dip = s_centre / smax if smax > 0 else float("nan")
    r_peak = r[2 + smooth[2:].index(smax)]
    # The maximum of a noisy profile lies above its mean, so centre / maximum reads below 1
    # even for a pile without a dip. The ring ratio compares two averages instead: the
    # centre against the stress over R/8 <= r <= R/3 (R the pile's half-width), where a dip's
    # shoulder lies; a flat profile reads 1, a dip below 1.
    ring = [k for k in range(nbins) if extent / 8 <= r[k] <= extent / 3]
    s_ring = mean_over(ring)
    dip_ring = s_centre / s_ring if s_ring > 0 else float("nan")
    height_ratio_ring = height_ring_ratio(r, cols, extent)

    # Homogeneity of the contact forces between grains (the force-chain view): coefficient
    # of variation of the contact force magnitudes, over the window
    mags = []
    for contacts in window:
        for c in contacts:
            if int(c[0]) not in base_ids and int(c[1]) not in base_ids:
                mags.append(math.sqrt(c[8] ** 2 + c[9] ** 2 + c[10] ** 2))
    mean_f = sum(mags) / len(mags) if mags else 0.0
    cov_f = math.sqrt(sum((m - mean_f) ** 2 for m in mags) / len(mags)) / mean_f if mean_f > 0 else float("nan")

    # the total base stress: the grains' (effective) plus the pore water's, hydrostatic and
    # excess (the base cells' probes, folded about the axis like the strips)
    if water:
        h = 2 * p["X"] / len(water["excess_pressure_cells"])
        rc = water["excess_pressure_cells_r"]
        pore_excess = []
        for rk in r:
            vals = [pe for rk_cell, pe in zip(rc, water["excess_pressure_cells"]) if abs(rk_cell - rk) < 0.5 * h]
            if not vals:   # r between cell centres: the nearest cells on both sides
                vals = [min(zip((abs(x - rk) for x in rc), water["excess_pressure_cells"]))[1]]
            pore_excess.append(sum(vals) / len(vals))
    else:
        pore_excess = [0.0] * nbins
    hydro = water["hydrostatic_pressure"] if water else 0.0
    homogeneity = fabric.measure(pile, window[-1], base_ids, z_base, cols, extent, height, dr, geom, p["d2"], mags)

    with open(os.path.join(vdir, "profile.csv"), "w") as f:
        f.write("variant,r,sigma_zz,pore_excess,pore_hydrostatic,sigma_total\n")
        for rk, sk, pe in zip(r, sigma, pore_excess):
            f.write(f"{a.variant},{rk:.6g},{sk:.6g},{pe:.6g},{hydro:.6g},{sk + pe + hydro:.6g}\n")
    summary = dict(p)
    summary.update({
        "variant": a.variant, "grains": len(pile), "grains_lost": lost,
        "grains_left_in_hopper": in_hopper,
        "pile_height": height, "pile_half_width": extent, "angle_of_repose_deg": repose,
        "angle_of_repose_flank_deg": flank_repose, "height_ratio_ring": height_ratio_ring,
        "dip_ratio_ring_over_height": dip_ring / height_ratio_ring if height_ratio_ring > 0 else float("nan"),
        "sigma_centre": s_centre, "sigma_max_smoothed": smax, "r_of_sigma_max": r_peak, "dip_ratio": dip,
        "sigma_ring": s_ring, "dip_ratio_ring": dip_ring,
        "base_force_total": total, "base_force_in_profile": in_profile, "pile_centroid_off_axis": centroid_offset,
        "grain_weight" + ("_buoyant" if p["wet"] else ""): weight,
        "base_force_over_weight": total / weight,
        "fluid_force_on_pile_z": fluid_z, "weight_less_fluid_force": supported,
        "base_force_over_weight_less_fluid_force": total / supported,
        "contact_force_mean": mean_f, "contact_force_cov": cov_f,
        "water": water, "homogeneity": homogeneity,
        "void_ratio_cov": homogeneity["void_ratio_cov"], "force_tail_beta": homogeneity["force_tail_beta"],
        "void_ratio_cavity_cells": homogeneity["void_ratio_cavity_cells"],
        "fabric_anisotropy_core": homogeneity["fabric_core"].get("anisotropy"),
        "fabric_anisotropy_flank": homogeneity["fabric_flank"].get("anisotropy"),
        "fabric_anisotropy_xz_core": homogeneity["fabric_core"].get("anisotropy_xz"),
        "fabric_anisotropy_xz_flank": homogeneity["fabric_flank"].get("anisotropy_xz"),
        "samples_averaged": len(window), "sample_steps": [step_of(f) for f in contact_files[-a.samples:]],
    })
    if water:
        # total base load: the grains' contacts, the water's pressure on the floor, less the
        # water's (upward) force on the glued grains, which the floor does not carry
        load = total + water["hydrostatic_force"] + water["excess_pressure_force"] - water["fluid_force_on_base_grains_z"]
        summary.update({"base_load_total": load, "pile_and_water_weight": gravity + water["water_weight"],
                        "base_load_total_over_weights": load / (gravity + water["water_weight"]),
                        "total_without_hydrostatic": load - water["hydrostatic_force"],
                        "pile_weight_plus_water_weight_less_hydrostatic": gravity + water["water_weight"] - water["hydrostatic_force"]})
        # the same balance without the hydrostatic part, which is 10-20 times the pile's weight
        # and so hides errors of the rest (--check holds this one)
        summary["base_load_less_hydrostatic_over_weights_less_hydrostatic"] = (
            summary["total_without_hydrostatic"] / summary["pile_weight_plus_water_weight_less_hydrostatic"])
    else:
        summary.update({"base_load_total": total, "pile_and_water_weight": gravity,
                        "base_load_total_over_weights": total / gravity})
    fails = check_failures(summary, vdir)
    summary["check_failures"] = fails
    json.dump(summary, open(os.path.join(vdir, "summary.json"), "w"), indent=2)
    print(f"sandpile {a.variant}: {len(pile)} grains ({lost} lost, {in_hopper} left in the hopper), "
          f"height {1e3*height:.1f} mm, angle of repose {repose:.1f} deg, dip ratio {dip:.3f} "
          f"(sigma centre {s_centre:.1f} Pa, max {smax:.1f} Pa at r = {1e3*r_peak:.0f} mm), "
          f"contact force CoV {cov_f:.3f}, base force / {'buoyant ' if p['wet'] else ''}weight = {total/weight:.4f}"
          + (f", / (weight - fluid force) = {total/supported:.4f}" if p["wet"] else "")
          + (f"; total base load (contacts + pore water) / (grains' + water's weight) = "
             f"{summary['base_load_total_over_weights']:.4f}, without the hydrostatic part "
             f"{summary['base_load_less_hydrostatic_over_weights_less_hydrostatic']:.3f}" if water else ""))
    if homogeneity["void_ratio_cavity_cells"]:
        print(f"WARNING: sandpile {a.variant}: {homogeneity['void_ratio_cavity_cells']} of the "
              f"{homogeneity['void_ratio_cells']} void-ratio cells inside the pile are cavities (solid fraction below "
              f"{fabric.CAVITY_FRACTION:.2f} of the median cell's): the void ratio CoV "
              f"{homogeneity['void_ratio_cov']:.3f} counts them (summary.json: void_ratio_cavity_cells)")

    plt = plotting.pyplot()
    if plt is not None:
        from matplotlib.collections import LineCollection
        cs = [c for c in window[-1]
              if int(c[0]) not in base_ids and int(c[1]) not in base_ids]
        mags = [math.sqrt(c[8] ** 2 + c[9] ** 2 + c[10] ** 2) for c in cs]
        fmax = max(mags) if mags else 1.0
        segs = [((c[2] * 1e3, c[4] * 1e3), (c[5] * 1e3, c[7] * 1e3)) for c in cs]
        fig, ax = plt.subplots(figsize=(9, 3.6))
        lc = LineCollection(segs, linewidths=[0.3 + 3.0 * m / fmax for m in mags],
                            array=[m for m in mags], cmap="inferno_r")
        ax.add_collection(lc)
        ax.set_xlim(-extent * 1.1e3, extent * 1.1e3)
        ax.set_ylim(0, height * 1.3e3)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
        fig.colorbar(lc, ax=ax, label="contact force [N]", shrink=0.8)
        ax.set_title(f"Force chains, {a.variant} ({geom.view})", fontsize=9)
        fig.tight_layout()
        # the documentation shows the two variants with rolling resistance
        doc = f"sandpile_force_chains_{a.variant.replace('-', '_')}.png" if a.variant.endswith("rolling") else None
        plotting.save_figure(fig, os.path.join(vdir, "force_chains.png"), doc, results=a.results,
                             smoke=bool(p.get("smoke")), dpi=130)

    if fails:
        if a.check:
            sys.exit(f"FAIL {a.variant}: " + "; ".join(fails))
        print(f"WARNING: sandpile {a.variant}: this pile fails the checks that Allrun --check asserts: "
              + "; ".join(fails) + ". Its figures are not those of a pile at rest in balance "
              "(summary.json: check_failures; the ensemble leaves it out)", file=sys.stderr)


def repose_angles(r, cols, extent):
    """The free surface's angle (degrees) between 20 % and 80 % of the half-width `extent`,
    and the flank's: outside the highest column, where the surface falls from 80 % to 20 %
    of the height. A pile whose top is flat or cratered (wet piles: the hopper's stream digs
    the centre) holds its top in the first window, which then reads low."""
    height = max(cols)
    top = cols.index(height)
    window = [(r[k], cols[k]) for k in range(len(r)) if 0.2 * extent <= r[k] <= 0.8 * extent]
    flank = [(r[k], cols[k]) for k in range(top, len(r)) if 0.2 * height <= cols[k] <= 0.8 * height]
    return slope_angle(window), slope_angle(flank)


def height_ring_ratio(r, cols, extent):
    """The local height's centre (two innermost columns) over its mean on the rings of the
    ring dip ratio, R/8 <= r <= R/3: what the base stress would read if each column carried
    its own weight (no arching). A dip below it is the pile's; a dip that only follows it is
    the pile's shape (a crater at the top)."""
    ring = [cols[k] for k in range(len(r)) if extent / 8 <= r[k] <= extent / 3]
    mean = sum(ring) / len(ring) if ring else 0.0
    return (sum(cols[:2]) / 2) / mean if mean > 0 else float("nan")


def slope_angle(points):
    """Angle from the horizontal, in degrees, of the least-squares line through (r, height)
    points falling outward (nan for fewer than two)."""
    if len(points) < 2:
        return float("nan")
    mx = sum(x for x, _ in points) / len(points)
    my = sum(y for _, y in points) / len(points)
    slope = sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x, _ in points)
    return math.degrees(math.atan(-slope))


def check_failures(s, vdir):
    """What keeps the pile from being one at rest in balance, as the list --check fails on
    (empty when it passes): grains lost or left in the hopper, the base force against the
    weight less the fluid force, and, wet, the tank's total load (all within 2 %)."""
    fails = []
    if s["grains_lost"]:
        fails.append(f"{s['grains_lost']} grains lost")
    balance = s["base_force_over_weight_less_fluid_force"]
    if not abs(balance - 1) <= 0.02:   # (a nan fails too)
        fails.append(f"base force / (weight - fluid force) = {balance:.4f}, not within 2 %")
    if s["grains_left_in_hopper"]:
        fails.append(f"{s['grains_left_in_hopper']} grains still in the hopper")
    # the tank at rest: contacts + the water's pressure on the floor carry the pile and
    # the water (without the hydrostatic part, which would hide the rest's error)
    tank = s.get("base_load_less_hydrostatic_over_weights_less_hydrostatic")
    if tank is not None and not abs(tank - 1) <= 0.02:
        fails.append(f"total base load less hydrostatic / (weights less hydrostatic) = {tank:.4f}, not within 2 % "
                     "(is the water still moving? see docs/validation/sandpile.md, The water at rest)"
                     + flicker_note(os.path.join(vdir, "run", "CFD", "log.soilFoam")))
    return fails


def flicker_note(log):
    """soilFoam's guard on a cell's porosity in a limit cycle (the tank check's known cause), if it spoke."""
    pattern = re.compile(r"coupling guard at t = (\S+) s: porosity flicker (\S+) .*?the cell at \(([^)]*)\) m")
    try:
        with open(log, errors="replace") as f:
            for line in f:
                m = pattern.search(line)
                if m:
                    return (f"; soilFoam's coupling guard found the porosity of the cell at ({m.group(3)}) m "
                            f"flipping by {m.group(2)} from t = {m.group(1)} s, a limit cycle that drives the "
                            f"pore pressure (see {log})")
    except OSError:
        pass
    return ""


if __name__ == "__main__":
    main()
