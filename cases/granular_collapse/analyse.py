#!/usr/bin/env python3
"""Granular collapse, one run (a column, loose or dense, in one fluid or dry): the front, the
column's height and the excess pore pressure on the floor under the column against time,
and the final deposit.

    analyse.py RESULTS_DIR [--check]

Reads RESULTS_DIR/parameters.json (Allrun), the prepared column's column.json (column.py),
grains.csv (LIGGGHTS, every 1000 steps), grains_*.dump (positions every 0.02 s) and, wet,
the floor's pressure probes (RESULTS_DIR/run/CFD/postProcessing/basePressure).

  - h(x), the deposit's height: the grains' volume in bins of d over phi0 T d (a layer at
    the column's volume fraction that holds it);
  - L(t), the front: where h, smoothed over 3 d, first falls below d / 2 going out from the
    back wall (grains scattered ahead of the deposit do not count);
  - H(t), the column's height: the mean top of the grains within 4 d of the back wall;
  - p(t), the excess pore pressure on the floor under the column at x = L0 / 3 (where
    Rondon et al.'s sensor was), the probe of the floor cell that holds it, in Pa and over
    P' = phi0 (rho_p - rho_f) g H0; its extremes after a moving average over
    sqrt(H0 / g) (the first few CFD steps carry a spike of the skeleton's elastic release
    at the gate, reported apart), the larger in magnitude being the run's peak;
  - the run-out (L_f - L_i) / L_i, L_i the front measured the same way at the start, and the times at which the front has gone 50 % and 90 % of
    its final run-out (t50, t90), in s and over sqrt(H0 / g);
  - the volume fraction inside the deposit (centres from 2 d above the floor to 2.5 d
    below the top, 3 d or more off the back wall and the gate, where the deposit is at least
    8 d high)
    at the start and the end: the loose
    column contracts and the dense one dilates towards the critical fraction.
Writes RESULTS_DIR/collapse.json, collapse.csv (the time series), deposit.csv (h(x) at the
start and the end) and collapse.png.

--check: exit 1 unless no grain is lost and the column is at rest when released (the mean
kinetic energy of the prepared column's grains below 1e-3 of m g' d per grain).
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.environ.get("SOILCFD_TOOLS", os.path.join(os.path.dirname(__file__), "../../tools")))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_results import function_object  # noqa: E402
import plotting  # noqa: E402
from grains import dumps, front, height_profile, interior_fraction, top_surface  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("results")
ap.add_argument("--check", action="store_true")
args = ap.parse_args()
out = args.results
P = json.load(open(os.path.join(out, "parameters.json")))
col = json.load(open(P["column"]))
d, T, L0, g = P["d"], P["T"], P["L0"], P["g"]
phi0, H0, Pp = col["phi0"], col["H0"], col["P_prime"]
wet = P["fluid"] != "dry"
t_in = math.sqrt(H0 / g)
bin_w = d

# --- the grains: front, height, deposit ------------------------------------------------
series, first_h, last_h, phi_first, phi_last = [], None, None, None, None
for step, x, z, r in dumps(out):
    t = step * P["dt_dem"]
    centres, h = height_profile(x, r, T, phi0, bin_w, P["Lx"])
    L = front(centres, h, 0.5 * d)
    H = top_surface(x, z, r, 0.0, 4 * d, 2 * d)
    series.append({"t": t, "front": L, "height": H})
    if first_h is None:
        first_h = h
        phi_first = interior_fraction(x, z, r, T, 2 * d, d, 8 * d)
    last_h, last_grains = h, (x, z, r)
phi_last = interior_fraction(*last_grains, T, 2 * d, d, 8 * d)
if len(series) < 3:
    raise SystemExit("%s: fewer than 3 position dumps (grains_*.dump); did the run finish?" % out)
ts = np.array([s["t"] for s in series])
Ls = np.array([s["front"] for s in series])
Lf = float(Ls[-1])
Li = float(Ls[0])       # the same measure at the start: the column's own length
runout = Lf - Li


def time_to(frac):
    """First time at which the front has gone frac of its final run-out."""
    if runout <= 0:
        return None
    k = int(np.argmax(Ls - Li >= frac * runout))
    return float(ts[k])


# the front's speed over the last 10 % of the run: has it stopped?
tail = ts >= 0.9 * ts[-1]
late_speed = float(np.polyfit(ts[tail], Ls[tail], 1)[0]) if tail.sum() >= 2 else None

# --- the pore pressure on the floor -----------------------------------------------------
p_t, p_base, probe_x = [], [], None
if wet:
    cfd = os.path.join(out, "run", "CFD")
    rows = function_object(cfd, "basePressure", "p")
    probe_x = [(k + 0.5) * P["cell"] for k in range(P["nx"])]
    k_sensor = min(range(P["nx"]), key=lambda k: abs(probe_x[k] - L0 / 3))
    for row in rows:
        if p_t and row[0] <= p_t[-1]:       # a time written twice: keep the first
            continue
        p_t.append(row[0])
        p_base.append(row[1 + k_sensor] * P["rho_f"])
    p_t, p_base = np.array(p_t), np.array(p_base)
    # extremes of the pressure averaged over t_in, the collapse's fastest time (the first
    # CFD steps carry the skeleton's elastic release at the gate, a spike of a few steps)
    n_avg = max(1, int(round(t_in / (p_t[1] - p_t[0])))) if len(p_t) > 1 else 1
    p_avg = np.convolve(p_base, np.ones(n_avg) / n_avg, mode="valid")
    t_avg = p_t[n_avg - 1:] - 0.5 * (n_avg - 1) * (p_t[1] - p_t[0] if len(p_t) > 1 else 0)
    # the averaged pressure at the dumps' times, for the CSV and the figures
    p_at_dumps = np.interp(ts, t_avg, p_avg)
    k_max, k_min = int(np.argmax(p_avg)), int(np.argmin(p_avg))
    early = p_t < 5 * (p_t[1] - p_t[0]) if len(p_t) > 1 else p_t < 0
    pressure = {"sensor_x": probe_x[k_sensor], "averaged_over_s": n_avg * (p_t[1] - p_t[0]) if len(p_t) > 1 else 0,
                "max_Pa": float(p_avg[k_max]), "t_max": float(t_avg[k_max]),
                "min_Pa": float(p_avg[k_min]), "t_min": float(t_avg[k_min]),
                "max_over_P_prime": float(p_avg[k_max] / Pp), "min_over_P_prime": float(p_avg[k_min] / Pp),
                "first_steps_range_Pa": [float(p_base[early].min()), float(p_base[early].max())],
                "last_Pa": float(p_avg[-1])}
    # the extreme of the larger magnitude: the sign the column's skeleton gives the fluid
    pressure["peak_Pa"] = pressure["max_Pa"] if abs(pressure["max_Pa"]) >= abs(pressure["min_Pa"]) else pressure["min_Pa"]
    pressure["peak_over_P_prime"] = pressure["peak_Pa"] / Pp
    # the mean over the middle third of the run (the dense column's plateau)
    mid = (p_t > ts[-1] / 3) & (p_t < 2 * ts[-1] / 3)
    pressure["mid_run_mean_over_P_prime"] = float(p_base[mid].mean() / Pp) if mid.any() else None
    pressure["end_over_P_prime"] = float(p_avg[-1] / Pp)
    pressure["run_mean_over_P_prime"] = float(p_base.mean() / Pp)
else:
    p_at_dumps = np.zeros_like(ts)
    pressure = None

# --- the grains' own series --------------------------------------------------------------
with open(os.path.join(out, "grains.csv")) as f:
    g_rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
counts = [row["grains"] for row in g_rows]
lost = int(P["N"] - min(counts)) if counts else P["N"]
g_eff = g * (1 - P["rho_f"] / P["rho_p"]) if wet else g
m_grain = P["rho_p"] * math.pi / 6 * d ** 3
ke0 = g_rows[0]["ke_per_grain"] / (m_grain * g_eff * d) if g_rows else None

t90 = time_to(0.9)
summary = {
    "packing": P["packing"], "fluid": P["fluid"], "N": P["N"], "phi0": phi0, "H0": H0, "L0": L0,
    "aspect_ratio": H0 / L0, "P_prime_Pa": Pp, "t_inertial": t_in, "t_end": float(ts[-1]),
    "front_start": Li, "front_final": Lf, "runout": runout, "runout_over_Li": runout / Li,
    "height_final": float(series[-1]["height"]), "height_final_over_H0": float(series[-1]["height"] / H0),
    "t50": time_to(0.5), "t90": t90,
    "t90_over_t_inertial": t90 / t_in if t90 is not None else None,
    "front_speed_last_10pc": late_speed,
    "front_speed_last_10pc_over_L0_per_t_inertial": (late_speed * t_in / L0) if late_speed is not None else None,
    "phi_interior_start": phi_first, "phi_interior_end": phi_last,
    "pressure": pressure, "grains_lost": lost, "ke_first_sample_over_mgd": ke0,
    "ke_at_release_over_mgd": col.get("ke_over_mgd_at_release"),
    "wall_s": json.load(open(os.path.join(out, "wall.json")))["wall_s"] if os.path.exists(os.path.join(out, "wall.json")) else None,
}
with open(os.path.join(out, "collapse.json"), "w") as f:
    json.dump(summary, f, indent=1)
with open(os.path.join(out, "collapse.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["t_s", "front_m", "height_m", "base_pore_pressure_avg_Pa", "front_over_L0", "height_over_H0", "p_over_P_prime"])
    for k, s in enumerate(series):
        w.writerow(["%.4f" % s["t"], "%.6g" % s["front"], "%.6g" % s["height"], "%.6g" % p_at_dumps[k],
                    "%.5g" % (s["front"] / L0), "%.5g" % (s["height"] / H0), "%.5g" % (p_at_dumps[k] / Pp)])
centres = height_profile(np.zeros(1), np.zeros(1), T, phi0, bin_w, P["Lx"])[0]
with open(os.path.join(out, "deposit.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["x_m", "h_start_m", "h_end_m"])
    for k in range(len(centres)):
        w.writerow(["%.6g" % centres[k], "%.6g" % first_h[k], "%.6g" % last_h[k]])

# --- the figure ------------------------------------------------------------------------
plt = plotting.pyplot()
fig, ax = plt.subplots(1, 3, figsize=(14, 4))
ax[0].plot(ts / t_in, Ls / L0, label="front L / L0")
ax[0].plot(ts / t_in, [s["height"] / H0 for s in series], label="height H / H0")
ax[0].set_xlabel("t / sqrt(H0 / g)")
ax[0].legend()
ax[0].set_title("%s column, %s" % (P["packing"], P["fluid"]))
if wet and len(p_t):
    ax[1].plot(p_t / t_in, p_base / Pp, lw=0.5, color="0.6", label="every CFD step")
    ax[1].plot(t_avg / t_in, p_avg / Pp, label="averaged over sqrt(H0 / g)")
    ax[1].legend()
    ax[1].axhline(0, color="k", lw=0.5)
ax[1].set_xlabel("t / sqrt(H0 / g)")
ax[1].set_ylabel("base excess pore pressure / P'")
ax[1].set_title("on the floor at x = L0 / 3")
ax[2].plot(centres / L0, first_h / H0, label="start")
ax[2].plot(centres / L0, last_h / H0, label="end")
ax[2].set_xlabel("x / L0")
ax[2].set_ylabel("h / H0")
ax[2].legend()
fig.tight_layout()
plotting.save(fig, os.path.join(out, "collapse.png"))

line = "%s %s: phi0 %.3f, run-out (Lf - Li)/Li %.2f, t90 %s s" % (
    P["packing"], P["fluid"], phi0, runout / Li, "%.2f" % summary["t90"] if summary["t90"] else "-")
if pressure:
    line += ", base pore pressure extreme %+.0f Pa (%+.2f P')" % (pressure["peak_Pa"], pressure["peak_over_P_prime"])
print("granular_collapse: " + line)

if args.check:
    bad = []
    if lost:
        bad.append("%d grains lost" % lost)
    ke_release = col.get("ke_over_mgd_at_release")
    if ke_release is None or ke_release > 1e-3:
        bad.append("the column is not at rest when released (kinetic energy %s m g' d per grain in %s)"
                   % ("%.2g" % ke_release if ke_release is not None else "unknown", P["column"]))
    if bad:
        print("CHECK FAILED (%s %s): %s" % (P["packing"], P["fluid"], "; ".join(bad)))
        sys.exit(1)
    print("CHECK passed (%s %s): no grain lost, at rest when released" % (P["packing"], P["fluid"]))
