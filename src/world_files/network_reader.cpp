#include "network_reader.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbox {

namespace {

// one entry of a graph as read: i hears j with weight w
struct Hearing {
  std::size_t i, j;
  double weight;
};

// The rows (and, for a small graph, the N×N matrix) from what was read: a later entry for the
// same pair replaces an earlier one, a zero weight is no edge
void set_graph(NetworkSpec& spec, std::size_t n, std::vector<Hearing> entries) {
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Hearing& a, const Hearing& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  spec.heard_begin.assign(n + 1, 0);
  spec.heard.clear();
  spec.heard_weight.clear();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (k + 1 < entries.size() && entries[k + 1].i == entries[k].i && entries[k + 1].j == entries[k].j) continue;
    if (entries[k].weight == 0.0) continue;
    spec.heard.push_back(static_cast<std::uint32_t>(entries[k].j));
    spec.heard_weight.push_back(entries[k].weight);
    ++spec.heard_begin[entries[k].i + 1];
  }
  for (std::size_t i = 0; i < n; ++i) spec.heard_begin[i + 1] += spec.heard_begin[i];
  spec.adjacency.clear();
  if (n > kDenseAdjacencyLimit) return;
  spec.adjacency.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = spec.heard_begin[i]; k < spec.heard_begin[i + 1]; ++k)
      spec.adjacency[i * n + spec.heard[k]] = spec.heard_weight[k];
}

std::vector<Hearing> named_graph(const std::string& name, std::size_t n, bool directed) {
  std::vector<Hearing> a;
  // i hears j
  auto hear = [&](std::size_t i, std::size_t j) {
    a.push_back({i, j, 1.0});
    if (!directed) a.push_back({j, i, 1.0});
  };
  if (name == "complete") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (i != j) a.push_back({i, j, 1.0});
  } else if (name == "cycle") {
    for (std::size_t i = 0; i < n && n > 1; ++i) hear(i, (i + n - 1) % n);
  } else if (name == "path") {
    for (std::size_t i = 1; i < n; ++i) hear(i, i - 1);
  } else if (name == "star") {
    for (std::size_t i = 1; i < n; ++i) hear(i, 0);
  }
  return a;  // "empty": no edges
}

std::vector<Hearing> read_edges(const YamlSource& src, MapReader& m, std::size_t n, bool directed) {
  const YAML::Node edges = m.optional("edges");
  const std::string path = m.path_of("edges");
  if (!edges.IsSequence()) src.fail(edges, path, "must be a list of [i, j] pairs, got " + describe(edges));
  const YAML::Node weights = m.optional("weights");
  if (weights.IsDefined() && (!weights.IsSequence() || weights.size() != edges.size()))
    src.fail(weights, m.path_of("weights"), "must list one weight per edge (" + std::to_string(edges.size()) + ")");
  std::vector<Hearing> a;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const YAML::Node edge = edges[e];
    const std::string epath = index_path(path, e);
    if (!edge.IsSequence() || edge.size() != 2) src.fail(edge, epath, "must be a pair [i, j], got " + describe(edge));
    long long ends[2];
    for (std::size_t k = 0; k < 2; ++k) {
      ends[k] = read_integer(src, edge[k], index_path(epath, k));
      if (ends[k] < 0 || ends[k] >= static_cast<long long>(n))
        src.fail(
            edge[k], index_path(epath, k),
            "robot " + std::to_string(ends[k]) + " does not exist (robots are 0 to " + std::to_string(n - 1) + ")");
    }
    if (ends[0] == ends[1]) src.fail(edge, epath, "a self-loop: a robot cannot hear itself");
    double w = 1.0;
    if (weights.IsDefined()) {
      w = read_finite(src, weights[e], index_path(m.path_of("weights"), e));
      if (w < 0.0) src.fail(weights[e], index_path(m.path_of("weights"), e), "must be ≥ 0, got " + weights[e].Scalar());
    }
    const auto i = static_cast<std::size_t>(ends[0]), j = static_cast<std::size_t>(ends[1]);
    a.push_back({i, j, w});  // [i, j]: i hears j
    if (!directed) a.push_back({j, i, w});
  }
  return a;
}

std::vector<double> read_adjacency(const YamlSource& src, MapReader& m, std::size_t n, bool directed) {
  const YAML::Node rows = m.optional("adjacency");
  const std::string path = m.path_of("adjacency");
  if (!rows.IsSequence() || rows.size() != n)
    src.fail(rows, path,
             "must be a " + std::to_string(n) + "×" + std::to_string(n) + " matrix (one row per robot), got " +
                 (rows.IsSequence() ? std::to_string(rows.size()) + " rows" : describe(rows)));
  std::vector<double> a(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const YAML::Node row = rows[i];
    const std::string rpath = index_path(path, i);
    if (!row.IsSequence() || row.size() != n)
      src.fail(row, rpath,
               "must have " + std::to_string(n) + " entries (the matrix is square), got " +
                   (row.IsSequence() ? std::to_string(row.size()) : describe(row)));
    for (std::size_t j = 0; j < n; ++j) {
      const double w = read_finite(src, row[j], index_path(rpath, j));
      if (w < 0.0) src.fail(row[j], index_path(rpath, j), "weights must be ≥ 0, got " + row[j].Scalar());
      if (i == j && w != 0.0) src.fail(row[j], index_path(rpath, j), "a self-loop: the diagonal must be 0");
      a[i * n + j] = w;
    }
  }
  if (!directed)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (a[i * n + j] != a[j * n + i])
          src.fail(rows[i][j], index_path(index_path(path, i), j),
                   "an undirected graph's adjacency must be symmetric (entry [" + std::to_string(j) + "][" +
                       std::to_string(i) + "] differs); set directed: true for a digraph");
  return a;
}

std::vector<Hearing> dense_entries(const std::vector<double>& a, std::size_t n) {
  std::vector<Hearing> entries;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (a[i * n + j] != 0.0) entries.push_back({i, j, a[i * n + j]});
  return entries;
}

}  // namespace

NetworkSpec read_network(const YamlSource& src, const YAML::Node& node, std::size_t n) {
  MapReader m(src, node, "network");
  NetworkSpec spec;
  const std::string type = read_choice(src, m.required("type"), m.path_of("type"), {"complete", "graph", "radius"});
  const YAML::Node directed = m.optional("directed");
  if (directed.IsDefined()) spec.directed = read_bool(src, directed, m.path_of("directed"));
  if (type == "complete") {
    spec.type = NetworkSpec::Type::complete;
    for (const char* key : {"edges", "adjacency", "named", "weights", "rho"})
      m.forbid(key, std::string("a complete network takes no '") + key + "'");
  } else if (type == "radius") {
    spec.type = NetworkSpec::Type::radius;
    const YAML::Node rho = m.required("rho");
    spec.rho = read_finite(src, rho, m.path_of("rho"));
    if (spec.rho <= 0.0) src.fail(rho, m.path_of("rho"), "must be > 0, got " + rho.Scalar());
    if (spec.directed) src.fail(directed, m.path_of("directed"), "a radius network is undirected (hearing is mutual)");
    for (const char* key : {"edges", "adjacency", "named", "weights"})
      m.forbid(key, std::string("a radius network takes no '") + key + "'");
  } else {
    spec.type = NetworkSpec::Type::graph;
    m.forbid("rho", "only radius networks take 'rho'");
    const int given = m.has("edges") + m.has("adjacency") + m.has("named");
    if (given != 1) src.fail(node, "network", "a graph needs exactly one of edges, adjacency or named");
    if (m.has("edges")) {
      set_graph(spec, n, read_edges(src, m, n, spec.directed));
    } else {
      m.forbid("weights", "weights go with 'edges' (an adjacency matrix holds its own)");
      if (m.has("adjacency")) {
        set_graph(spec, n, dense_entries(read_adjacency(src, m, n, spec.directed), n));
      } else {
        const std::string name =
            read_choice(src, m.optional("named"), m.path_of("named"), {"complete", "cycle", "path", "star", "empty"});
        if (name == "complete" && n > kDenseAdjacencyLimit)
          src.fail(m.optional("named"), m.path_of("named"),
                   "a complete graph over " + std::to_string(n) + " robots lists N(N − 1) edges: write network: "
                   "{type: complete}, which every part of swarmbox handles exactly at any size");
        // the families' shapes: directed cycles and paths have robot i hear robot i − 1 (a path's
        // robot 0 leads), a directed star every robot hear robot 0
        set_graph(spec, n, named_graph(name, n, spec.directed));
      }
    }
  }
  if (const YAML::Node dropout = m.optional("dropout"); dropout.IsDefined()) {
    spec.dropout = read_finite(src, dropout, m.path_of("dropout"));
    if (!(spec.dropout >= 0.0 && spec.dropout < 1.0))
      src.fail(dropout, m.path_of("dropout"), "must be a probability in [0, 1), got " + dropout.Scalar());
  }
  if (const YAML::Node delay = m.optional("delay"); delay.IsDefined()) {
    const long long k = read_integer(src, delay, m.path_of("delay"));
    if (k < 0 || k > 100000) src.fail(delay, m.path_of("delay"), "must be a number of steps from 0 to 100000, got " + delay.Scalar());
    spec.delay = k;
  }
  m.finish();
  return spec;
}

}  // namespace swarmbox
