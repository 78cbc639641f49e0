// A named choice on the command line (--layout grid | scattered): the option holds the name (so
// run.toml repeats it as written) and sets the enum; any other word is bad input naming the
// option, the word and the names accepted.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree::cli {

template <class Enum>
CLI::Option* add_choice_option(CLI::App& sub, const std::string& option, Enum& value,
                               const std::map<std::string, Enum>& names, const std::string& help) {
  auto name = std::make_shared<std::string>();
  for (const auto& [n, v] : names)
    if (v == value) *name = n;
  return sub.add_option(option, *name, help)
      ->capture_default_str()
      ->each([option, names, name, &value](const std::string& s) {
        const auto it = names.find(s);
        if (it != names.end()) {
          value = it->second;
          return;
        }
        std::string valid;
        for (auto k = names.begin(); k != names.end(); ++k)
          valid += (k == names.begin()            ? ""
                    : std::next(k) == names.end() ? " or "
                                                  : ", ") +
                   k->first;
        throw InputError("invalid parameter " + option + " = " + s + ": must be " + valid);
      });
}

}  // namespace meshfree::cli
