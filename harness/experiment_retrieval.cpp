/// `kinsim experiment retrieval` (Kebüde's check of the VFH + chi-square kd-tree database):
/// every training view, queried, finds itself first; views of the same instances never seen
/// in training (other azimuths, Kinect noise) find that instance among their 3 nearest views.

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "harness/experiment.hpp"
#include "harness/rendered_views.hpp"
#include "harness/svg_plot.hpp"
#include "recognition/global/vfh_recognizer.hpp"
#include "render/dataset/dataset_spec.hpp"

namespace kinsim::cli {

namespace {

const std::vector<std::string> kClasses = {"chair", "table", "bookshelf"};
constexpr std::size_t kMaxRank = 10;

std::string numbers(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return "[" + s.str() + "]";
}

/// The same instances (seeds 0..n-1 of each class) seen from `azimuths`, with or without noise.
std::string spec_yaml(int per_class, const std::vector<double>& azimuths, bool noisy,
                      std::uint64_t seed) {
  std::ostringstream s;
  s << "# kinsim experiment retrieval: " << (noisy ? "query" : "database") << " views\n"
    << "description: \"retrieval "
    << (noisy ? "queries, other azimuths, Kinect noise" : "database, noise-free views") << "\""
    << "\nseed: " << seed << "\nsensors: [kinect-qvga]\n"
    << "views: {azimuths_deg: " << numbers(azimuths)
    << ", distances: [1.0, 2.0, 3.5], sensor_height: 1.0}\nmodels:\n";
  for (const std::string& c : kClasses)
    s << "  - {generator: " << c << ", count: " << per_class
      << ", first_seed: 0, split: " << (noisy ? "query" : "train")
      << ", noise: " << (noisy ? "kinect" : "none") << "}\n";
  return s.str();
}

}  // namespace

ExperimentResult run_retrieval_experiment(const ExperimentOptions& options) {
  const int per_class = options.full ? 20 : 4;
  // The database: the full protocol's 16 azimuths (Caran's; 15 or 30 degrees apart). The
  // queries: the azimuths exactly half-way between two neighbouring database azimuths (7.5 or
  // 15 degrees from the nearest database view), with Kinect noise.
  const std::vector<double> train_az = caran_azimuths_deg();
  std::vector<double> query_az;
  for (std::size_t i = 0; i < train_az.size(); ++i) {
    const double next = i + 1 < train_az.size() ? train_az[i + 1] : train_az[0] + 360.0;
    query_az.push_back(0.5 * (train_az[i] + next));
  }
  // The descriptor `kinsim experiment caran` chooses on its validation views (noisy room views
  // of instances seen nowhere here): the normal radius grows with the distance.
  recognition::ObjectVfhOptions descriptor;
  descriptor.normal_radius_per_metre = 0.03f;
  const std::vector<DatasetView> database_views = rendered_views(
      options, "database", spec_yaml(per_class, train_az, false, options.seed), descriptor);
  const std::vector<DatasetView> queries = rendered_views(
      options, "queries", spec_yaml(per_class, query_az, true, options.seed + 1), descriptor);
  recognition::SvmTrainingOptions svm;  // the SVM is not used here: a one-point grid
  svm.log2_c = {1};
  svm.log2_gamma = {-5};
  svm.threads = options.threads;
  const recognition::VfhRecognizer model =
      recognition::VfhRecognizer::train(view_database(database_views), descriptor, svm);
  const recognition::VfhViewDatabase& db = model.database();

  // Self-retrieval: each stored view, described again from its file, is its own nearest view.
  std::size_t self_first = 0, self_exact = 0;
  std::size_t row = 0;
  nlohmann::json self_failures = nlohmann::json::array();
  for (const DatasetView& v : database_views) {
    if (!v.signature) continue;
    const std::vector<recognition::ViewMatch> m = model.nearest(*v.signature, 1);
    if (m.at(0).index != row && self_failures.size() < 20)
      self_failures.push_back({{"view", db.records()[row].sample},
                               {"found", m.at(0).view->sample},
                               {"distance", m.at(0).distance}});
    self_first += m.at(0).index == row;
    // A symmetric instance seen from opposite sides gives the same cloud mirrored, hence a
    // bit-identical VFH: then a twin at distance 0 may come first. Counted apart.
    self_exact += m.at(0).distance == 0.0f;
    ++row;
  }
  // Unseen views: the same instance within the first k matches.
  std::vector<std::size_t> instance_at(kMaxRank + 1), class_at(kMaxRank + 1);
  std::size_t described = 0;
  nlohmann::json class_top3_json = nlohmann::json::object();
  std::map<std::string, std::pair<std::size_t, std::size_t>> class_top3;
  std::map<double, std::pair<std::size_t, std::size_t>> distance_top3;  // hits, queries
  for (const DatasetView& q : queries) {
    auto& [hits, total] = class_top3[q.record.class_name];
    ++total;
    auto& [d_hits, d_total] = distance_top3[q.record.distance];
    ++d_total;
    if (!q.signature) continue;
    ++described;
    const std::vector<recognition::ViewMatch> m = model.nearest(*q.signature, kMaxRank);
    for (std::size_t k = 1; k <= kMaxRank; ++k) {
      bool same_instance = false, same_class = false;
      for (std::size_t j = 0; j < k && j < m.size(); ++j) {
        same_instance = same_instance || m[j].view->instance == q.record.instance;
        same_class = same_class || m[j].view->class_name == q.record.class_name;
      }
      instance_at[k] += same_instance;
      class_at[k] += same_class;
      if (k == 3) {
        hits += same_instance;
        d_hits += same_instance;
      }
    }
  }
  for (const auto& [c, ht] : class_top3)
    class_top3_json[c] = ht.second ? double(ht.first) / double(ht.second) : 0.0;

  const double n_db = static_cast<double>(db.size());
  const double n_q = static_cast<double>(queries.size());
  ExperimentResult r;
  r.metrics["self_retrieval_first"] = db.size() ? double(self_first) / n_db : 0.0;
  r.metrics["self_retrieval_distance0"] = db.size() ? double(self_exact) / n_db : 0.0;
  r.metrics["unseen_same_instance_top3"] = n_q ? double(instance_at[3]) / n_q : 0.0;
  r.metrics["unseen_same_instance_top1"] = n_q ? double(instance_at[1]) / n_q : 0.0;
  r.metrics["unseen_same_class_top1"] = n_q ? double(class_at[1]) / n_q : 0.0;
  r.metrics["per_class_accuracy"] = class_top3_json;  // same instance in the top 3, per class
  for (const auto& [d, ht] : distance_top3) {
    char key[32];
    std::snprintf(key, sizeof key, "%.1f", d);
    r.metrics["unseen_same_instance_top3_by_distance"][key] =
        ht.second ? double(ht.first) / double(ht.second) : 0.0;
  }
  r.metrics["database_views"] = db.size();
  r.metrics["query_views"] = queries.size();
  r.metrics["query_views_undescribed"] = queries.size() - described;
  r.targets = {{"self_retrieval_distance0", 1.0}, {"unseen_same_instance_top3", 0.95}};
  r.met = r.metrics["self_retrieval_distance0"].get<double>() >= 1.0 &&
          r.metrics["unseen_same_instance_top3"].get<double>() >= 0.95;
  nlohmann::json curve = nlohmann::json::array();
  PlotSeries inst{"same instance", {}, {}, "#1f77b4", true, false};
  PlotSeries cls{"same class", {}, {}, "#d62728", true, true};
  for (std::size_t k = 1; k <= kMaxRank; ++k) {
    const double a = n_q ? double(instance_at[k]) / n_q : 0.0,
                 b = n_q ? double(class_at[k]) / n_q : 0.0;
    curve.push_back({{"k", k}, {"same_instance", a}, {"same_class", b}});
    inst.x.push_back(double(k));
    inst.y.push_back(a);
    cls.x.push_back(double(k));
    cls.y.push_back(b);
  }
  r.details = {{"top_k", curve},
               {"self_retrieval_failures", self_failures},
               {"protocol",
                {{"instances",
                  std::to_string(per_class) + " per class (chair, table, bookshelf), seeds 0.."},
                 {"database_azimuths_deg", train_az},
                 {"query_azimuths_deg", query_az},
                 {"distances", {1.0, 2.0, 3.5}},
                 {"database_noise", "none"},
                 {"query_noise", "kinect"},
                 {"descriptor", "object VFH, normals r = max(5 cm, 3 cm per m of distance)"},
                 {"search", "FLANN KDTreeSingleIndex, chi-square, unlimited checks (exact)"},
                 {"specs", {"database.yaml", "queries.yaml"}}}}};
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "VFH + chi-square nearest views on a FLANN kd-tree: %zu noise-free database views "
                "of %d instances per class; %zu query views of the same instances from azimuths "
                "half-way between the database's, with Kinect noise.\n\n"
                "| check | kinsim | target |\n|---|---|---|\n"
                "| training view: itself first (%.1f%%, %zu/%zu) or a bit-identical twin, distance "
                "0 | %zu | all |\n"
                "| unseen view: same instance in the top 3 | %.1f%% | >= 95%% |\n"
                "| unseen view: same instance first | %.1f%% | |\n"
                "| unseen view: same class first | %.1f%% | |\n",
                db.size(), per_class, queries.size(),
                100 * r.metrics["self_retrieval_first"].get<double>(), self_first, db.size(),
                self_exact, 100 * r.metrics["unseen_same_instance_top3"].get<double>(),
                100 * r.metrics["unseen_same_instance_top1"].get<double>(),
                100 * r.metrics["unseen_same_class_top1"].get<double>());
  r.markdown = buf;
  Plot plot;
  plot.title = "retrieval: unseen views with a match among the k nearest";
  plot.x_label = "k";
  plot.y_label = "share of query views";
  plot.series = {inst, cls};
  r.plots.push_back({"top_k.svg", plot.svg()});
  return r;
}

}  // namespace kinsim::cli
