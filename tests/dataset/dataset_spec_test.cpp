/// Dataset specs: Caran's protocol by default, every bad value named with file and line; the
/// plan's order, keys and shards.

#include "dataset/dataset_spec.hpp"

#include <set>

#include <gtest/gtest.h>

#include "dataset/dataset_plan.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim {
namespace {

DatasetSpec parse(const std::string& yaml) {
  return parse_dataset_spec(yaml, "spec.yaml", KINSIM_SOURCE_DIR "/scenes");
}

/// The one-line error for `yaml`, or "" when it parses.
std::string error_of(const std::string& yaml) {
  try {
    const DatasetSpec spec = parse(yaml);
    plan_dataset(spec);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(DatasetSpec, CaransProtocolByDefault) {
  const DatasetSpec s = parse("models: [{generator: chair}]\n");
  EXPECT_EQ(s.views.azimuths_deg, (std::vector<double>{0, 30, 45, 60, 90, 120, 135, 150, 180, 210,
                                                       225, 240, 270, 300, 315, 330}));
  EXPECT_EQ(s.views.distances, (std::vector<double>{1.0, 2.0, 3.5}));
  EXPECT_EQ(s.views.count(), 48u);
  ASSERT_EQ(s.sensors.size(), 1u);
  EXPECT_EQ(s.sensors[0].name, "kinect-qvga");
  EXPECT_TRUE(s.floor);
  ASSERT_EQ(s.models.size(), 1u);
  EXPECT_EQ(s.models[0].class_name, "chair");
  EXPECT_EQ(s.models[0].noise, "none");
}

TEST(DatasetSpec, ShippedSpecsLoad) {
  const DatasetSpec small = load_dataset_spec(KINSIM_SOURCE_DIR "/scenes/dataset-small.yaml");
  EXPECT_EQ(plan_dataset(small).samples.size(), 96u);
  const DatasetSpec caran = load_dataset_spec(KINSIM_SOURCE_DIR "/scenes/dataset-caran.yaml");
  EXPECT_EQ(caran.views.count(), 48u);
  const DatasetPlan plan = plan_dataset(caran);
  EXPECT_EQ(plan.samples.size(), 732u * 48u);
  EXPECT_EQ(plan.classes, (std::vector<std::string>{"chair", "table", "bookshelf"}));
}

TEST(DatasetSpec, BadSpecsNameFileLineAndCause) {
  struct Case {
    const char* yaml;
    const char* want;
  };
  const Case cases[] = {
      {"models: [{generator: chair}]\ncolour: red\n", "spec.yaml:2: unknown key 'colour'"},
      {"models:\n  - {generator: sofa}\n", "spec.yaml:2: unknown class 'sofa'"},
      {"models:\n  - {generator: chair, cuont: 2}\n", "spec.yaml:2: unknown key 'cuont'"},
      {"views: {azimuths_deg: []}\nmodels: [{generator: chair}]\n",
       "spec.yaml:1: views.azimuths_deg is empty: the dataset would have no views"},
      {"views: {distances: []}\nmodels: [{generator: chair}]\n", "no views"},
      {"models: []\n", "at least one model"},
      {"seed: 1\n", "at least one model"},
      {"models:\n  - {generator: chair, count: 0}\n", "spec.yaml:2: models[0].count must be"},
      {"models:\n  - {mesh: no-such-mesh.glb, class: crate}\n", "spec.yaml:2: "},
      {"models:\n  - {mesh: no-such-mesh.glb}\n", "a mesh needs its class"},
      {"models:\n  - {generator: chair, first_seed: 3}\n  - {generator: chair, first_seed: 3}\n",
       "spec.yaml:3: models[1]: instance chair-3 is already in the dataset"},
      {"sensors: [kinect-xga]\nmodels: [{generator: chair}]\n", "unknown sensor 'kinect-xga'"},
      {"noise: heavy\nmodels: [{generator: chair}]\n", "noise: expected none, kinect, kinect-fast or kinect-white"},
      {"models: [{generator: chair}\n", "malformed YAML"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.yaml);
    EXPECT_NE(e.find(c.want), std::string::npos) << c.yaml << "\n-> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(
      error_of("models:\n  - {mesh: no-such-mesh.glb, class: crate}\n").find("no-such-mesh.glb"),
      std::string::npos);
}

TEST(DatasetSpec, RoomKeys) {
  const DatasetSpec none = parse("models: [{generator: chair}]\n");
  EXPECT_FALSE(none.room);
  EXPECT_FALSE(none.models[0].room);
  const DatasetSpec defaults = parse("room: {}\nmodels: [{generator: chair, room: true}]\n");
  ASSERT_TRUE(defaults.room);
  EXPECT_EQ(defaults.room->half_extent, 4.0);
  EXPECT_EQ(defaults.room->wall_height, 2.6);
  EXPECT_EQ(defaults.room->furniture, 4);
  EXPECT_EQ(defaults.room->generators, (std::vector<std::string>{"chair", "table", "bookshelf"}));
  EXPECT_EQ(defaults.room->first_seed, 1'000'000u);
  EXPECT_TRUE(defaults.models[0].room);
  const DatasetSpec s = parse(
      "views: {distances: [1.0, 2.0]}\n"
      "room: {half_extent: 3.0, wall_height: 2.4, furniture: 2, generators: [table], "
      "first_seed: 7}\n"
      "models:\n"
      "  - {generator: chair, room: true}\n"
      "  - {generator: table, first_seed: 5, room: false}\n");
  ASSERT_TRUE(s.room);
  EXPECT_EQ(s.room->half_extent, 3.0);
  EXPECT_EQ(s.room->wall_height, 2.4);
  EXPECT_EQ(s.room->furniture, 2);
  EXPECT_EQ(s.room->generators, (std::vector<std::string>{"table"}));
  EXPECT_EQ(s.room->first_seed, 7u);
  EXPECT_EQ(s.room->line, 2);
  EXPECT_TRUE(s.models[0].room);
  EXPECT_FALSE(s.models[1].room);
  const DatasetSpec shipped =
      load_dataset_spec(KINSIM_SOURCE_DIR "/scenes/dataset-caran-room.yaml");
  ASSERT_TRUE(shipped.room);
  EXPECT_EQ(shipped.room->furniture, 4);
  EXPECT_EQ(plan_dataset(shipped).samples.size(), 132u * 48u);
}

TEST(DatasetSpec, BadRoomKeysNameFileLineAndCause) {
  const std::string m = "models: [{generator: chair, room: true}]\n";
  const std::pair<std::string, std::string> cases[] = {
      {"room: {doors: 2}\n" + m, "spec.yaml:1: unknown key 'doors'"},
      {"room: {half_extent: -1}\n" + m, "room.half_extent"},
      {"room: {half_extent: 25}\n" + m, "room.half_extent must be <= 20 m"},
      {"room: {half_extent: 3.6}\n" + m, "room.half_extent: the view distance 3.5"},
      {"room: {wall_height: 0}\n" + m, "room.wall_height"},
      {"room: {furniture: 40}\n" + m, "room.furniture must be in 0..32"},
      {"room: {furniture: -1}\n" + m, "room.furniture must be in 0..32"},
      {"room: {generators: []}\n" + m, "room.generators must be a non-empty list"},
      {"room: {generators: [sofa]}\n" + m, "room.generators: unknown class 'sofa'"},
      {"room: {first_seed: -3}\n" + m, "room.first_seed must be >= 0"},
      {m, "spec.yaml:1: models[0].room: the spec has no room: section"},
      {"room: {}\nmodels: [{generator: chair, room: maybe}]\n", "models[0].room"},
  };
  for (const auto& [yaml, want] : cases) {
    const std::string e = error_of(yaml);
    EXPECT_NE(e.find(want), std::string::npos) << yaml << "\n-> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(DatasetPlan, OrderKeysAndIds) {
  const DatasetSpec s = parse(
      "sensors: [kinect-qvga, kinect-vga]\n"
      "views: {azimuths_deg: [0, 22.5], distances: [1, 3.5]}\n"
      "models:\n"
      "  - {generator: table, count: 2, first_seed: 10}\n"
      "  - {generator: chair, class: seat}\n"
      "  - {mesh: ../meshes/assets/textured_crate.gltf, class: crate}\n");
  const DatasetPlan p = plan_dataset(s);
  ASSERT_EQ(p.instances.size(), 4u);
  EXPECT_EQ(p.classes, (std::vector<std::string>{"table", "seat", "crate"}));
  EXPECT_EQ(p.instances[1].key, "table-11");
  EXPECT_EQ(p.instances[1].source, "table --seed 11");
  EXPECT_EQ(p.instances[2].class_id, 2);
  EXPECT_EQ(p.instances[3].key, "textured_crate");
  EXPECT_EQ(p.instances[3].instance_id, 4u);
  ASSERT_TRUE(p.instances[3].mesh);
  ASSERT_EQ(p.samples.size(), 4u * 2u * 4u);
  EXPECT_EQ(p.samples[0].key, "table-10/kinect-qvga/d1000_az000");
  EXPECT_EQ(p.samples[1].key, "table-10/kinect-qvga/d1000_az022.500");
  EXPECT_EQ(p.samples[2].key, "table-10/kinect-qvga/d3500_az000");
  EXPECT_EQ(p.samples[4].key, "table-10/kinect-vga/d1000_az000");
  std::set<std::string> keys;
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    EXPECT_EQ(p.samples[i].index, i);
    keys.insert(p.samples[i].key);
    seeds.insert(sample_seed(s.seed, p.samples[i].key));
  }
  EXPECT_EQ(keys.size(), p.samples.size());
  EXPECT_EQ(seeds.size(), p.samples.size());
  EXPECT_NE(sample_seed(1, "a"), sample_seed(2, "a"));
}

TEST(DatasetPlan, ShardsPartitionTheSamples) {
  for (std::size_t total : {0u, 1u, 7u, 96u, 35136u})
    for (int n = 1; n <= 9; ++n) {
      std::size_t expect = 0, smallest = total, largest = 0;
      for (int i = 0; i < n; ++i) {
        const SampleRange r = shard_range(total, i, n);
        EXPECT_EQ(r.begin, expect) << total << " " << n << " " << i;
        expect = r.end;
        smallest = std::min(smallest, r.end - r.begin);
        largest = std::max(largest, r.end - r.begin);
      }
      EXPECT_EQ(expect, total);
      EXPECT_LE(largest - smallest, 1u);
    }
}

}  // namespace
}  // namespace kinsim
