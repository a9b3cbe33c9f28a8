#include "request.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string_view>

#include "option_flags.hpp"
#include "scribble/error.hpp"
#include "scribble/names.hpp"

namespace scribble::studio {
namespace {

// Option names the studio sets itself.
constexpr std::string_view kRefused[] = {"help", "threads"};

// The flag's name without its dashes ("--points" -> "points"): the name the studio's JSON uses.
std::string option_name(std::string_view flag) {
  while (!flag.empty() && flag.front() == '-') flag.remove_prefix(1);
  return std::string(flag);
}

std::string quote(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_.,:/=+%@") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

RenderRequest parse_request(const std::string& text) {
  nlohmann::json options;
  try {
    options = text.empty() ? nlohmann::json::object() : nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error("options", std::string("not valid JSON: ") + e.what());
  }
  if (!options.is_object()) throw Error("options", "expected a JSON object of option names");

  RenderRequest r;
  r.app = std::make_unique<CLI::App>("render");
  r.args = std::make_unique<cli::RenderArgs>();
  r.args->render.stipple.threads = 1;  // one job per core
  cli::add_render_options(*r.app, *r.args);
  std::vector<std::string> names;
  for (const CLI::Option* opt : r.app->get_options()) {
    for (const std::string& n : opt->get_lnames()) {
      if (std::find(std::begin(kRefused), std::end(kRefused), n) == std::end(kRefused)) {
        names.push_back(n);
      }
    }
  }
  std::vector<std::string> argv;
  for (const auto& [name, value] : options.items()) {
    if (std::find(std::begin(kRefused), std::end(kRefused), name) != std::end(kRefused)) {
      throw Error(name, "is set by the studio (each job runs on one core)");
    }
    const CLI::Option* opt = std::find(names.begin(), names.end(), name) != names.end()
                                 ? r.app->get_option_no_throw("--" + name)
                                 : nullptr;
    if (opt == nullptr) {
      const std::vector<std::string_view> views(names.begin(), names.end());
      const std::string hint = did_you_mean(name, views);
      throw Error("options", "unknown option '" + name + "'" + (hint.empty() ? "" : ", " + hint));
    }
    if (opt->get_expected_min() == 0) {  // a flag
      if (!value.is_boolean()) throw Error(name, "expected true or false");
      if (!value.get<bool>()) continue;
      r.flags.push_back("--" + name);
      argv.push_back("--" + name);
      continue;
    }
    if (!value.is_string() && !value.is_number()) {
      throw Error(name, "expected a number or a string, got " + value.dump());
    }
    const std::string v = value.is_string() ? value.get<std::string>() : value.dump();
    r.flags.push_back("--" + name);
    r.flags.push_back(v);
    argv.push_back("--" + name + "=" + v);  // glued: a value such as "-1" stays a value
  }
  std::reverse(argv.begin(), argv.end());  // CLI11 takes the arguments last first
  try {
    r.app->parse(argv);
  } catch (const CLI::ParseError& e) {
    throw Error("options", e.what());
  }
  if (!r.args->pens.empty() || !r.args->pen_file.empty()) {
    throw Error("pens", "colour renders are not in the studio yet (use scribble render --pens)");
  }
  try {
    r.options = cli::render_options(*r.args, Format::kSvg);
  } catch (const OptionError& e) {
    throw Error(option_name(cli::flag_for_field(e.field())), e.reason());
  } catch (const Error& e) {
    if (e.subject().rfind("--", 0) == 0) throw Error(option_name(e.subject()), e.reason());
    throw;
  }
  return r;
}

std::string command_line(const RenderRequest& r, const std::string& input,
                         const std::string& output) {
  std::string line = "scribble render";
  if (!input.empty()) line += " " + quote(input);
  line += " -o " + quote(output);
  for (const std::string& f : r.flags) line += " " + quote(f);
  return line;
}

}  // namespace scribble::studio
