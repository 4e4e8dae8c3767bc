#include "harness/experiments/rendered_views.hpp"

#include <cstdio>

#include "dataset/dataset_generator.hpp"
#include "harness/progress.hpp"
#include "common/atomic_file.hpp"

namespace kinsim::harness {

std::vector<DatasetView> rendered_views(const ExperimentOptions& options, const std::string& name,
                                        const std::string& spec_yaml,
                                        const recognition::ObjectVfhOptions& descriptor) {
  namespace fs = std::filesystem;
  fs::create_directories(options.out);
  const fs::path spec_file = options.out / (name + ".yaml");
  write_file_atomic(spec_file, spec_yaml);
  const DatasetSpec spec = parse_dataset_spec(spec_yaml, spec_file.string(), options.out);
  const DatasetPlan plan = plan_dataset(spec);
  DatasetRunOptions run;
  run.out = options.out / name;
  run.threads = options.threads;
  const long total = static_cast<long>(plan.samples.size());
  {
    Progress progress(name + ": render", options.progress ? total : 0, "samples");
    generate_dataset(spec, plan, run, [&](std::size_t d, std::size_t) {
      if (options.progress) progress.step(static_cast<long>(d));
    });
  }
  Progress progress(name + ": describe", options.progress ? total : 0, "views");
  return read_dataset_views(run.out, {}, descriptor, options.threads,
                            [&](std::size_t d, std::size_t) {
                              if (options.progress) progress.step(static_cast<long>(d));
                            });
}

}  // namespace kinsim::harness
