#pragma once
/// The recognition experiments' data step: a dataset spec (written beside the results, so a run
/// can be repeated with `kinsim dataset`) rendered into DIR/NAME and read back as VFH views.

#include <filesystem>
#include <string>
#include <vector>

#include "harness/dataset_views.hpp"
#include "harness/experiments/experiment.hpp"

namespace kinsim::harness {

/// Writes options.out/NAME.yaml, renders it into options.out/NAME (kept samples are reused),
/// and describes every sample with `descriptor`.
std::vector<DatasetView> rendered_views(const ExperimentOptions& options, const std::string& name,
                                        const std::string& spec_yaml,
                                        const recognition::ObjectVfhOptions& descriptor = {});

}  // namespace kinsim::harness
