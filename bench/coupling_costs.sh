#!/usr/bin/env bash
# Cost per particle per coupling step of locate, void fraction, forces, exchange and the
# adaptive interval's rates, 1k ... 100k particles; what particles outside the mesh, the
# locator's hint and empty cells cost (bench/costs/coupling_costs.cpp, the adapter alone).
#   bench/coupling_costs.sh [--quick]  -> bench/results/coupling_costs.csv, bench/results/coupling_costs.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bash "$here/../tools/build.sh" > /dev/null
csv=$here/results/coupling_costs.csv
"$here/../build/bin/coupling_costs" "$@" > "$csv"
column -s, -t "$csv"
/usr/bin/python3 - "$csv" "$here/results/coupling_costs.png" "$here/../tools" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
sys.path.insert(0, sys.argv[3])
import plotting
plt = plotting.pyplot()
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
for model, mk in (("centre", "o"), ("divided", "s"), ("trilinear", "^")):
    g = [r for r in rows if r["experiment"] == "growth" and r["model"] == model]
    n = [int(r["particles"]) for r in g]
    a.plot(n, [float(r["total_ns"]) for r in g], "-" + mk, label=f"{model}: total")
g = [r for r in rows if r["experiment"] == "growth" and r["model"] == "centre"]
for k, ls in (("locate_ns", ":"), ("void_fraction_ns", "--"), ("forces_ns", "-."), ("exchange_ns", ":"), ("rates_ns", "--")):
    a.plot([int(r["particles"]) for r in g], [float(r[k]) for r in g], ls, lw=1, label=f"centre: {k[:-3]}")
a.set_xscale("log"); a.set_yscale("log")
a.set_xlabel("particles (cells grow with them, 24 per cell)"); a.set_ylabel("ns per particle per coupling")
a.set_title("cost per particle: flat = linear growth"); a.legend(fontsize=6)
e = [r for r in rows if r["experiment"] == "empty_cells"]
b.plot([int(r["cells"]) for r in e], [float(r["total_ns"]) for r in e], "-o", label="1000 particles, empty cells added")
b.set_xscale("log"); b.set_xlabel("cells"); b.set_ylabel("ns per particle per coupling (adapter)")
b.set_title("cells without particles"); b.legend(fontsize=7)
b.set_ylim(bottom=0)
fig.tight_layout(); plotting.save(fig, sys.argv[2], dpi=120)
PY
