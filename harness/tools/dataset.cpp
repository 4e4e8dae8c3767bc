/// kinsim dataset: a spec to a folder of labeled samples, resumable and splittable into shards;
/// --merge joins the shards' manifests, --verify re-checks every file, --browse writes a page to
/// look through it.

#include <cstdio>
#include <memory>

#include "dataset/dataset_generator.hpp"
#include "dataset/dataset_manifest.hpp"
#include "harness/progress.hpp"
#include "harness/tools/dataset_browser.hpp"
#include "harness/tools/scene_tools.hpp"
#include "harness/usage.hpp"

namespace kinsim::harness {

namespace {

void run_verify(const DatasetOptions& a) {
  const VerifyReport r = verify_dataset(a.verify, a.threads);
  for (const std::string& p : r.problems) std::fprintf(stderr, "kinsim: %s\n", p.c_str());
  if (!r.problems.empty())
    throw UsageError(a.verify + ": " + std::to_string(r.problems.size()) + " problem(s) in " +
                     std::to_string(r.samples) + " samples");
  std::printf("verified %zu samples, %zu files in %s: all match their SHA-256\n", r.samples,
              r.files, a.verify.c_str());
}

void run_browse(const DatasetOptions& a) {
  const BrowseResult r = write_dataset_browser(a.browse, a.threads);
  std::printf("wrote %s/index.html: %zu samples", a.browse.c_str(), r.samples);
  if (r.without_pictures) std::printf(", %zu without pictures", r.without_pictures);
  std::printf(" (thumbnails in %s/browse/)\n", a.browse.c_str());
}

void run_generate(const DatasetOptions& a) {
  if (a.out.empty()) throw UsageError("dataset: --out DIR is required");
  DatasetRunOptions o;
  o.out = a.out;
  o.threads = a.threads;
  if (!a.format.empty()) o.layout = a.format;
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

}  // namespace

void run_dataset(const DatasetOptions& a) {
  const int modes = !a.verify.empty() + !a.merge.empty() + !a.spec.empty() + !a.browse.empty();
  if (modes != 1)
    throw UsageError(
        "dataset: give SPEC.yaml --out DIR, or --merge DIR, or --verify DIR, or --browse DIR");
  if (!a.format.empty() && a.spec.empty())
    throw UsageError(
        "dataset: --format goes with SPEC.yaml --out DIR (--merge, --verify and --browse "
        "read the layout from DIR/dataset.json)");
  if (!a.verify.empty()) return run_verify(a);
  if (!a.browse.empty()) return run_browse(a);
  if (!a.merge.empty()) {
    const std::size_t n = merge_manifest_parts(a.merge);
    std::printf("merged the shard manifests of %s: %zu samples in manifest.jsonl\n",
                a.merge.c_str(), n);
    return;
  }
  run_generate(a);
}

}  // namespace kinsim::harness
