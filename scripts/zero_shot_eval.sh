#!/usr/bin/env bash
# The zero-shot table: every architecture x training set against the baselines, on matched
# seeds, per site class. Resumable: rerunning skips finished chunks (compare resumes) and reports.
#
#   class          sites                                        routes   policies that can run there
#   nominal        nominal, nominal-p01 (5 sensors)             N_NAMED  every one
#   estuary        estuary (6 sensors)                          N_NAMED  the set policies
#   generated      the 20 test sites of layouts/generated       N_GEN    the set policies
#                  (3-8 sensors, never trained on)
#   generated-n5   the 20 test sites of layouts/generated-n5    N_GEN    every one (the paper MLP needs
#                  (3 cameras + 2 LiDARs, nominal order)                 exactly 5 sensors in that order)
#   generated-large the 12 test sites of layouts/generated-large N_GEN   the set policies with n_max >= N
#                  (5-40 sensors, clusters) -- only with LARGE=1
#
# Every (class, site) gets one comparison folder per selector batch, OUT/CLASS/SITE/TAG: the batches run on
# the same episodes (same routes, split, route ids and seed 0: episodes are keyed by route and seed), so a
# policy trained later is compared against the baselines already run, without rerunning EIG-SS.
# scripts/zero_shot_summary.py merges the batches of a site (refusing batches whose episodes differ).
#
# Usage: TAG=NAME ANY=SELECTORS FIVE=SELECTORS scripts/zero_shot_eval.sh
#   ANY: selectors for every site (the baselines, the set policies); FIVE: selectors that need the nominal
#   sensor list (the paper MLP), run on the nominal and generated-n5 classes only.
#   env: OUT=results/compare/zero-shot  N_NAMED=500  N_GEN=50  WORKERS=2
#        CLASSES="nominal estuary generated generated-n5" (generated-large: add it for n_max-40 policies)
# e.g.
#   TAG=base ANY=always-on,random,eig,myopic,set-sites=results/any-site/set-sites/policy scripts/zero_shot_eval.sh
#   TAG=nominal-trained ANY=set-nominal=results/zero-shot/set-nominal/policy \
#       FIVE=paper-nominal=results/paper/policy,paper-sites=results/zero-shot/paper-sites/policy \
#       scripts/zero_shot_eval.sh
# then: python scripts/zero_shot_summary.py --compare results/compare/zero-shot --out results/zero-shot
set -euo pipefail
OUT=${OUT:-results/compare/zero-shot}
N_NAMED=${N_NAMED:-500}
N_GEN=${N_GEN:-50}
W=${WORKERS:-2}
TAG=${TAG:?set TAG, the batch name}
ANY=${ANY:-}
FIVE=${FIVE:-}
read -r -a CLASSES <<< "${CLASSES:-nominal estuary generated generated-n5}"
MB=(env PYTHONPATH="$PWD" .venv/bin/python -m marinabench.cli)
PY=(env PYTHONPATH="$PWD" .venv/bin/python)
t() { local what=$1 s=$SECONDS; shift; "$@"; echo "  $what: $(( SECONDS - s )) s"; }
sel() { local parts=() p; for p in "$@"; do [[ -n "$p" ]] && parts+=("$p"); done; local IFS=,; echo "${parts[*]}"; }

compare_site() {  # compare_site CLASS NAME SELECTORS N_ROUTES compare-args...
  local cls=$1 name=$2 sels=$3 n=$4; shift 4
  [[ -z "$sels" ]] && return 0
  t "compare $cls/$name/$TAG" "${MB[@]}" compare "$@" --split test --n-routes "$n" --selectors "$sels" --seed 0 \
      --workers "$W" --quiet --out "$OUT/$cls/$name/$TAG"
}

generated_class() {  # generated_class CLASS FOLDER SELECTORS
  local cls=$1 gen=$2 sels=$3 routes=routes/$(basename "$2")
  local sites
  read -r -a sites <<< "$("${PY[@]}" -c "import json; print(' '.join(json.load(open('$gen/manifest.json'))['splits']['test']))")"
  "${PY[@]}" -c "
from pathlib import Path
from marinabench.envs.multisite import ensure_site_routes
ensure_site_routes([Path('$gen/' + s + '.yaml') for s in '${sites[*]}'.split()], '$routes', {'test': 100},
                   seed=0, progress=False)"
  for s in "${sites[@]}"; do
    compare_site "$cls" "$s" "$sels" "$N_GEN" --layout "$gen/$s.yaml" --routes "$routes/$s"
  done
}

for cls in "${CLASSES[@]}"; do
  case $cls in
    nominal) compare_site nominal nominal "$(sel "$ANY" "$FIVE")" "$N_NAMED" \
               --layout nominal --layout layouts/perturbed/nominal-p01.yaml --routes routes/nominal ;;
    estuary) compare_site estuary estuary "$ANY" "$N_NAMED" --layout estuary --routes routes/estuary ;;
    generated) generated_class generated layouts/generated "$ANY" ;;
    generated-n5) generated_class generated-n5 layouts/generated-n5 "$(sel "$ANY" "$FIVE")" ;;
    generated-large) generated_class generated-large layouts/generated-large "$ANY" ;;
    *) echo "unknown class '$cls' (nominal, estuary, generated, generated-n5, generated-large)" >&2; exit 2 ;;
  esac
done
echo "compared batch $TAG into $OUT"
