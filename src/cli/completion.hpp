#pragma once
// The bash completion script, written from the command line's own description (its subcommands and
// their options), so it cannot fall behind: `swarmbox completion bash`, generated at build time and
// installed as share/bash-completion/completions/swarmbox.
#include <CLI/CLI.hpp>
#include <string>

namespace swarmbox::cli {

std::string bash_completion(const CLI::App& app);

}  // namespace swarmbox::cli
