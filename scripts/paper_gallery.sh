#!/usr/bin/env bash
# Draws renders/gallery/paper/: every figure kind at a column's 3.35 × 2.05 in (or the page's
# 6.86 × 2.4 in for small multiples), in the paper context, at 200 dpi — the sizes `swarmbox
# report` prints them at. Usage: scripts/paper_gallery.sh [build/swarmbox]
set -euo pipefail
cd "$(dirname "$0")/.."
S=${1:-build/swarmbox}
out=renders/gallery/paper
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
column=(--size 3.35x2.05in --dpi 200 --context paper -q)
page=(--size 6.86x2.4in --dpi 200 --context paper -q)
mkdir -p "$out"
rm -f "$out"/*.png
keep() {  # keep FOLDER FIGURE NAME: the folder's figure as NAME.png
  cp "$work/$1/$2.png" "$out/$3.png"
}
"$S" run worlds/consensus_all_to_all_5.yaml --out "$work/a2a5" "${column[@]}"
for f in trajectories positions velocities disagreement; do keep a2a5 "$f" "consensus_$f"; done
"$S" run worlds/unicycle_two_obstacles.yaml --out "$work/uni" "${column[@]}"
for f in trajectories velocities field; do keep uni "$f" "unicycle_$f"; done
"$S" run worlds/flocking_circle_radius.yaml --out "$work/circle" "${column[@]}"
for f in trajectories components; do keep circle "$f" "flocking_circle_$f"; done
"$S" run worlds/flocking_olfati_saber_obstacles.yaml --out "$work/lattice" "${page[@]}"
keep lattice lattice olfati_saber_lattice
for g in star path; do "$S" run "worlds/consensus_graph_$g.yaml" --out "$work/$g" --no-plots -q; done
"$S" compare "$work/star" "$work/path" --out "$work/column" "${column[@]}"
for f in compare_trajectories compare_disagreement; do keep column "$f" "$f"; done
"$S" compare "$work/star" "$work/path" --out "$work/page" "${page[@]}"
for f in compare_positions compare_velocities; do keep page "$f" "$f"; done
"$S" sweep worlds/consensus_four_graphs.yaml --out "$work/four" --summary-only "${page[@]}"
keep four sweep sweep_categorical
"$S" sweep worlds/study_flocking_fragmentation.yaml --out "$work/frag" --summary-only --seeds 1:3 "${page[@]}"
keep frag sweep sweep_numeric
"$S" sweep worlds/study_flocking_fragmentation.yaml --out "$work/frag_col" --summary-only --seeds 1:3 "${column[@]}"
keep frag_col sweep_heatmap sweep_heatmap
ls -la "$out"
