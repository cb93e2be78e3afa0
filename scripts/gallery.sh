#!/usr/bin/env bash
# Rebuilds the README's gallery in renders/gallery/ from the lab worlds (each image under 300 KB).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() { ./build/swarmbox run "$@" --quiet > /dev/null; }
mkdir -p renders/gallery
run worlds/unicycle_strong_repulsion.yaml --out "$out/strong" --size 1120x630
cp "$out/strong/field.png" renders/gallery/strong_repulsion_field.png
run worlds/unicycle_two_obstacles.yaml --out "$out/two"
cp "$out/two/trajectories.png" renders/gallery/two_obstacles_trajectories.png
cp "$out/two/velocities.png" renders/gallery/two_obstacles_velocities.png
run worlds/collision_no_repulsion.yaml --out "$out/collision" --frames --fps 10
cp "$out/collision/frames/frame_000006.png" renders/gallery/collision_frame.png
run worlds/swarm_navigation.yaml --out "$out/swarm" --frames --fps 2 --set time.duration=3 --no-plots
cp "$out/swarm/frames/frame_000004.png" renders/gallery/swarm_frame.png
run worlds/consensus_graph_path.yaml --out "$out/path"
cp "$out/path/disagreement.png" renders/gallery/consensus_path_disagreement.png
./build/swarmbox sweep worlds/consensus_convergence_vs_n.yaml --out "$out/sweep" --quiet > /dev/null
cp "$out/sweep/sweep.png" renders/gallery/consensus_sweep.png
run worlds/consensus_digraph_leader.yaml --out "$out/leader" --frames --fps 10 --no-plots --set time.duration=3
cp "$out/leader/frames/frame_000010.png" renders/gallery/consensus_leader_frame.png
run worlds/flocking_swarm_1000.yaml --out "$out/flock" --frames --fps 1 --no-plots --set time.duration=12 --size 960x540
cp "$out/flock/frames/frame_000012.png" renders/gallery/flocking_swarm_frame.png
run worlds/flocking_circle_complete.yaml --out "$out/circle"
cp "$out/circle/trajectories.png" renders/gallery/flocking_circle_trajectories.png
run worlds/flocking_olfati_saber_obstacles.yaml --out "$out/squeeze" --frames --fps 1 --speed 10 --size 960x540
cp "$out/squeeze/frames/frame_000002.png" renders/gallery/olfati_saber_squeeze_frame.png
cp "$out/squeeze/lattice.png" renders/gallery/olfati_saber_lattice.png
sweep() { ./build/swarmbox sweep "$@" --quiet > /dev/null; }
sweep worlds/consensus_four_graphs.yaml --out "$out/graphs"
cp "$out/graphs/compare_disagreement.png" renders/gallery/compare_four_graphs_disagreement.png
sweep worlds/unicycle_obstacle_radius.yaml --out "$out/radii"
cp "$out/radii/compare_trajectories.png" renders/gallery/compare_obstacle_radius_trajectories.png
sweep worlds/unicycle_heading_start.yaml --out "$out/heading"
cp "$out/heading/compare_velocities.png" renders/gallery/compare_heading_start_velocities.png
sweep worlds/flocking_radius.yaml --out "$out/rho"
cp "$out/rho/sweep.png" renders/gallery/flocking_rho_sweep.png
sweep worlds/study_flocking_fragmentation.yaml --summary-only --out "$out/fragmentation"
cp "$out/fragmentation/sweep.png" renders/gallery/study_fragmentation_sweep.png
cp "$out/fragmentation/sweep_heatmap.png" renders/gallery/study_fragmentation_heatmap.png
# the lab report of the consensus part (README, "A report to hand in"): its first page
sweep worlds/consensus_four_graphs.yaml --out "$out/lab/four"
for n in 5 50 100; do run "worlds/consensus_all_to_all_$n.yaml" --out "$out/lab/a2a$n"; done
./build/swarmbox report "$out/lab/four" "$out/lab/a2a5" "$out/lab/a2a50" "$out/lab/a2a100" \
  --config examples/report/report.yaml --out "$out/lab/report.pdf" -q
pdftoppm -r 72 -png -f 1 -l 1 -singlefile "$out/lab/report.pdf" "$out/lab/page1"
cp "$out/lab/page1.png" renders/gallery/report_consensus_page1.png
run worlds/unicycle_two_obstacles.yaml --out "$out/film" --video --fps 10
cp "$out/film/filmstrip.png" renders/gallery/two_obstacles_filmstrip.png
ls -l renders/gallery
