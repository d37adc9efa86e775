#!/usr/bin/python3
"""Sandpile ensemble: every pile's summary into one table, per contact law and variant, and
the differences the seed paper's claims are about.

    ensemble_stats.py OUT_DIR SUMMARY.json ... [--failed PILE_DIR ...]

Each SUMMARY is one pile's summary.json (analyze.py); a pile whose summary lists
check_failures (not at rest or not in balance) is left out and named, and so is each
PILE_DIR after --failed (a pile whose Allrun or --check failed: its summary's failures, or
its log when it has no summary). Writes OUT_DIR/ensemble.csv (one row
per pile), OUT_DIR/ensemble.json (per contact law and variant: n, mean, standard deviation
and standard error of each measure; per comparison: the difference of the dip ratios, its
standard error sqrt(se_a^2 + se_b^2), whether it is resolved (|difference| >= 2 standard
errors, with at least MIN_PILES piles per variant), and the piles per variant that would
resolve a difference of 0.05 at two standard errors with the scatter measured so far:
n = (sd_a^2 + sd_b^2) / 0.025^2), OUT_DIR/ensemble.md (the same as tables, with the
homogeneity and fabric measures of fabric.py per variant) and OUT_DIR/dip_ratio.png (every pile, and mean +- standard error) and OUT_DIR/profiles.png
(each variant's base stress profile averaged over its piles, +- standard error: the
effective stress, and for wet piles the total less its hydrostatic part, which the legend
states; each pile's profile.csv beside its summary).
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
from seed_stats import VARIANTS, stats  # noqa: E402

FIELDS = ["dip_ratio", "dip_ratio_ring", "pile_height", "angle_of_repose_deg", "contact_force_cov",
          "base_force_over_weight_less_fluid_force", "base_load_total_over_weights", "wall_seconds",
          "void_ratio_cov", "force_tail_beta", "fabric_anisotropy_xz_core", "fabric_anisotropy_xz_flank",
          "fabric_anisotropy_core", "fabric_anisotropy_flank", "base_force_in_profile", "pile_centroid_off_axis",
          "angle_of_repose_flank_deg", "height_ratio_ring", "dip_ratio_ring_over_height", "void_ratio_cavity_cells"]
HOMOGENEITY = [("void_ratio_cov", "void ratio CoV"), ("contact_force_cov", "contact-force CoV"),
               ("force_tail_beta", "force tail beta"), ("fabric_anisotropy_xz_core", "fabric anisotropy (x-z), core"),
               ("fabric_anisotropy_xz_flank", "fabric anisotropy (x-z), flank")]
# The seed paper's claims, as differences b - a of the dip ratio
COMPARISONS = [("dry", "dry-rolling", "rolling resistance, dry"),
               ("wet", "wet-rolling", "rolling resistance, wet"),
               ("dry", "wet", "water, without rolling resistance"),
               ("dry-rolling", "wet-rolling", "water, with rolling resistance")]
# The two dip measures (analyze.py): the maximum's is biased low by the profile's noise
# (and the ring ratio over the local height's: the dip that is not the pile's shape; piles
# analysed before it was measured have none)
DIPS = [("dip_ratio", "centre / maximum"), ("dip_ratio_ring", "centre / ring R/8-R/3"),
        ("dip_ratio_ring_over_height", "ring / the height's ring")]
RESOLVE = 0.05   # the difference in dip ratio each comparison should resolve at two standard errors
# A standard deviation from fewer piles is itself too uncertain for a verdict (two piles that
# happen to agree give a standard error near 0): no comparison is called resolved below this
MIN_PILES = 4


def failed_pile(folder):
    """(summary path, entry) of a pile whose Allrun failed: its folder is CONTACT/VARIANT_SEED."""
    contact = os.path.basename(os.path.dirname(os.path.abspath(folder)))
    variant, seed = os.path.basename(os.path.abspath(folder)).rsplit("_", 1)
    summary = os.path.join(folder, variant, "summary.json")
    entry = json.load(open(summary)) if os.path.isfile(summary) else {}
    why = entry.get("check_failures") or [
        "its Allrun failed" + ("" if entry else " before the analysis") + f" (log: {os.path.join(folder, 'log.allrun')})"]
    return summary, {"contact": contact, "variant": variant, "seed": int(seed), "check_failures": why}


def main():
    out, args = sys.argv[1], sys.argv[2:]
    cut = args.index("--failed") if "--failed" in args else len(args)
    paths, failed_dirs = args[:cut], args[cut + 1:]
    piles = [json.load(open(p)) for p in paths]
    # A pile that fails the checks (not at rest, not in balance: analyze.py's
    # check_failures) is no sample of a settled pile: left out, and said so
    failing = [(p, e) for p, e in zip(paths, piles) if e.get("check_failures")]
    failing += [failed_pile(d) for d in failed_dirs]
    for p, e in failing:
        print(f"sandpile ensemble: left out {e['contact']} {e['variant']} seed {e['seed']} ({os.path.dirname(p)}): "
              + "; ".join(e["check_failures"]))
    kept = [(p, e) for p, e in zip(paths, piles) if not e.get("check_failures")]
    if not kept:
        sys.exit("ERROR: ensemble_stats.py: every pile fails its checks (above); no table")
    paths, piles = [p for p, _ in kept], [e for _, e in kept]
    with open(os.path.join(out, "ensemble.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["contact", "variant", "seed"] + FIELDS)
        for e in piles:
            w.writerow([e["contact"], e["variant"], e["seed"]] + [e.get(k) for k in FIELDS])
    result = {"piles": len(piles), "resolve_dip_difference": RESOLVE, "groups": {}, "comparisons": [],
              "left_out": [{"contact": e["contact"], "variant": e["variant"], "seed": e["seed"],
                            "check_failures": e["check_failures"]} for _, e in failing]}
    lines = ["| contact | variant | piles | dip ratio (centre / maximum) mean ± s.e. (s.d.) | ring dip ratio (centre / R/8-R/3) mean ± s.e. (s.d.) | height [mm] | repose [deg] | contact-force CoV | total base load / weights |",
             "|---|---|---|---|---|---|---|---|---|"]
    contacts = sorted({e["contact"] for e in piles})
    for c in contacts:
        result["groups"][c] = {}
        for v in VARIANTS:
            rows = [e for e in piles if e["contact"] == c and e["variant"] == v]
            if not rows:
                continue
            g = {k: stats([r[k] for r in rows if r.get(k) is not None]) for k in FIELDS
                 if any(r.get(k) is not None for r in rows)}
            g["seeds"] = sorted(int(r["seed"]) for r in rows)
            result["groups"][c][v] = g
            d = g["dip_ratio"]
            ring = g.get("dip_ratio_ring", {"mean": float("nan"), "se": float("nan"), "sd": float("nan")})
            load = g.get("base_load_total_over_weights", {}).get("mean", float("nan"))
            lines.append(f"| {c} | {v} | {d['n']} | {d['mean']:.3f} ± {d['se']:.3f} ({d['sd']:.3f}) | "
                         f"{ring['mean']:.3f} ± {ring['se']:.3f} ({ring['sd']:.3f}) | "
                         f"{1e3 * g['pile_height']['mean']:.1f} | {g['angle_of_repose_deg']['mean']:.1f} | "
                         f"{g['contact_force_cov']['mean']:.3f} | {load:.4f} |")
    lines += ["", "| contact | claim | dip measure | difference (b − a) ± s.e. | resolved at 2 s.e.? | piles per variant to resolve 0.05 |",
              "|---|---|---|---|---|---|"]
    for c, (key, measure), (a, b, what) in ((c, m, w) for c in contacts for w in COMPARISONS for m in DIPS):
        groups = result["groups"][c]
        if a not in groups or b not in groups or key not in groups[a] or key not in groups[b]:
            continue
        da, db = groups[a][key], groups[b][key]
        diff = db["mean"] - da["mean"]
        se = math.sqrt(da["se"] ** 2 + db["se"] ** 2)
        need = math.ceil((da["sd"] ** 2 + db["sd"] ** 2) / (RESOLVE / 2) ** 2) if math.isfinite(se) else None
        enough = min(da["n"], db["n"]) >= MIN_PILES
        resolved = bool(enough and math.isfinite(se) and abs(diff) >= 2 * se)
        verdict = ("yes" if resolved else "no") if enough else f"too few piles (< {MIN_PILES} per variant)"
        result["comparisons"].append({"contact": c, "a": a, "b": b, "claim": what, "measure": key,
                                      "difference": diff, "se": se,
                                      "resolved": resolved, "enough_piles": enough,
                                      "piles_needed_per_variant": need, "piles_now": [da["n"], db["n"]]})
        estimate = "unknown (one pile each)" if need is None else (
            str(need) if enough else f"{need}, from a rough scatter")
        lines.append(f"| {c} | {what}: {b} − {a} | {measure} | {diff:+.3f} ± {se:.3f} | {verdict} | "
                     f"{estimate} (now {da['n']}, {db['n']}) |")
    lines += ["", "| contact | variant | " + " | ".join(name for _, name in HOMOGENEITY) + " |",
              "|---|---|" + "---|" * len(HOMOGENEITY)]
    for c in contacts:
        for v, g in result["groups"][c].items():
            cells = []
            for k, _ in HOMOGENEITY:
                m = g.get(k)
                cells.append(f"{m['mean']:.3f} ± {m['se']:.3f}" if m else "—")
            lines.append(f"| {c} | {v} | " + " | ".join(cells) + " |")
    shape = [("pile_height", "height [mm]", 1e3, ".1f"), ("angle_of_repose_deg", "repose, 20-80 % of R [deg]", 1.0, ".1f"),
             ("angle_of_repose_flank_deg", "repose, flank [deg]", 1.0, ".1f"),
             ("height_ratio_ring", "height, centre / ring", 1.0, ".3f"),
             ("dip_ratio_ring_over_height", "ring dip ratio / the height's", 1.0, ".3f")]
    lines += ["", "| contact | variant | " + " | ".join(name for _, name, _, _ in shape) + " |",
              "|---|---|" + "---|" * len(shape)]
    for c in contacts:
        for v, g in result["groups"][c].items():
            cells = [f"{f * g[k]['mean']:{fmt}} ± {f * g[k]['se']:{fmt}} ({g[k]['n']})" if k in g else "—"
                     for k, _, f, fmt in shape]
            lines.append(f"| {c} | {v} | " + " | ".join(cells) + " |")
    cavities = [e for _, e in kept if e.get("void_ratio_cavity_cells")]
    if cavities:
        lines += ["", "Void ratio CoV counting cavities under the surface (cells less than a third as full as the "
                  "median one; analyze.py): " + "; ".join(
                      f"{e['contact']} {e['variant']} seed {e['seed']} ({e['void_ratio_cavity_cells']} cells, CoV "
                      f"{e['void_ratio_cov']:.3f})" for e in cavities)]
    if failing:
        lines += ["", "Left out, failing the pile checks: " + "; ".join(
            f"{e['contact']} {e['variant']} seed {e['seed']} ({'; '.join(e['check_failures'])})" for _, e in failing)]
    json.dump(result, open(os.path.join(out, "ensemble.json"), "w"), indent=1)
    open(os.path.join(out, "ensemble.md"), "w").write("\n".join(lines) + "\n")
    for line in lines:
        if line.startswith("| ") and not line.startswith("| contact"):
            print("sandpile ensemble: " + line)

    plt = plotting.pyplot()
    if plt is not None:
        fig, ax = plt.subplots(figsize=(7, 4))
        labels = []
        for x, (c, v) in enumerate((c, v) for c in contacts for v in VARIANTS if v in result["groups"][c]):
            for (key, measure), dx, light, dark in zip(DIPS, (-0.2, 0.2), ("0.6", "lightsteelblue"), ("k", "tab:blue")):
                if key not in result["groups"][c][v]:
                    continue
                vals = [e[key] for e in piles if e["contact"] == c and e["variant"] == v and e.get(key) is not None]
                ax.plot([x + dx] * len(vals), vals, "o", color=light, ms=4)
                d = result["groups"][c][v][key]
                ax.errorbar([x + dx + 0.1], [d["mean"]], yerr=[d["se"] if math.isfinite(d["se"]) else 0], fmt="s",
                            color=dark, capsize=4, label=measure if x == 0 else None)
            labels.append(f"{v}\n{c}" if len(contacts) > 1 else v)
        ax.axhline(1.0, color="grey", lw=0.8, ls=":")
        ax.set_xticks(range(len(labels)))
        ax.set_xticklabels(labels, fontsize=8)
        ax.set_ylabel("dip ratio")
        ax.legend(fontsize=8, loc="lower right")
        ax.set_title(f"{len(piles)} piles: each pile (light), mean ± standard error (dark)", fontsize=9)
        fig.tight_layout()
        plotting.save(fig, os.path.join(out, "dip_ratio.png"), dpi=120)
        mean_profiles(paths, piles, out, plt)


def mean_profiles(paths, piles, out, plt):
    """Each contact law and variant's base stress profile, the mean over its piles with its
    standard error; effective (the contacts) and, wet, total less hydrostatic."""
    groups = {}
    for path, e in zip(paths, piles):
        rows = list(csv.DictReader(open(os.path.join(os.path.dirname(path), "profile.csv"))))
        groups.setdefault((e["contact"], e["variant"]), []).append(rows)
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    colours = {"dry": "tab:brown", "dry-rolling": "tab:orange", "wet": "tab:blue", "wet-rolling": "tab:cyan"}
    styles = {"hooke": ("-", "--"), "hertz": (":", "-.")}
    for (c, v), members in sorted(groups.items()):
        n = min(len(m) for m in members)
        r = [1e3 * float(members[0][k]["r"]) for k in range(n)]
        solid, dashed = styles.get(c, ("-", "--"))
        kinds = [("effective", solid, False)]        # (name, line, with the excess pore pressure)
        if v.startswith("wet"):
            kinds.append(("total less hydrostatic", dashed, True))
        for name, style, pore in kinds:
            mean, se = [], []
            for k in range(n):
                st = stats([float(m[k]["sigma_zz"]) + (float(m[k]["pore_excess"]) if pore else 0.0) for m in members])
                mean.append(st["mean"])
                se.append(st["se"] if math.isfinite(st["se"]) else 0.0)
            label = f"{v} ({c}), {name}, {len(members)} piles"
            if pore:
                label += f" (+ {float(members[0][0]['pore_hydrostatic']):.0f} Pa hydrostatic)"
            ax.plot(r, mean, style, color=colours.get(v, "k"), label=label, lw=1.4)
            ax.fill_between(r, [a - b for a, b in zip(mean, se)], [a + b for a, b in zip(mean, se)],
                            color=colours.get(v, "k"), alpha=0.15, lw=0)
    ax.set_xlabel("distance from the pile axis r [mm]")
    ax.set_ylabel("vertical stress on the base [Pa]")
    ax.set_title("Base stress per variant: mean over the piles ± standard error", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    plotting.save(fig, os.path.join(out, "profiles.png"), dpi=120)


if __name__ == "__main__":
    main()
