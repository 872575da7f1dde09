#include "cli/option_values.h"

#include <string>

namespace hexproof::cli {
namespace {

std::string option_as_value(std::string& value) {
  if (value.size() > 2 && value.compare(0, 2, "--") == 0)
    return "got the option " + value + " where a value was expected (give this option its value first)";
  return {};
}

}  // namespace

void refuse_options_as_values(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (!option->nonpositional() || option->get_type_size_max() == 0) continue;  // flags take no value
    option->check(CLI::Validator(option_as_value, "", "not an option"));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuse_options_as_values(*sub);
}

}  // namespace hexproof::cli
