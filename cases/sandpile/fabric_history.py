#!/usr/bin/python3
"""How the core's fabric of a pile came about: its anisotropy through the run, from the
contact dumps that Allrun keeps (every n_meas steps), in the region where the settled pile's
core lies (fabric.py: r < R/3 over the lower two thirds of the height, R and the height those
of the settled pile), beside the grains' mean speed there.

    fabric_history.py OUT.csv PILE_DIR [PILE_DIR ...]

Each PILE_DIR is one pile's variant folder (holding summary.json, contacts.*.local and
grains.*.dump; an ensemble's DIR/<contact>/<variant>_<seed>/<variant>). Writes OUT.csv (one
row per pile and dump: group, seed, t, contacts in the core, x-z anisotropy, deviatoric
anisotropy, angle of the major direction from the vertical, the grains' mean speed in the
core) and OUT.png (the anisotropy against time, mean over each group's piles). A group is
the variant with its gravity, Young's modulus and void fraction, so that piles of different
studies are told apart.
"""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.environ.get("SOILCFD_TOOLS") or
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import plotting  # noqa: E402
import fabric  # noqa: E402
import geometry  # noqa: E402
from analyze import read_contacts, read_grains, step_of  # noqa: E402

FIELDS = ["group", "seed", "t", "contacts", "anisotropy_xz", "anisotropy", "major_from_vertical_deg", "mean_speed"]


def group_of(s):
    g = "" if s["g"] == 9.81 else " g=%g" % s["g"]
    stiffness = "" if s["E"] == 5e5 else " E=%g" % s["E"]
    vf = " " + s["void_fraction"] if s["wet"] else ""
    return s["variant"] + g + stiffness + vf


def dumps(vdir, prefix, suffix):
    """The folder's dump files of one kind, by step."""
    return {step_of(f): f for f in os.listdir(vdir) if f.startswith(prefix) and f.endswith(suffix)}


def history(vdir):
    s = json.load(open(os.path.join(vdir, "summary.json")))
    geom = geometry.of(s)
    files, grain_files = dumps(vdir, "contacts.", ".local"), dumps(vdir, "grains.", ".dump")
    if not files or not grain_files:
        sys.exit(f"ERROR: fabric_history.py: {vdir}: no contacts.*.local or grains.*.dump (the dumps Allrun keeps)")
    last = read_grains(os.path.join(vdir, grain_files[max(grain_files)]))
    base = [q for q in last if int(q["type"]) == 2]
    base_ids = {int(q["id"]) for q in base}
    z_base = max(q["z"] + q["radius"] for q in base)
    core_r, z_top = s["pile_half_width"] / 3, z_base + 2 / 3 * s["pile_height"]
    rows = []
    for step in sorted(files):
        contacts = read_contacts(os.path.join(vdir, files[step]))
        f = fabric.fabric(contacts, base_ids, geom, 0.0, core_r, z_base, z_top)
        speed = float("nan")
        if step in grain_files:
            grains = [q for q in read_grains(os.path.join(vdir, grain_files[step])) if int(q["type"]) == 1
                      and geom.radius(q["x"], q["y"]) < core_r and z_base <= q["z"] < z_top]
            if grains:
                speed = sum(math.sqrt(q["vx"] ** 2 + q["vy"] ** 2 + q["vz"] ** 2) for q in grains) / len(grains)
        rows.append({"group": group_of(s), "seed": s["seed"], "t": step * s["dt_dem"], "contacts": f["contacts"],
                     "anisotropy_xz": f.get("anisotropy_xz"), "anisotropy": f.get("anisotropy"),
                     "major_from_vertical_deg": f.get("major_from_vertical_deg"), "mean_speed": speed})
    return rows


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: fabric_history.py OUT.csv PILE_DIR [PILE_DIR ...]")
    out, dirs = sys.argv[1], sys.argv[2:]
    rows = [r for d in dirs for r in history(d)]
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp = out + ".part"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, out)
    plt = plotting.pyplot()
    if plt is None:
        print("fabric_history.py: %d rows: %s (no matplotlib: no plot)" % (len(rows), out))
        return
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for group in sorted({r["group"] for r in rows}):
        by_t = {}
        for r in rows:
            if r["group"] == group and r["anisotropy_xz"] is not None:
                by_t.setdefault(r["t"], []).append(r)
        ts = sorted(by_t)
        piles = len({r["seed"] for r in rows if r["group"] == group})
        ax.plot(ts, [sum(r["anisotropy_xz"] for r in by_t[t]) / len(by_t[t]) for t in ts],
                label="%s (%d piles)" % (group, piles))
        bx.plot(ts, [sum(r["contacts"] for r in by_t[t]) / len(by_t[t]) for t in ts])
    ax.set_ylabel("x-z fabric anisotropy, core")
    ax.legend(fontsize=8)
    bx.set_ylabel("contacts in the core")
    bx.set_xlabel("t [s]")
    fig.tight_layout()
    png = plotting.save(fig, os.path.splitext(out)[0] + ".png", dpi=120)
    print("fabric_history.py: %d piles, %d rows: %s, %s" % (len(dirs), len(rows), out, png))


if __name__ == "__main__":
    main()
