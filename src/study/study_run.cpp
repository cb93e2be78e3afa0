// One run of a study: its world, its Simulation, its outputs, and the row it adds to sweep.csv.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <system_error>

#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/outputs/verdicts.hpp"
#include "swarmbox/study/study.hpp"

namespace swarmbox {
namespace {

std::string number_cell(double v) {
  std::string out;
  if (std::isfinite(v)) append_number(out, v);
  return out;
}

std::string number_cell(const std::optional<double>& v) {
  return v ? number_cell(*v) : std::string();
}

std::string flag_cell(bool v) {
  return v ? "true" : "false";
}

std::vector<std::string> metric_cells(const Study& study, const World& world, const RunResult& r) {
  const StudyKind kind = study.kind();
  std::vector<std::string> c{std::to_string(world.robots.size()), std::to_string(r.collisions.episodes),
                             flag_cell(r.collisions.episodes > 0), number_cell(r.collisions.min_clearance())};
  const auto blank = [&](std::size_t n) { c.insert(c.end(), n, std::string()); };
  if (kind == StudyKind::navigation) {
    if (const auto& n = r.navigation)
      c.insert(c.end(),
               {number_cell(n->max_final_distance()), flag_cell(n->all_reached()), number_cell(n->time_all_reached())});
    else
      blank(3);
  }
  if (kind == StudyKind::consensus) {
    if (const auto& k = r.consensus) {
      const bool trivial = k->nothing_to_agree_on();
      c.insert(c.end(),
               {number_cell(k->graph.algebraic_connectivity), number_cell(k->predicted.rate_continuous),
                // a rate fitted to a split or a blocked decay measures neither the graph nor the law
                number_cell(k->predicted.rate_discrete), number_cell(k->rate_comparable() ? k->measured_rate : std::nullopt),
                flag_cell(k->rate_comparable()),
                number_cell(k->blocked ? std::optional<double>(k->blocked->distance) : std::nullopt),
                flag_cell(k->split.has_value()),
                flag_cell(trivial), flag_cell(k->time_to_consensus.has_value()), number_cell(k->time_to_consensus),
                number_cell(k->final_disagreement)});
    } else {
      blank(11);
    }
  }
  if (kind == StudyKind::flocking) {
    if (const auto& f = r.flocking)
      c.insert(c.end(),
               {number_cell(f->min_separation), number_cell(f->min_separation_last_quarter),
                number_cell(f->min_separation_final), flag_cell(f->packed_since.has_value()),
                number_cell(f->cohesion_radius), std::to_string(f->final_components), std::to_string(f->max_components),
                flag_cell(f->final_components > 1), number_cell(f->final_velocity_disagreement)});
    else
      blank(9);
  }
  // the world's own metrics and its law's, by name: a grid point whose world lists other metrics
  // (or whose law declares others) leaves them empty
  for (const std::string& name : study.user_metrics()) {
    const auto m = std::find_if(r.metrics.begin(), r.metrics.end(), [&](const MetricSeries& s) {
      return s.name == name && (s.source == "world" || s.source == "controller");
    });
    if (m == r.metrics.end() || m->steps == 0) {
      blank(std::size(kMetricStatistics));
      continue;
    }
    c.insert(c.end(), {number_cell(m->final), number_cell(m->mean), number_cell(m->min), number_cell(m->max)});
  }
  return c;
}

}  // namespace

StudyRow run_study_run(const Study& study, std::size_t index, const RunStudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const StudyRun plan = study.run(index);
  StudyRow row;
  row.index = index;
  if (plan.seed) row.seed = std::to_string(*plan.seed);
  try {
    const World world = study.world(index);
    row.seed = std::to_string(world.seed);
    Simulation sim = options.folder.empty() ? Simulation(world) : Simulation(world, options.outputs);
    RunOptions run;
    run.cancel = options.cancel;
    sim.run(run);
    if (!options.folder.empty()) {
      // whatever stops the writing is the machine's, not the world's: the study cannot go on
      try {
        OutputTransaction into(options.folder / plan.folder, {OutputKind::run, {}, true});
        sim.write_outputs(into, options.outputs, CancelFlag(options.cancel));
      } catch (const RunCancelled&) {
        throw;
      } catch (const std::exception& e) {
        throw StudyFailure("run " + std::to_string(index) + ": cannot write " +
                           (options.folder / plan.folder).string() + ": " + e.what());
      }
      row.has_folder = true;
    }
    row.metrics = metric_cells(study, sim.world(), sim.result());
    const std::vector<std::string> verdicts = run_verdicts(sim.world(), sim.result());
    if (!verdicts.empty()) row.verdict = verdicts.back();  // the controller's own line says most
    if (options.result) *options.result = sim.result();
    if (options.world) *options.world = sim.world();
  } catch (const RunCancelled&) {
    throw;
  } catch (const StudyFailure&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw StudyFailure("run " + std::to_string(index) + ": out of memory");
  } catch (const std::system_error& e) {  // the file system or the threads: not the world's doing
    throw StudyFailure("run " + std::to_string(index) + ": " + e.what());
  } catch (const std::exception& e) {
    row.metrics.clear();
    row.has_folder = false;
    row.error = e.what();
  }
  row.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace swarmbox
