#!/usr/bin/env bash
# Zero-shot evaluation of an any-site set policy: `compare` and `stats report` on
#   (a) held-out generated test sites (the first two of each harbour kind in the manifest's test split),
#   (b) the nominal site and its perturbed copy nominal-p01 (the only sites where the nominal-trained
#       paper policy can also run: it needs exactly N = 5 sensors),
#   (c) the estuary site (4 cameras + 2 LiDARs),
# each on the first N_ROUTES test routes with matched seeds, then the summary tables. The full zero-shot
# table (every architecture and training set, all test sites): scripts/zero_shot_eval.sh.
# Usage: scripts/anysite_eval.sh [RUN_DIR]
#   env: N_ROUTES=100, WORKERS=2, OUT=results/compare/anysite, SUMMARY=results/any-site/set-sites (the tables),
#        GEN=layouts/generated (the generated-sites folder), SITES="gen-s0-180 ..." or SITES=all (every
#        test site of GEN's manifest). The large-site run:
#   GEN=layouts/generated-large SITES=all OUT=results/compare/anysite-large SUMMARY=results/compare/anysite-large \
#       scripts/anysite_eval.sh results/runs/anysite-large
#   (RUN_DIR needs its last_model.zip; results/any-site/set-large/policy keeps only its best checkpoints)
set -euo pipefail
RUN=${1:-results/any-site/set-sites/policy}
N=${N_ROUTES:-100}
W=${WORKERS:-2}
OUT=${OUT:-results/compare/anysite}
SUMMARY=${SUMMARY:-results/any-site/set-sites}
GEN=${GEN:-layouts/generated}
GEN_ROUTES=routes/$(basename "$GEN")
MB=(env PYTHONPATH="$PWD" .venv/bin/python -m marinabench.cli)
if [[ "${SITES:-}" == all ]]; then
  read -r -a SITES <<< "$(python3 -c "import json; print(' '.join(json.load(open('$GEN/manifest.json'))['splits']['test']))")"
elif [[ -n "${SITES:-}" ]]; then
  read -r -a SITES <<< "$SITES"
else
  SITES=(gen-s0-180 gen-s0-181 gen-s0-183 gen-s0-184 gen-s0-186 gen-s0-188)
fi
BASE="always-on,random,eig,myopic"
POL="set=$RUN,set-last=$RUN/last_model.zip"   # the checkpoint chosen on the val sites, and the final one
t() { local what=$1 s=$SECONDS; shift; "$@"; echo "  $what: $(( SECONDS - s )) s"; }

# test routes of the generated test sites (cached; 100 test routes each)
"${MB[@]:0:3}" -c "
from pathlib import Path
from marinabench.envs.multisite import ensure_site_routes
ensure_site_routes([Path('$GEN/' + s + '.yaml') for s in '${SITES[*]}'.split()], '$GEN_ROUTES',
                   {'test': 100}, seed=0, progress=False)"

t "compare nominal" "${MB[@]}" compare --layout nominal --layout layouts/perturbed/nominal-p01.yaml --routes routes/nominal --split test \
    --n-routes "$N" --selectors "$BASE,ig-rlss=results/paper/policy/seed-0,$POL" --seed 0 --workers "$W" --quiet \
    --out "$OUT/nominal"
t "compare estuary" "${MB[@]}" compare --layout estuary --routes routes/estuary --split test --n-routes "$N" \
    --selectors "$BASE,$POL" --seed 0 --workers "$W" --quiet --out "$OUT/estuary"
for s in "${SITES[@]}"; do
  t "compare $s" "${MB[@]}" compare --layout "$GEN/$s.yaml" --routes "$GEN_ROUTES/$s" --split test --n-routes "$N" \
      --selectors "$BASE,$POL" --seed 0 --workers "$W" --quiet --out "$OUT/$s"
done
for d in nominal estuary "${SITES[@]}"; do
  t "report $d" "${MB[@]}" stats report "$OUT/$d" --candidate set --out "$OUT/$d/report" --overwrite > /dev/null
done
"${MB[@]:0:3}" scripts/anysite_summary.py --compare "$OUT" --run "$RUN" --out "$SUMMARY"
