/// kinsim dataset: a spec to a folder of labeled samples, resumable and splittable into shards;
/// --merge joins the shards' manifests, --verify re-checks every file.

#include <cstdio>
#include <memory>

#include "apps/kinsim/commands.hpp"
#include "dataset/dataset_generator.hpp"
#include "dataset/dataset_manifest.hpp"
#include "harness/progress.hpp"

namespace kinsim::cli {

namespace {

struct DatasetArgs {
  std::string spec, out, verify, merge;
  int shard = -1, num_shards = -1, threads = 0;
};

void run_verify(const DatasetArgs& a) {
  const VerifyReport r = verify_dataset(a.verify, a.threads);
  for (const std::string& p : r.problems) std::fprintf(stderr, "kinsim: %s\n", p.c_str());
  if (!r.problems.empty())
    throw UsageError(a.verify + ": " + std::to_string(r.problems.size()) + " problem(s) in " +
                     std::to_string(r.samples) + " samples");
  std::printf("verified %zu samples, %zu files in %s: all match their SHA-256\n", r.samples,
              r.files, a.verify.c_str());
}

void run_generate(const DatasetArgs& a) {
  if (a.out.empty()) throw UsageError("dataset: --out DIR is required");
  DatasetRunOptions o;
  o.out = a.out;
  o.threads = a.threads;
  if ((a.shard < 0) != (a.num_shards < 0)) throw UsageError("--shard and --num-shards go together");
  if (a.num_shards >= 0) {
    if (a.num_shards < 1 || a.num_shards > 9999) throw UsageError("--num-shards must be 1..9999");
    if (a.shard >= a.num_shards)
      throw UsageError("--shard must be in 0.." + std::to_string(a.num_shards - 1));
    o.shard = a.shard;
    o.num_shards = a.num_shards;
    o.sharded = true;
  }
  // Every input problem (spec, meshes) shows before the folder is touched.
  const DatasetSpec spec = load_dataset_spec(a.spec);
  std::vector<std::string> warnings;
  const DatasetPlan plan = plan_dataset(spec, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "kinsim: warning: %s\n", w.c_str());
  const SampleRange range = shard_range(plan.samples.size(), o.shard, o.num_shards);
  Progress progress("dataset", static_cast<long>(range.end - range.begin), "samples");
  const DatasetRunResult r = generate_dataset(spec, plan, o, [&](std::size_t done, std::size_t) {
    progress.step(static_cast<long>(done));
  });
  progress.finish();
  std::printf("dataset %s: %zu samples", a.out.c_str(), r.samples);
  if (o.sharded) std::printf(" (shard %d of %d)", o.shard, o.num_shards);
  std::printf(": %zu rendered, %zu already there\n", r.rendered, r.kept);
}

void run_dataset(const DatasetArgs& a) {
  const int modes = !a.verify.empty() + !a.merge.empty() + !a.spec.empty();
  if (modes != 1)
    throw UsageError("dataset: give SPEC.yaml --out DIR, or --merge DIR, or --verify DIR");
  if (!a.verify.empty()) return run_verify(a);
  if (!a.merge.empty()) {
    const std::size_t n = merge_manifest_parts(a.merge);
    std::printf("merged the shard manifests of %s: %zu samples in manifest.jsonl\n",
                a.merge.c_str(), n);
    return;
  }
  run_generate(a);
}

}  // namespace

void add_dataset_command(CLI::App& app) {
  auto a = std::make_shared<DatasetArgs>();
  CLI::App* cmd = app.add_subcommand(
      "dataset",
      "Render a labeled dataset from a spec (resumable, shardable); merge or verify one");
  cmd->add_option("spec", a->spec, "Dataset spec YAML (models, views, sensors, noise, seed)");
  cmd->add_option("--out", a->out, "Output folder (rerun on it to finish an interrupted run)");
  cmd->add_option("--shard", a->shard, "This process's shard, 0..N-1");
  cmd->add_option("--num-shards", a->num_shards,
                  "Split the samples into N contiguous shards (see --merge)");
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores); output does not depend on it");
  cmd->add_option("--merge", a->merge,
                  "Join DIR's shard manifests into manifest.jsonl once every shard has finished");
  cmd->add_option("--verify", a->verify,
                  "Re-check every file of DIR against its SHA-256; one line per bad file");
  cmd->callback([a] { run_dataset(*a); });
}

}  // namespace kinsim::cli
