#!/usr/bin/env bash
# LIGGGHTS' own settings per case (issue 17, part 4): each shipped case run whole, as the
# test suite runs it, with its DEM/speed.liggghts as it is and with one setting changed at a
# time: the neighbour skin (x0.5, x1.5, x2), atom sorting (off, every 100 steps) and the bin
# size of the neighbour search (a quarter of and the whole pair cut-off d_max + skin, against
# LIGGGHTS' half). The variants of a case alternate, R rounds, each round in another order;
# per round each variant's time over the current one's, the median of the rounds counting.
# Three times per run: the whole process (the Allrun: the case as its user waits for it),
# its processor time (user + system of the Allrun and all it started: what the case costs
# when other work shares the cores, which inflates the wall times but not this) and
# LIGGGHTS' own loops (the sum of its 'Loop time' lines, coupled and standalone).
# Settings left out, and why (docs/validation/dem-settings.md): newton pair on (LIGGGHTS
# refuses it with shear history, which every case has), a check less often than every step
# (a contact could be missed), the communication cut-off (one rank here; it must cover the
# pair cut-off anyway).
#   bench/dem_settings.sh [--cases LIST] [--variants LIST] [--repeat R] [--out DIR]
#   (defaults: every case, every variant, R = 3, DIR = /tmp/soilcfd-dem-settings)
#   -> bench/results/dem_settings.csv, bench/results/dem_settings.png
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/case-functions.sh"

# case: the Allrun's options (the default size where it takes a minute or two, else the test
# suite's) and the largest grain diameter d_max [m] (the pair cut-off is d_max + skin); the
# sandpile twice, dry (LIGGGHTS alone) and wet.
declare -A scene_args=(
  [settling]="" [cloud]="" [consolidation]="--smoke" [consolidation3d]=""
  [fluidised_bed]="--smoke" [granular_collapse]="--smoke" [seepage_column]=""
  [sandpile-dry]="--smoke --variant dry" [sandpile-wet]="--smoke --variant wet")
declare -A scene_dmax=(
  [settling]=1e-3 [cloud]=5e-4 [consolidation]=1e-4 [consolidation3d]=1.2e-4
  [fluidised_bed]=1e-3 [granular_collapse]=1.1e-3 [seepage_column]=1e-3
  [sandpile-dry]=2.4e-3 [sandpile-wet]=2.4e-3)
all_scenes="settling,cloud,consolidation,consolidation3d,fluidised_bed,granular_collapse,seepage_column,sandpile-dry,sandpile-wet"
all_variants="current,skin-x0.5,skin-x1.5,skin-x2,sort-off,sort-100,bin-quarter,bin-whole"

scenes=$all_scenes; variants=$all_variants; repeat=3; out=/tmp/soilcfd-dem-settings
while [ $# -gt 0 ]; do
  case "$1" in
    --cases) opt_value "a comma-separated list of cases" "$@"; scenes=$2; shift ;;
    --variants) opt_value "a comma-separated list of variants" "$@"; variants=$2; shift ;;
    --repeat) opt_int repeat '>= 1' 'rounds of every variant' "$@"; shift ;;
    --out) opt_out out "$@"; shift ;;
    -h|--help) print_usage "$0"; exit 0 ;;
    *) unknown_option "$1" "--cases LIST, --variants LIST, --repeat R, --out DIR" ;;
  esac
  shift
done
IFS=, read -r -a scene_list <<< "$scenes"
IFS=, read -r -a variant_list <<< "$variants"
for s in "${scene_list[@]}"; do
  [ -n "${scene_args[$s]+x}" ] || die "$PROG: --cases: unknown case '$s'; allowed: $all_scenes"
done
for v in "${variant_list[@]}"; do
  [[ ",$all_variants," == *",$v,"* ]] || die "$PROG: --variants: unknown variant '$v'; allowed: $all_variants"
done
[ "${variant_list[0]}" = current ] || die "$PROG: --variants must start with 'current' (the ratios are against it)"
ensure_built
mkdir -p "$out"

# speed_file SOURCE VARIANT DMAX: the case's speed.liggghts with VARIANT's one change.
speed_file() {
  $PYTHON - "$@" <<'PY'
import re, sys
path, variant, dmax = sys.argv[1], sys.argv[2], sys.argv[3]
text = open(path).read()
def line(keyword):
    found = re.findall(rf"^{keyword}\s+(.*?)\s*(?:#.*)?$", text, re.M)
    if len(found) != 1:
        sys.exit(f"ERROR: {path}: needs exactly one '{keyword}' line (found {len(found)})")
    return found[0]
skin = line("neighbor").split()[0]
skin_value = re.sub(r"\$\{(\w+)\}", r"v_\1", skin)       # ${r} -> v_r inside $( )
def replace(keyword, new):
    return re.sub(rf"^{keyword}\s.*$", new, text, count=1, flags=re.M)
if variant == "current":
    pass
elif variant.startswith("skin-x"):
    text = replace("neighbor", f"neighbor     $({variant[6:]}*{skin_value}) bin")
elif variant == "sort-off":
    text = replace("atom_modify", "atom_modify  sort 0 0.0")
elif variant == "sort-100":
    text = replace("atom_modify", "atom_modify  sort 100 0.0")
elif variant.startswith("bin-"):
    share = {"bin-quarter": 0.25, "bin-whole": 1.0}[variant]
    text = replace("neigh_modify",
                   f"neigh_modify {line('neigh_modify')} binsize $({share}*({dmax}+{skin_value}))")
sys.stdout.write(text)
PY
}

# shadow_tree SCENE VARIANT: a tree that is this checkout but for the case's folder, a copy
# with the variant's speed.liggghts (the Allrun finds tools/, build/ and the other cases,
# whose scripts it may share, beside it).
shadow_tree() {
  local scene=$1 variant=$2 case=${1%%-*}
  local tree=$out/trees/$scene-$variant
  rm -rf "$tree"; mkdir -p "$tree/cases"
  local entry
  for entry in "$root"/* "$root"/cases/*; do
    [ "$entry" = "$root/cases" ] || [ "$entry" = "$root/cases/$case" ] \
      || ln -s "$entry" "$tree/${entry#"$root"/}"
  done
  (cd "$root/cases" && tar --exclude="$case/results*" -cf - "$case") | tar -C "$tree/cases" -xf -
  speed_file "$root/cases/$case/DEM/speed.liggghts" "$variant" "${scene_dmax[$scene]}" \
    > "$tree/cases/$case/DEM/speed.liggghts" || die "$PROG: $case/DEM/speed.liggghts: cannot make variant $variant"
  echo "$tree/cases/$case"
}

csv_runs=$out/runs.csv
header="scene,variant,round,wall_s,liggghts_s,cpu_s"
if [ ! -f "$csv_runs" ]; then
  echo "$header" > "$csv_runs"
elif [ "$(head -1 "$csv_runs")" = "scene,variant,round,wall_s,liggghts_s" ]; then
  sed -i -e "1s/.*/$header/" -e '2,$s/$/,/' "$csv_runs"     # runs of the first version: no cpu_s
fi
for scene in "${scene_list[@]}"; do
  declare -A case_dir=()
  for v in "${variant_list[@]}"; do case_dir[$v]=$(shadow_tree "$scene" "$v"); done
  nv=${#variant_list[@]}
  for ((round = 1; round <= repeat; round++)); do
    for ((i = 0; i < nv; i++)); do
      v=${variant_list[$(( (i + round - 1) % nv ))]}     # each round starts one variant later
      if grep -q "^$scene,$v,$round," "$csv_runs"; then continue; fi
      run=$out/runs/$scene/$v/round$round
      rm -rf "$run"; mkdir -p "$(dirname "$run")"
      echo "dem_settings: $scene, $v, round $round of $repeat"
      # shellcheck disable=SC2086
      SOILCFD_SKIP_BUILD=1 /usr/bin/time -f '%e %U %S' -o "$run.time" \
        "${case_dir[$v]}/Allrun" ${scene_args[$scene]} --out "$run" > "$run.log" 2>&1 \
        || { tail "$run.log"; die "$scene with $v failed: $run.log"; }
      read -r wall user system < <(tail -1 "$run.time")
      loops=$(find "$run" -name 'log.*' -type f -exec grep -h '^Loop time of' {} + \
              | awk '{s += $4} END {printf "%.3f", s}')
      echo "$scene,$v,$round,$wall,$loops,$(calc 'round(u + s, 3)' u="$user" s="$system")" >> "$csv_runs"
    done
  done
  unset case_dir
done
$PYTHON "$here/dem_settings.py" "$csv_runs" "$here/results/dem_settings.csv" "$here/results/dem_settings.png"
