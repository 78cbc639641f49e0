#include "app/parse_errors.hpp"

#include <regex>

namespace meshfree::cli {

namespace {

std::string case_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* s :
       const_cast<CLI::App&>(app).get_subcommands([](CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + s->get_name();
  return names;
}

std::string parsed_case(const CLI::App& app) {
  const auto chosen = app.get_subcommands();
  return chosen.empty() ? "" : chosen.front()->get_name();
}

}  // namespace

std::string parse_error_message(const CLI::ParseError& e, const CLI::App& app) {
  const std::string what = e.what();
  std::smatch m;
  if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    static const std::regex form("Could not convert: (\\S+) = (.*)");
    if (std::regex_match(what, m, form))
      return "invalid parameter " + m[1].str() + " = " + m[2].str() +
             ": not a value of this option's type, or beyond its range (meshfree " +
             parsed_case(app) + " --help gives its type and default)";
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    static const std::regex form("(\\S+): At Most 1 required but received (\\d+)");
    if (std::regex_match(what, m, form)) {
      std::string values;
      for (const CLI::App* sub : app.get_subcommands())
        if (const CLI::Option* opt = sub->get_option_no_throw(m[1].str()))
          for (const std::string& v : opt->results()) values += (values.empty() ? "" : ", ") + v;
      return "invalid parameter " + m[1].str() + " = " + values + ": given " + m[2].str() +
             " times; it takes one value (on the command line or in the --config file, once)";
    }
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e) && what.find("subcommand") != std::string::npos)
    return "no case given: run meshfree <case> [options], the cases are " + case_names(app) +
           " (meshfree --help)";
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    static const std::regex form("The following arguments? (was|were) not expected: (.*)");
    if (std::regex_match(what, m, form)) {
      const std::string c = parsed_case(app);
      return "invalid arguments " + m[2].str() + ": not options of meshfree " + c + " (meshfree " +
             c + " --help lists them)";
    }
  }
  return what;
}

}  // namespace meshfree::cli
