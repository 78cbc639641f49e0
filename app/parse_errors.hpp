// The messages of the command-line parser's own errors (CLI11's: a number it cannot convert, an
// option given twice, no case, unknown arguments) in the form of every other bad input: the
// option, the value and what is accepted.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace meshfree::cli {

std::string parse_error_message(const CLI::ParseError& e, const CLI::App& app);

}  // namespace meshfree::cli
