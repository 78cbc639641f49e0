// The subcommands of the meshfree executable, one per case of SPEC §6. Each registers its
// options on the app and returns the function that runs it once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace meshfree::cli {

using Runner = std::function<void()>;

Runner add_derivative_study(CLI::App& app);
Runner add_heat(CLI::App& app);
Runner add_burgers3d(CLI::App& app);
Runner add_burgers1d_adaptive(CLI::App& app);
Runner add_burgers2d_adaptive(CLI::App& app);
Runner add_burgers3d_adaptive(CLI::App& app);
Runner add_poiseuille(CLI::App& app);
Runner add_cavity(CLI::App& app);
Runner add_natconv(CLI::App& app);

}  // namespace meshfree::cli
