// Suggestions for CLI11 parse errors. CLI11 keeps the words it could not place in remaining()
// of the app that met them (the root app for a subcommand's unknown options, which fall through
// to it). A word starting with "--" is matched against the long names of the root's options and
// of the commands parsed so far; a bare word before any command against the command names.
#include "suggest.hpp"

#include <string_view>
#include <vector>

#include "scribble/names.hpp"

namespace scribble::cli {
namespace {

// Every --name of `app`'s own options.
void add_long_names(const CLI::App& app, std::vector<std::string>& out) {
  for (const CLI::Option* opt : app.get_options()) {
    for (const std::string& name : opt->get_lnames()) out.push_back("--" + name);
  }
}

std::string hint(std::string_view word, const std::vector<std::string>& names) {
  const std::vector<std::string_view> views(names.begin(), names.end());
  return did_you_mean(word, views);
}

}  // namespace

std::string usage_message(const CLI::App& app, const CLI::ParseError& error) {
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  std::vector<std::string> words = app.remaining();
  std::vector<std::string> options;
  add_long_names(app, options);
  for (const CLI::App* sub : parsed) {
    for (std::string& w : sub->remaining()) words.push_back(std::move(w));
    add_long_names(*sub, options);
  }
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());

  for (const std::string& word : words) {
    if (word.size() > 2 && word.rfind("--", 0) == 0) {
      const std::string name = word.substr(0, word.find('='));  // --name=value
      if (const std::string h = hint(name, options); !h.empty()) {
        return "unknown option '" + name + "', " + h;
      }
    } else if (parsed.empty() && !word.empty() && word[0] != '-') {
      if (const std::string h = hint(word, commands); !h.empty()) {
        return "unknown command '" + word + "', " + h;
      }
    }
  }
  // The first word where a command belongs, with nothing close to it.
  if (parsed.empty() && !words.empty() && !words[0].empty() && words[0][0] != '-') {
    return "unknown command '" + words[0] + "'";
  }
  return error.what();
}

}  // namespace scribble::cli
