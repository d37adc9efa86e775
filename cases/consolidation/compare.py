#!/usr/bin/python3
"""1D consolidation against Terzaghi, with c_v measured on the model's own packing.

    compare.py --settled DUMP DATA STEP [--box L Z]   frame of DUMP at STEP -> LIGGGHTS data
                                           file (box L x L x Z with wall type 2; default:
                                           the one-sphere-wide column)
    compare.py RESULTS_DIR [--check]       comparison, summary.json, CSV files and plots

Terzaghi (one-way drainage, drained top, depth z from the top, drainage length H):
    u/u0 = sum_m 2/M sin(M z/H) exp(-M^2 T_v),  M = pi (2m + 1)/2,  T_v = c_v t / H^2
    U(T_v) = 1 - sum_m 2/M^2 exp(-M^2 T_v),     settlement s = U m_v p0 H
with c_v = kappa E_oed / mu, kappa from the seepage run (Darcy: q = kappa dp / (mu H))
and E_oed = 1/m_v from the drained load increment of the stiffness run.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.environ.get("SOILCFD_TOOLS") or
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import foam_results  # noqa: E402
import plotting  # noqa: E402


def terzaghi_u(zd, H, T, terms=200):
    if T <= 0:
        return 1.0 if 0 < zd else 0.0
    s = 0.0
    for m in range(terms):
        M = math.pi * (2 * m + 1) / 2
        s += 2 / M * math.sin(M * zd / H) * math.exp(-M * M * T)
    return s


def terzaghi_U(T, terms=200):
    if T <= 0:
        return 0.0
    return 1 - sum(2 / (math.pi * (2 * m + 1) / 2) ** 2 * math.exp(-(math.pi * (2 * m + 1) / 2) ** 2 * T)
                   for m in range(terms))


def crossing(ts, values, level):
    """First time at which `values` reaches `level` (linear interpolation)."""
    for i in range(1, len(ts)):
        if values[i - 1] < level <= values[i]:
            w = (level - values[i - 1]) / (values[i] - values[i - 1])
            return ts[i - 1] + w * (ts[i] - ts[i - 1])
    return None


def read_dump_frame(path, step):
    lines = open(path).read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            s, n = int(lines[i + 1]), int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            rows = [dict(zip(cols, map(float, l.split()))) for l in lines[i + 9:i + 9 + n]]
            if s == step:
                return rows
            i += 9 + n
        else:
            i += 1
    sys.exit(f"ERROR: {path} has no frame at step {step}")


def write_settled(dump, data, step, box=None):
    rows = read_dump_frame(dump, step)
    r = rows[0]["radius"]
    ztop = max(p["z"] for p in rows)
    if box:   # 3D column: tube L x L, walls of type 2
        L, Z, types = box[0], box[1], 2
    else:     # single file of spheres: tube one sphere wide
        L, Z, types = 2 * r, 1.3 * len(rows) * 2 * r, 1
    with open(data, "w") as f:
        f.write(f"Settled column, step {step} of {dump}\n\n{len(rows)} atoms\n{types} atom types\n\n")
        f.write(f"0 {L!r} xlo xhi\n0 {L!r} ylo yhi\n0 {Z!r} zlo zhi\n\nAtoms\n\n")
        for p in rows:
            rho = p["mass"] / (4 / 3 * math.pi * p["radius"] ** 3)
            f.write(f"{int(p['id'])} 1 {2*p['radius']!r} {rho!r} {p['x']!r} {p['y']!r} {p['z']!r}\n")
    print(f"consolidation: settled packing at step {step}: {len(rows)} spheres, top at {ztop + r:.6e} m")


def read_columns(path):
    out = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        out.append([float(x) for x in line.replace("(", " ").replace(")", " ").split()])
    return out


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--settled":
        box = tuple(map(float, sys.argv[6:8])) if len(sys.argv) > 7 and sys.argv[5] == "--box" else None
        write_settled(sys.argv[2], sys.argv[3], int(sys.argv[4]), box)
        return
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("--check", nargs="?", const="T50,T90,settlement,profile", default=None,
                    help="comma list of targets to assert: T50, T90, settlement, profile")
    args = ap.parse_args()
    res = args.results
    p = json.load(open(os.path.join(res, "parameters.json")))
    rho, mu = p["rho_f"], p["rho_f"] * p["nu"]
    A, p0, t_load = p["A"], p["p0"], p["t_load"]

    top = [tuple(map(float, l.split(",")[:2])) for l in open(os.path.join(res, "top.csv")).readlines()[1:]]
    z_at_load = [z for t, z in top if t <= t_load + 1e-12][-1]
    # Drainage length: from the impermeable base to the top of the packing at t_load (the
    # top sphere's top, or the loading plate).
    if p.get("top") == "plate":
        H = z_at_load
    else:
        settled = read_dump_frame(os.path.join(res, "column.dump"), round(t_load / p["dt_dem"]))
        H = max(q["z"] for q in settled) + settled[0]["radius"]

    # Permeability: steady seepage through the frozen packing.
    flux = read_columns(os.path.join(res, "run/permeability/CFD/postProcessing/topFlux/0/surfaceFieldValue.dat"))
    q = flux[-1][1] / A
    q_prev = flux[-10][1] / A
    kappa = mu * q * H / p["dp_permeability"]
    # Oedometric modulus: drained increment dp at the surcharge's stress level.
    st = open(os.path.join(res, "stiffness.csv")).read().split(",")
    p0s, dps, z0, z1, z2 = map(float, st)
    E_tangent = dps / ((z1 - z2) / H)
    E_secant = p0s / ((z0 - z1) / H) if z0 != z1 else None
    # Terzaghi takes m_v constant over the load step: the secant over the surcharge is the
    # modulus of that step (equal to the tangent for linear springs, stiffer or softer for
    # a real packing, whose contacts multiply with stress).
    E_oed = E_secant if E_secant else E_tangent
    m_v = 1 / E_oed
    c_v = kappa * E_oed / mu
    Tv_of = lambda t: c_v * (t - t_load) / H ** 2

    # Pore pressure at the cell centres of the packing (probes), excess due to the surcharge.
    probe_file = os.path.join(res, "run/consolidation/CFD/postProcessing/porePressure/0/p")
    zprobe = [z for _, _, z in foam_results.probe_points(probe_file)]
    zs = sorted(set(zprobe))   # several probes per height (3D): their mean
    group = [[i for i, z in enumerate(zprobe) if z == zz] for zz in zs]
    rows = []
    for r in read_columns(probe_file):
        if rows and r[0] == rows[-1][0]:
            continue   # the probes write the last step twice
        rows.append([r[0]] + [sum(r[1 + i] for i in g) / len(g) for g in group])
    # What is left of the excess pressure of the settling (or seating) stage at t_load keeps
    # dissipating after it; the problem being linear, it is subtracted with the decay of
    # Terzaghi's first mode, which is all that is left of it by then.
    before = [r for r in rows if r[0] <= t_load + 1e-12][-1]
    residual = max(abs(rho * x) for x in before[1:])
    decay = lambda t: math.exp(-(math.pi / 2) ** 2 * c_v * (t - t_load) / H ** 2)
    series = [(r[0], [rho * (x - b * decay(r[0])) for x, b in zip(r[1:], before[1:])])
              for r in rows if r[0] > t_load + 1e-12]
    inside = [k for k, z in enumerate(zs) if z < H]

    dev_late, dev_early = 0.0, 0.0
    ts, Usim, Uana = [], [], []
    pp_rows = []
    for t, u in series:
        T = Tv_of(t)
        for k in inside:
            ua = terzaghi_u(H - zs[k], H, T)
            dev = abs(u[k] / p0 - ua)
            if T >= 0.1:
                dev_late = max(dev_late, dev)
            else:
                dev_early = max(dev_early, dev)
            pp_rows.append((t, zs[k], u[k]))
        # degree of consolidation from the mean excess pressure (cells of equal height)
        mean_u = sum(u[k] for k in inside) / len(inside)
        ts.append(T)
        Usim.append(1 - mean_u / p0)
        Uana.append(terzaghi_U(T))

    T50s, T90s = crossing(ts, Usim, 0.5), crossing(ts, Usim, 0.9)
    T50a, T90a = crossing(ts, Uana, 0.5), crossing(ts, Uana, 0.9)

    sett = [(t, z_at_load - z) for t, z in top if t > t_load]
    s_end = sett[-1][1]
    s_final_ana = m_v * p0 * H
    s_end_ana = terzaghi_U(Tv_of(sett[-1][0])) * s_final_ana
    err_settle = (s_end - s_end_ana) / s_end_ana
    Us_settle = [s / s_final_ana for _, s in sett]
    T50_settle = crossing([Tv_of(t) for t, _ in sett], Us_settle, 0.5)
    T90_settle = crossing([Tv_of(t) for t, _ in sett], Us_settle, 0.9)
    u0_sim = max(max(u[k] for k in inside) for _, u in series[:max(1, len(series) // 20)])

    with open(os.path.join(res, "pore_pressure.csv"), "w") as f:
        f.write("t,z,u\n")
        for t, z, u in pp_rows:
            f.write(f"{t:.8g},{z:.6g},{u:.6g}\n")
    with open(os.path.join(res, "settlement.csv"), "w") as f:
        f.write("t,s\n")
        for t, s in sett:
            f.write(f"{t:.8g},{s:.6g}\n")

    rel = lambda a, b: (a - b) / b if (a is not None and b) else None
    summary = dict(p)
    summary.update({
        "H": H, "kappa": kappa, "k_hydraulic": kappa * rho * p["g"] / mu,
        "seepage_q": q, "seepage_steady_change": (q - q_prev) / q,
        "E_oed": E_oed, "E_oed_secant_over_p0": E_secant, "E_oed_tangent_at_p0": E_tangent, "m_v": m_v, "c_v": c_v,
        "u0": p0, "u0_simulated_peak": u0_sim, "residual_excess_before_load": residual,
        "T50_simulated": T50s, "T50_analytical": T50a, "T50_rel_error": rel(T50s, T50a),
        "T90_simulated": T90s, "T90_analytical": T90a, "T90_rel_error": rel(T90s, T90a),
        "T50_from_settlement": T50_settle, "T90_from_settlement": T90_settle,
        "settlement_end_simulated": s_end, "settlement_end_analytical": s_end_ana,
        "settlement_final_analytical": s_final_ana, "settlement_rel_error": err_settle,
        "max_dev_u_over_u0_Tv_ge_0.1": dev_late, "max_dev_u_over_u0_Tv_lt_0.1": dev_early,
        "Tv_end": Tv_of(sett[-1][0]),
    })
    json.dump(summary, open(os.path.join(res, "summary.json"), "w"), indent=2)

    print(f"consolidation: H = {H:.5e} m, kappa = {kappa:.4e} m^2, E_oed = {E_oed:.4e} Pa "
          f"(tangent at p0 {E_tangent:.4e}), c_v = {c_v:.4e} m^2/s")
    fmt = lambda x, spec: "n/a" if x is None else format(x, spec)
    pct = lambda a, b: "n/a" if rel(a, b) is None else f"{100 * rel(a, b):+.1f} %"
    print(f"consolidation: T50 simulated {fmt(T50s, '.4f')}, Terzaghi {fmt(T50a, '.4f')} ({pct(T50s, T50a)}); "
          f"T90 simulated {fmt(T90s, '.4f')}, Terzaghi {fmt(T90a, '.4f')} ({pct(T90s, T90a)})")
    print(f"consolidation: settlement at T_v = {Tv_of(sett[-1][0]):.2f}: {s_end:.4e} m, "
          f"Terzaghi {s_end_ana:.4e} m ({100*err_settle:+.1f} %)")
    print(f"consolidation: max |u/u0 - Terzaghi| = {dev_late:.3f} for T_v >= 0.1, "
          f"{dev_early:.3f} for T_v < 0.1; peak u = {u0_sim:.1f} Pa (u0 = {p0:g} Pa)")

    plt = plotting.pyplot()
    if plt is not None:
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        picks = [inside[int(f * (len(inside) - 1))] for f in (0.0, 0.25, 0.5, 0.75, 0.95)]
        Tline = [i * 0.01 for i in range(1, int(max(ts) * 100) + 1)]
        for k, c in zip(picks, ["C0", "C1", "C2", "C3", "C4"]):
            zd = H - zs[k]
            ax.plot(Tline, [terzaghi_u(zd, H, T) for T in Tline], color=c, lw=1.2)
            every = max(1, len(series) // 40)
            ax.plot([Tv_of(t) for t, _ in series[::every]], [u[k] / p0 for _, u in series[::every]],
                    "o", color=c, ms=3.5, label=f"z/H = {zd / H:.2f}")
        ax.set_xscale("log")
        ax.set_xlim(1e-3, max(ts))
        ax.set_xlabel("T_v = c_v t / H^2")
        ax.set_ylabel("excess pore pressure u / u0")
        ax.set_title(f"{p['case']}, {p['N']} spheres: CFD-DEM (points) vs Terzaghi (lines)", fontsize=9)
        ax.legend(fontsize=8, title="depth from the drained top", title_fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        plotting.save_figure(fig, os.path.join(res, "pore_pressure.png"), f"{p['case']}_pore_pressure.png",
                             smoke=bool(p.get("smoke")), dpi=130)

        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        ax.plot([Tv_of(t) for t, _ in sett], [s * 1e6 for _, s in sett], label="CFD-DEM (top sphere)")
        ax.plot(Tline, [terzaghi_U(T) * s_final_ana * 1e6 for T in Tline], "k--", label="Terzaghi U m_v p0 H")
        ax.set_xscale("log")
        ax.set_xlim(1e-3, max(ts))
        ax.set_xlabel("T_v")
        ax.set_ylabel("settlement [um]")
        ax.invert_yaxis()
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        ax.set_title("Settlement of the top of the column", fontsize=9)
        fig.tight_layout()
        plotting.save_figure(fig, os.path.join(res, "settlement.png"), f"{p['case']}_settlement.png",
                             smoke=bool(p.get("smoke")), dpi=130)
    else:
        print("consolidation: matplotlib missing, no plots")

    if args.check:
        wanted = set(args.check.split(","))
        fails = []
        for name, e, tol in (("T50", rel(T50s, T50a), 0.10), ("T90", rel(T90s, T90a), 0.10),
                             ("settlement", err_settle, 0.05)):
            if name in wanted and (e is None or abs(e) > tol):
                fails.append(f"{name} error {e} beyond {tol}")
        if "profile" in wanted and dev_late > 0.05:
            fails.append(f"max |u/u0 - Terzaghi| = {dev_late:.3f} > 0.05 for T_v >= 0.1")
        if fails:
            sys.exit("FAIL: " + "; ".join(fails))


if __name__ == "__main__":
    main()
