#include "completion.hpp"

#include <functional>
#include <map>

namespace swarmbox::cli {
namespace {

// the values an option takes, where they are a few words
const std::map<std::string, std::string> kOptionValues{{"--format", "csv hdf5 csv,hdf5"}};

std::string option_words(const CLI::App& app) {
  std::string words;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& name : o->get_lnames()) words += " --" + name;
    for (const std::string& name : o->get_snames()) words += " -" + name;
  }
  return words.empty() ? words : words.substr(1);
}

}  // namespace

std::string bash_completion(const CLI::App& app) {
  const std::function<bool(const CLI::App*)> every = [](const CLI::App* sub) { return !sub->get_group().empty(); };
  std::string commands, cases;
  for (const CLI::App* sub : app.get_subcommands(every)) {
    commands += (commands.empty() ? "" : " ") + sub->get_name();
    cases += "    " + sub->get_name() + ") options=\"" + option_words(*sub) + "\" ;;\n";
  }
  std::string values;
  for (const auto& [option, words] : kOptionValues) values += "    " + option + ") COMPREPLY=($(compgen -W \"" + words + "\" -- \"$cur\")); return ;;\n";
  return "# bash completion for swarmbox, written by `swarmbox completion bash` (generated: do not edit)\n"
         "_swarmbox() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\" options\n"
         "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
         "    COMPREPLY=($(compgen -W \"" + commands + " --help --version\" -- \"$cur\"))\n"
         "    return\n"
         "  fi\n"
         "  case \"$prev\" in\n" + values +
         "  esac\n"
         "  case \"${COMP_WORDS[1]}\" in\n" + cases +
         "    *) options=\"\" ;;\n"
         "  esac\n"
         "  if [[ \"$cur\" == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))  # worlds, folders, plugins\n"
         "  fi\n"
         "}\n"
         "complete -o filenames -o bashdefault -F _swarmbox swarmbox\n";
}

}  // namespace swarmbox::cli
