/// A seeded generator and a dataset's sharding from the installed kinsim::procedural and
/// kinsim::dataset: one chair instance, and how 100 samples split over 3 shards.
///   one_generated_model [SEED]

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <dataset/dataset_plan.hpp>
#include <procedural/procedural_model.hpp>

int main(int argc, char** argv) {
  try {
    const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 7;
    const kinsim::Model chair = kinsim::procedural::generate_model("chair", seed);
    std::printf("chair --seed %llu: %zu parts, %zu triangles\n", (unsigned long long)seed,
                chair.parts.size(), chair.triangle_count());
    for (int shard = 0; shard < 3; ++shard) {
      const kinsim::SampleRange r = kinsim::shard_range(100, shard, 3);
      std::printf("shard %d of 3: samples [%zu, %zu)\n", shard, r.begin, r.end);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "one_generated_model: %s\n", e.what());
    return 1;
  }
  return 0;
}
