# The lab's path graph P4 driven by the Laplacian form written in Python (consensus.py registers it
# as laplacian_consensus). The same robots, graph and gain as worlds/consensus_graph_path.yaml.
name: Python consensus on the path P4
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  named: path
controller: {type: laplacian_consensus, gain: 1}
