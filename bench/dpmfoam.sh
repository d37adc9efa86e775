#!/usr/bin/env bash
# Side by side with OpenFOAM's own DPMFoam (Debian's package): one sphere (d = 1 mm,
# rho_p = 2650) released at rest 3 mm under the surface of the settling smoke's tank
# (42 mm square, 48 mm of water, cells of 6 mm, 0.4 s, CFD step 1 ms), settling to its
# terminal velocity and landing on the bottom.
#   soilFoam: cases/settling/Allrun --smoke --drop -0.003 (Di Felice drag, DEM dt 1e-5 s x 100)
#   DPMFoam:  bench/dpmfoam/ (sphereDrag, one parcel, the same mesh and CFD step)
# Each against the analytical solution with its own drag law (the two laws differ by a few
# percent at Re ~ 150). Wall time of each solver; terminal velocity and RMS velocity error
# over the fall (until 1 cell above the bottom).
#   bench/dpmfoam.sh   -> bench/results/dpmfoam.csv, bench/results/dpmfoam.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"
out=$here/results/dpmfoam
rm -rf "$out"; mkdir -p "$out"
"$root/cases/settling/Allrun" --smoke --drop -0.003 --out "$out/soilfoam" > "$out/soilfoam.log" 2>&1 \
  || { tail "$out/soilfoam.log"; die "soilFoam run failed"; }
cp -r "$here/dpmfoam" "$out/case"
(cd "$out/case" && blockMesh > log.blockMesh 2>&1)
start=$(date +%s.%N)
(cd "$out/case" && DPMFoam > log.DPMFoam 2>&1) || { tail -20 "$out/case/log.DPMFoam"; die "DPMFoam failed"; }
dpm_wall=$(elapsed "$start" 3)
$PYTHON - "$out" "$dpm_wall" "$here/results" "$here/../tools" <<'PY'
import csv, glob, json, math, os, re, sys
out, dpm_wall, results = sys.argv[1], float(sys.argv[2]), sys.argv[3]
d, rho_p, rho_f, mu, g = 1e-3, 2650.0, 1000.0, 1e-3, 9.81
m = rho_p * math.pi * d**3 / 6
V = math.pi * d**3 / 6
A = math.pi * d**2 / 4

def cd_sphere(re):   # OpenFOAM's sphereDrag
    return 0.424 if re > 1000 else 24.0 / re * (1 + re ** (2 / 3) / 6) if re > 0 else 0.0

def analytical(cd, t_end=0.4, dt=1e-5):
    v, t, rows = 0.0, 0.0, []
    while t < t_end:
        re = rho_f * abs(v) * d / mu
        f = -(rho_p - rho_f) * V * g + (0.5 * rho_f * cd(re) * A * v * abs(v) * -1 if re > 0 else 0.0)
        v += dt * f / m
        t += dt
        rows.append((t, v))
    return rows

def at(rows, t):
    i = min(range(len(rows)), key=lambda k: abs(rows[k][0] - t))
    return rows[i][1]

ana = analytical(cd_sphere)
vt_ana = min(v for _, v in ana)
# DPMFoam: the parcel's velocity at every write time
sim = []
for tdir in glob.glob(out + "/case/[0-9]*"):
    f = os.path.join(tdir, "lagrangian", "kinematicCloud", "U")
    if not os.path.exists(f):
        continue
    txt = open(f).read()
    vec = re.search(r"\(\s*\(([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)\)", txt)
    if vec:
        sim.append((float(os.path.basename(tdir)), float(vec.group(3))))
sim.sort()
# the fall: until the analytical sphere is 1 cell (6 mm) above the bottom (it starts at 45 mm)
z, t_land = 0.045, None
for t, v in ana:
    z += v * 1e-5
    if z < 0.006 + 0.0005:
        t_land = t
        break
fall = [(t, v) for t, v in sim if t <= t_land]
plateau = [(t, v) for t, v in fall if abs(at(ana, t) - vt_ana) < 0.005 * abs(vt_ana)]
vt_dpm = sum(v for _, v in plateau) / max(1, len(plateau))
rms_dpm = math.sqrt(sum((v - at(ana, t)) ** 2 for t, v in fall) / len(fall)) / abs(vt_ana)
s = json.load(open(out + "/soilfoam/summary.json"))
log = open(out + "/soilfoam/run/CFD/log.soilFoam").read()
soil_total = float(re.search(r"^\s*total\s+([0-9.]+) s", log, re.M).group(1))
dpm_log = open(out + "/case/log.DPMFoam").read()
exec_t = [float(x) for x in re.findall(r"ExecutionTime = ([0-9.e+-]+) s", dpm_log)]
rows = [
    dict(solver="soilFoam", drag="Di Felice", wall_s=soil_total, terminal_error=s["terminal_velocity_rel_error"],
         rms_error=s["velocity_rms_error_over_vt"], v_terminal_analytical=s["terminal_velocity_analytical"]),
    dict(solver="DPMFoam", drag="sphereDrag", wall_s=exec_t[-1] if exec_t else dpm_wall,
         terminal_error=(abs(vt_dpm) - abs(vt_ana)) / abs(vt_ana), rms_error=rms_dpm, v_terminal_analytical=abs(vt_ana)),
]
with open(results + "/dpmfoam.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader(); w.writerows(rows)
for r in rows:
    print(f"{r['solver']:9s} ({r['drag']}): {r['wall_s']:.2f} s, terminal velocity {100 * r['terminal_error']:+.2f} % "
          f"(analytical {r['v_terminal_analytical']:.4f} m/s), RMS over the fall {100 * r['rms_error']:.2f} % of v_t")
sys.path.insert(0, sys.argv[4])
import plotting
plt = plotting.pyplot()
if plt is not None:
    fig, ax = plt.subplots(figsize=(6.5, 4))
    traj = list(csv.DictReader(open(out + "/soilfoam/trajectory.csv")))
    ax.plot([float(r["t"]) for r in traj], [float(r["vz"]) for r in traj], "b-", lw=1, label="soilFoam (Di Felice)")
    ax.plot([t for t, _ in sim], [v for _, v in sim], "r.", ms=3, label="DPMFoam (sphereDrag)")
    ax.plot([t for t, _ in ana[::100]], [v for _, v in ana[::100]], "k--", lw=0.8, label="analytical, sphereDrag")
    ax.set_xlabel("t [s]"); ax.set_ylabel("v_z [m/s]"); ax.legend(fontsize=8)
    ax.set_title("one sphere settling in water: soilFoam and DPMFoam")
    fig.tight_layout(); plotting.save(fig, os.path.join(plotting.BENCH_RESULTS, "dpmfoam.png"), dpi=120)
PY
