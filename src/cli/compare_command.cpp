// swarmbox compare RUN_DIR... --out DIR: runs drawn together from their output folders.
#include <iostream>

#include "cli.hpp"
#include "commands.hpp"
#include "interrupts.hpp"
#include "plugins.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/study/compare.hpp"

namespace swarmbox::cli {

int compare_command(const CompareArgs& args) {
  const InterruptGuard interrupts;
  return with_exit_status([&] {
    load_plugins(args.plugins);  // world.yaml may name a plugin's controller
    std::vector<RunOnDisk> runs;
    for (const std::string& folder : args.runs) runs.push_back(read_run_folder(folder));
    const std::vector<std::string> labels =
        args.labels.empty() ? default_labels(runs) : parse_labels(args.labels, runs.size());
    CompareOptions options;
    std::tie(options.width, options.height) = parse_size(args.size, args.dpi);
    options.dpi = args.dpi;
    options.font_scale = args.font_scale;
    figure_scale(options.width, options.height, options.dpi, options.font_scale);  // refused before reading more
    options.svg = args.svg;
    options.pdf = args.pdf;
    std::vector<std::filesystem::path> inputs(args.runs.begin(), args.runs.end());
    inputs.insert(inputs.end(), args.plugins.begin(), args.plugins.end());
    OutputTransaction out(args.out, {OutputKind::comparison, inputs});
    const CancelFlag cancel(InterruptGuard::flag());
    const auto written = write_comparison(runs, labels, out.folder(), options, cancel);
    write_file_atomically(out.folder() / "summary.json", comparison_json(runs, labels).dump(2) + "\n");
    out.commit();
    if (!args.quiet) {
      for (const auto& f : written) std::cout << "wrote " << (out.target() / f.filename()).string() << "\n";
      std::cout << "wrote " << (out.target() / "summary.json").string() << "\n";
    }
    return static_cast<int>(kOk);
  });
}

}  // namespace swarmbox::cli
