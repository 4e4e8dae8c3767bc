/// The suites of `kinsim bench all`, each with its --quick settings and its report tables.

#include <cmath>
#include <cstdio>

#include "harness/bench/bench.hpp"
#include "harness/bench/bench_suite.hpp"

namespace kinsim::harness {

namespace {

using nlohmann::json;

std::string fmt(const json& v, const char* format = "%.2f") {
  if (!v.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v.get<double>());
  return buf;
}

json render_suite(const BenchAllOptions& a) {
  BenchOptions o;
  o.scene = a.scene;
  o.threads = a.threads;
  o.frames = a.quick ? 5 : 30;
  return bench_render(o);
}

std::vector<ReportTable> render_tables(const json& r) {
  ReportTable t{"Virtual Kinect: frames per second (writers excluded)",
                {"sensor", "strategy", "fps", "ms/frame", "Embree bare loop fps", "ratio",
                 "fps, Kinect noise", "frames timed"},
                {}};
  for (auto it = r.begin(); it != r.end(); ++it)
    for (auto s = it.value()["strategies"].begin(); s != it.value()["strategies"].end(); ++s)
      t.rows.push_back({it.key(), s.key(), fmt(s.value()["fps"], "%.1f"),
                        fmt(s.value()["ms_per_frame"]), fmt(s.value()["embree_fps"], "%.1f"),
                        fmt(s.value()["ratio"]), fmt(s.value()["fps_noise"], "%.1f"),
                        fmt(it.value()["frames_timed"], "%.0f")});
  return {t};
}

json core_suite(const BenchAllOptions& a) {
  CoreBenchOptions o;
  o.scene = a.scene;
  o.threads = a.threads;
  // Time against radius (Bedkowski's Figs. 7-9) needs every section at several radii.
  o.radii = a.quick ? std::vector<float>{0.01f, 0.02f} : std::vector<float>{0.01f, 0.02f, 0.03f};
  o.repeat = a.quick ? 1 : 5;
  o.pcl_repeat = 1;
  o.plots = a.out.string();
  return bench_core(o);
}

std::vector<ReportTable> core_tables(const json& r) {
  std::vector<ReportTable> tables;
  for (auto it = r.begin(); it != r.end(); ++it) {
    const json& per = it.value();
    ReportTable t{
        "Perception core vs PCL 1.13 and Open3D 0.16 (radius / hybrid search for normals), " +
            it.key() + " (" + per["input"]["source"].get<std::string>() + ", " +
            fmt(per["threads"], "%.0f") + " threads)",
        {"section", "radius (cm)", "kinsim ms", "PCL ms", "ratio (PCL / kinsim)", "Open3D ms",
         "ratio (Open3D / kinsim)", "target"},
        {}};
    for (const char* key : {"normals_exact", "normals_fast", "pfh", "fpfh", "pcd_write_binary",
                            "pcd_write_compressed", "pcd_read_binary", "pcd_read_compressed"}) {
      if (!per.contains(key)) continue;
      for (const json& row : per[key]) {
        std::string target = "";
        if (row.contains("target") && row["target"].contains("ratio"))
          target = ">= " + fmt(row["target"]["ratio"], "%g") + "x " +
                   (row["target"]["met"].get<bool>() ? "met" : "not met");
        else if (row.contains("target"))
          target = "<= " + fmt(row["target"]["ms"], "%g") + " ms " +
                   (row["target"]["met"].get<bool>() ? "met" : "not met");
        // Open3D: one time for FPFH, radius-only and hybrid for normals ("radius / hybrid").
        std::string open3d_ms = "-", open3d_ratio = "-";
        if (row.contains("open3d")) {
          const json& o = row["open3d"];
          if (o.contains("ms")) {
            open3d_ms = fmt(o["ms"]), open3d_ratio = fmt(o["ratio"], "%.1f");
          } else if (o.contains("radius") && o.contains("hybrid")) {
            open3d_ms = fmt(o["radius"]["ms"]) + " / " + fmt(o["hybrid"]["ms"]);
            open3d_ratio =
                fmt(o["radius"]["ratio"], "%.1f") + " / " + fmt(o["hybrid"]["ratio"], "%.1f");
          }
        }
        t.rows.push_back(
            {key, row["radius"].is_null() ? "-" : fmt(row["radius"].get<double>() * 100, "%.1f"),
             fmt(row["kinsim_ms"]), fmt(row["pcl_ms"]), fmt(row["ratio"], "%.1f"), open3d_ms,
             open3d_ratio, target});
      }
    }
    tables.push_back(t);
  }
  return tables;
}

std::vector<std::string> core_plots(const json& r) {
  std::vector<std::string> files;
  for (auto it = r.begin(); it != r.end(); ++it) files.push_back("bench-core-" + it.key() + ".svg");
  return files;
}

json motion_suite(const BenchAllOptions& a) {
  BenchOptions o;
  o.scene = a.scene;
  if (a.quick) o.scene.frames = 4;  // pairs cycle over the rendered frames
  o.threads = a.threads;
  o.frames = 20;
  return bench_motion(o);
}

std::vector<ReportTable> motion_tables(const json& r) {
  ReportTable t{"Motion detection per frame pair (normals not included)",
                {"sensor", "median ms", "fastest ms", "normals ms", "pairs timed", "threads"},
                {}};
  for (auto it = r.begin(); it != r.end(); ++it)
    t.rows.push_back({it.key(), fmt(it.value()["ms_per_frame"], "%.3f"),
                      fmt(it.value()["fastest_ms_per_frame"], "%.3f"),
                      fmt(it.value()["normals_ms_per_frame"]),
                      fmt(it.value()["pairs_timed"], "%.0f"), fmt(it.value()["threads"], "%.0f")});
  return {t};
}

json pipeline_suite(const BenchAllOptions& a) {
  BenchOptions o;
  o.scene = a.scene;
  o.threads = a.threads;
  o.frames = a.quick ? 5 : 20;
  o.quick_classifier = a.quick;
  return bench_pipeline(o);
}

std::vector<ReportTable> pipeline_tables(const json& r) {
  ReportTable t{"Online system per frame (medians, ms): render, noise, then perception",
                {"sensor", "render", "noise", "normals", "motion", "descriptors", "classify",
                 "perception", "fps (perception)", "fps (with render)"},
                {}};
  for (auto it = r.begin(); it != r.end(); ++it) {
    const json& v = it.value();
    t.rows.push_back({it.key(), fmt(v["render_ms"]), fmt(v["noise_ms"]), fmt(v["normals_ms"]),
                      fmt(v["motion_ms"]), fmt(v["pfh_ms"]), fmt(v["classify_ms"]),
                      fmt(v["perception_ms"]), fmt(v["fps_perception"], "%.1f"),
                      fmt(v["fps_with_render"], "%.1f")});
  }
  return {t};
}

}  // namespace

const std::vector<BenchSuite>& bench_suites() {
  static const std::vector<BenchSuite> suites = {
      {"render", "the virtual Kinect's frame rate beside Embree's bare tile loop", render_suite,
       render_tables, nullptr},
      {"core", "normals, PFH, FPFH and PCD I/O against PCL 1.13 and Open3D 0.16 on the same frame",
       core_suite, core_tables, core_plots},
      {"motion", "motion detection between consecutive frames of the default sequence",
       motion_suite, motion_tables, nullptr},
      {"pipeline", "the online moving-shape system's stages per frame (render to class)",
       pipeline_suite, pipeline_tables, nullptr},
  };
  return suites;
}

}  // namespace kinsim::harness
