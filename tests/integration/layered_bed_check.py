"""Per layer of the layered bed: the grains' drag against the Di Felice closure at the
layer's own porosity and the flux through it (q / n the interstitial velocity; the grains
are at rest). Reads the last time directory of CFD/ (phi, porosity, U) and the last frame of
results/grains.dump (id z drag_z). Arguments: RUN_DIR TOL DT_DEM [FLUX]: FLUX, the superficial
velocity every face must carry (to 1e-6; n0xV: the bottom cell's porosity times V). Also prints what the cell-centre U of the momentum
equation would have given. Exit 1 if a layer is off by more than TOL (relative)."""
import math
import re
import sys
from pathlib import Path

D, RHO, MU, RHO_GRAIN = 1e-3, 1000.0, 1e-3, 2650.0
CELL = 0.00525


def di_felice(n, u):
    """Drag on one grain at rest in fluid moving at u, seed eqs. (3)-(5), written out here
    independently of the code."""
    if u < 0:
        return -di_felice(n, -u)
    re_p = n * RHO * D * u / MU
    cd = (0.63 + 4.8 / math.sqrt(re_p)) ** 2
    chi = 3.7 - 0.65 * math.exp(-((1.5 - math.log10(re_p)) ** 2) / 2)
    return math.pi / 8 * cd * RHO * D * D * u * u * n ** (1 - chi)


def internal_field(path):
    text = Path(path).read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m:
        body = m.group(3)
        if m.group(1) == "vector":
            return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", body)]
        return [float(v) for v in body.split()]
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    value = m.group(1).strip()
    if value.startswith("("):
        return tuple(map(float, value.strip("()").split()))
    return float(value)


def last_frame(dump):
    lines = Path(dump).read_text().splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
    return [tuple(map(float, l.split())) for l in lines[starts[-1] + 1:] if l.strip()]


def main():
    run, tol, dt = Path(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
    times = sorted((p for p in (run / "CFD").iterdir() if re.fullmatch(r"[0-9.e+-]+", p.name) and p.name != "0"),
                   key=lambda p: float(p.name))
    last = times[-1]
    n = internal_field(last / "porosity")
    phi = internal_field(last / "phi")          # 7 internal faces, bottom to top [m^3/s]
    if isinstance(phi, float):
        phi = [phi] * 7
    u_cell = [v[2] for v in internal_field(last / "U")]
    grains = last_frame(run / "results" / "grains.dump")
    worst = 0.0
    for cell in range(4):
        # Superficial velocity of the cell: the mean of its faces' fluxes (equal at steady state)
        below = phi[cell - 1] if cell > 0 else None
        above = phi[cell]
        q = (above if below is None else 0.5 * (above + below)) / CELL ** 2
        drags = [g[2] for g in grains if cell * CELL <= g[1] < (cell + 1) * CELL]
        mean = sum(drags) / len(drags)
        closure = di_felice(n[cell], q / n[cell])
        old = di_felice(n[cell], u_cell[cell])
        err = mean / closure - 1
        worst = max(worst, abs(err))
        # The grain's response time in the DEM step: m / (beta Gain), Gain = 1/n (continuity)
        tau = RHO_GRAIN * math.pi * D ** 3 / 6 / (closure / (q / n[cell]) / n[cell])
        print(f"layer cell {cell}: n = {n[cell]:.4f}, dt_DEM/tau_eff = {dt / tau:.3g}, q = {q:.6e} m/s, "
              f"{len(drags)} grains, drag {mean:.6e} N, "
              f"closure {closure:.6e} N: {100 * err:+.3f} %; cell-centre U would give {100 * (old / closure - 1):+.2f} %")
    print(f"worst layer {100 * worst:.3f} % (tolerance {100 * tol:.3g} %)")
    ok = worst <= tol
    if len(sys.argv) > 4:
        spec = sys.argv[4]
        want = n[0] * float(spec[3:]) if spec.startswith("n0x") else float(spec)
        # frozen grains: dn/dt = 0, so every face carries the inlet's flux (to the solver's tolerance)
        off = max(abs(f / CELL ** 2 / want - 1) for f in phi)
        print(f"flux through the faces: {min(phi) / CELL ** 2:.9e} to {max(phi) / CELL ** 2:.9e} m/s, "
              f"expected {want:.9e} ({spec}): worst {off:.2e} (tolerance 1e-6)")
        ok = ok and off <= 1e-6
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
