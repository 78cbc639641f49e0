// Numbers on the command line are decimal: CLI11 converts integers with base detection
// (strtoll base 0: "0x10" is 16, "010" is 8) and reals with strtod (hexadecimal floats). This
// check, put on every numeric option of every case, refuses anything else with exit 2.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace meshfree::cli {

// Adds the decimal check to every INT, UINT and FLOAT option of app and its subcommands;
// integer leading zeros are dropped (so "010" is ten, not octal eight).
void require_decimal_numbers(CLI::App& app);

// v with 17 significant digits, for the default string of an option whose default does not
// survive CLI11's 6-digit default strings (1/(100 pi)): run.toml repeats such runs exactly.
std::string exact_number(double v);

}  // namespace meshfree::cli
