#include "app/decimal_numbers.hpp"

#include <cstdio>
#include <regex>
#include <string>

namespace meshfree::cli {

namespace {

// unsigned: a minus sign is refused too (CLI11 wraps "-1" into the largest unsigned value).
CLI::Validator decimal_integer(bool unsigned_option) {
  return CLI::Validator(
      [unsigned_option](std::string& s) -> std::string {
        static const std::regex pattern("[+-]?[0-9]+");
        if (!std::regex_match(s, pattern)) return "'" + s + "' is not a decimal integer";
        if (unsigned_option && s[0] == '-' && s.find_first_not_of('0', 1) != std::string::npos)
          return "'" + s + "' is not a non-negative integer (>= 0)";
        const std::size_t sign = (s[0] == '+' || s[0] == '-') ? 1 : 0;
        const std::size_t first = s.find_first_not_of('0', sign);
        s = s.substr(0, sign) + (first == std::string::npos ? "0" : s.substr(first));
        return {};
      },
      "");
}

CLI::Validator decimal_real() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        // decimal with optional exponent, or inf/nan (which the cases' own ranges refuse by name)
        static const std::regex pattern(
            "[+-]?(([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?|inf|infinity|nan)",
            std::regex::icase);
        if (!std::regex_match(s, pattern)) return "'" + s + "' is not a decimal number";
        return {};
      },
      "");
}

}  // namespace

std::string exact_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void require_decimal_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type == "INT" || type == "UINT")
      opt->transform(decimal_integer(type == "UINT"));
    else if (type == "FLOAT")
      opt->transform(decimal_real());
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    require_decimal_numbers(*sub);
}

}  // namespace meshfree::cli
