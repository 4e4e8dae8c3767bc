#pragma once
/// The range of every numeric option, checked once where the command line is parsed: a value
/// outside it (NaN and infinities included) is a usage error naming the option.

#include <CLI/CLI.hpp>

namespace kinsim::cli {

/// A number in [lo, hi]; unlike CLI::Range it refuses NaN.
CLI::Validator number_in(double lo, double hi);

/// Adds the table's range check to each option of `app`'s subcommands that it names.
void add_value_ranges(CLI::App& app);

}  // namespace kinsim::cli
