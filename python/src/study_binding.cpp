// sb.sweep and sb.compare: what `swarmbox sweep` and `swarmbox compare` do, from Python, returning
// their rows as Python values. The study runs here, one run after another (the command line adds
// shards, MPI ranks and --resume); its files are the bytes the command writes.
//
//   rows = sb.sweep("worlds/consensus_graph_path.yaml", vary={"controller.gain": [0.5, 1, 2]},
//                   seeds=None, set={"physics": "euler"}, out="renders/gains")
//   [r["measured_rate"] for r in rows]
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>

#include "bindings.hpp"
#include "convert.hpp"
#include "interruptible.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/study/compare.hpp"
#include "swarmbox/study/study_executor.hpp"
#include "swarmbox/study/study_outputs.hpp"

namespace swarmbox::python {
namespace py = pybind11;
namespace {

StudySpec spec_from(const py::dict& vary, const py::object& seeds) {
  StudySpec spec;
  for (const auto& [key, values] : vary) {
    SweepSpec axis;
    axis.key = py::str(key).cast<std::string>();
    if (py::isinstance<py::str>(values) || !py::isinstance<py::iterable>(values))
      throw py::type_error("vary={'" + axis.key + "': ...}: give a list of values, e.g. [0.5, 1, 2]");
    // a string is labelled as itself in sweep.csv and the figures, not as its quoted YAML
    bool strings = false;
    for (const py::handle v : values) {
      axis.values.push_back(yaml_text(v));
      axis.labels.push_back(py::isinstance<py::str>(v) ? v.cast<std::string>() : axis.values.back());
      strings = strings || (py::isinstance<py::str>(v) && !py::hasattr(v, "__swarmbox_yaml__"));
    }
    if (!strings) axis.labels.clear();
    spec.axes.push_back(std::move(axis));
  }
  if (!seeds.is_none()) {
    if (py::isinstance<py::str>(seeds))
      spec.seeds = parse_seeds(seeds.cast<std::string>());
    else
      for (const py::handle s : seeds) {
        spec.seeds.push_back(s.cast<std::uint64_t>());
        // a seed twice would count one start as two samples: n and the intervals would lie
        if (std::count(spec.seeds.begin(), spec.seeds.end(), spec.seeds.back()) > 1)
          throw py::value_error("seeds=: seed " + std::to_string(spec.seeds.back()) +
                                " is given twice (each seed is one sample: give it once)");
      }
  }
  return spec;
}

// a sweep.csv cell as Python: a number, True/False, None where empty
py::object cell(const Metric& metric, const std::string& text) {
  if (text.empty()) return py::none();
  if (metric.flag) return py::bool_(text == "true");
  return py::float_(std::stod(text));
}

py::list rows_to_python(const Study& study, const std::vector<StudyRow>& rows) {
  py::list out;
  for (const StudyRow& row : rows) {
    const StudyRun run = study.run(row.index);
    py::dict d;
    d["run"] = row.index;
    d["label"] = run.label;
    for (std::size_t a = 0; a < study.spec().axes.size(); ++a)
      d[py::str(study.spec().axes[a].key)] = study.value_label(a, run.values[a]);
    d["seed"] = row.seed.empty() ? py::object(py::none()) : py::object(py::int_(std::stoull(row.seed)));
    for (std::size_t m = 0; m < study.metrics().size() && m < row.metrics.size(); ++m)
      d[py::str(study.metrics()[m].name)] = cell(study.metrics()[m], row.metrics[m]);
    d["error"] = row.error.empty() ? py::object(py::none()) : py::object(py::str(row.error));
    d["verdict"] = row.verdict;
    if (row.has_folder) d["folder"] = run.folder;
    out.append(std::move(d));
  }
  return out;
}

py::list sweep(const std::filesystem::path& world, const py::dict& vary, const py::object& seeds, const py::object& set,
               const py::object& out) {
  const Study study(world.string(), overrides_from(set), spec_from(vary, seeds));
  study.validate();  // every grid point, before anything runs
  std::vector<std::size_t> todo(study.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  std::unique_ptr<OutputTransaction> into;
  if (!out.is_none())
    into = std::make_unique<OutputTransaction>(out.cast<std::filesystem::path>(),
                                               OutputClaim{OutputKind::study, {world}});
  const std::vector<StudyRow> rows = interruptibly([&](CancelFlag cancel) {
    ExecutorOptions options;
    options.run.cancel = cancel.flag();
    if (into) options.run.folder = into->folder();
    std::vector<StudyRow> done = run_serially(study, todo, options);
    if (into) {
      write_study_outputs(study, done, into->folder(), StudyOutputOptions{}, cancel);
      into->commit();
    }
    return done;
  });
  return rows_to_python(study, rows);
}

py::object compare(const std::vector<std::filesystem::path>& folders, const std::filesystem::path& out,
                   const py::object& labels) {
  std::vector<RunOnDisk> runs;
  for (const auto& folder : folders) runs.push_back(read_run_folder(folder));
  const std::vector<std::string> names =
      labels.is_none() ? default_labels(runs) : labels.cast<std::vector<std::string>>();
  if (names.size() != runs.size())
    throw py::value_error(std::to_string(names.size()) + " labels for " + std::to_string(runs.size()) + " runs");
  OutputTransaction into(out, {OutputKind::comparison, folders});
  const Json summary = comparison_json(runs, names);
  interruptibly([&](CancelFlag cancel) {
    write_comparison(runs, names, into.folder(), CompareOptions{}, cancel);
    write_file_atomically(into.folder() / "summary.json", summary.dump(2) + "\n");
    into.commit();
    return true;
  });
  return to_python(summary);
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("sweep", &sweep, py::arg("world"), py::arg("vary"), py::arg("seeds") = py::none(), py::arg("set") = py::none(),
        py::arg("out") = py::none(),
        "What swarmbox sweep does: the world run for every combination of vary's values ({key: [values]}, the "
        "first key slowest), once per seed (a list, or 'FIRST:LAST'). Returns one dict per run: run, label, each "
        "key's value, seed, every outcome column of sweep.csv (numbers, True/False, None where none applies), "
        "error, verdict. With out=, writes the study's folder as the command does.");
  m.def("compare", &compare, py::arg("folders"), py::arg("out"), py::arg("labels") = py::none(),
        "What swarmbox compare does: the runs' folders drawn together into out; returns its summary.json as a dict.");
  m.def("_check_run_files", &check_run_files, py::arg("folder"), py::arg("trajectory"),
        "sb.load_run's check: the run's files row by row as compare checks them; returns its robots per step.");
}

}  // namespace swarmbox::python
