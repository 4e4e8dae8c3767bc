#pragma once
/// What `kinsim validate-real` writes: result.json, result.md, SVG plots (sigma against depth,
/// residual autocorrelation against lag, normal angle against depth) and a table on stdout.

#include <cstdio>
#include <filesystem>
#include <string>

#include "harness/validation/real_validation.hpp"

namespace kinsim::harness {

/// result.md: per frame the plane, a table per band and the verdicts, with the plots.
std::string real_validation_markdown(const RealValidation& validation);

/// frame<k>_sigma.svg, frame<k>_autocorrelation.svg and frame<k>_normal_angle.svg (k from 1).
void write_real_validation_plots(const RealValidation& validation,
                                 const std::filesystem::path& dir);

/// result.json, result.md and the plots, each written atomically.
void write_real_validation_report(const RealValidation& validation,
                                  const std::filesystem::path& dir);

/// A short table per frame: sigma, spacing, autocorrelation at 1/8/32 px and the 3 cm normal
/// angle, real against simulated, then the verdicts.
void print_real_validation_table(const RealValidation& validation, std::FILE* out);

}  // namespace kinsim::harness
