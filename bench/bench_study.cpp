// What rank 0's dispatcher does for every run of an MPI study: read the row a rank sent (its
// sweep.csv line), and append it to the journal, flushed. Its cost bounds how many ranks one
// dispatcher keeps busy (docs/studies.md's estimate). The study-level speed-up, serial against
// mpirun, is bench/bench_study.sh.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>

#include "swarmbox/study/study.hpp"

using namespace swarmbox;

namespace {

const Study& flocking_study() {
  static const Study study(
      std::string(SWARMBOX_SOURCE_DIR) + "/worlds/study_flocking_fragmentation.yaml", {},
      *load_world(std::string(SWARMBOX_SOURCE_DIR) + "/worlds/study_flocking_fragmentation.yaml").sweep);
  return study;
}

void BM_DispatcherRow(benchmark::State& state) {
  const Study& study = flocking_study();
  const StudyRow row = run_study_run(study, 37);  // a real row: every metric filled, a verdict
  const std::string line = study.csv_line(row);
  const std::string journal_path = "/tmp/swarmbox-bench-journal.csv";
  std::ofstream journal(journal_path, std::ios::trunc);
  for (auto _ : state) {
    StudyRow back = study.parse_csv_line(line);  // what the rank sent
    journal << study.csv_line(back) << '\n' << std::flush;
    benchmark::DoNotOptimize(back);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["row_bytes"] = static_cast<double>(line.size());
  std::remove(journal_path.c_str());
}
BENCHMARK(BM_DispatcherRow);

}  // namespace

BENCHMARK_MAIN();
