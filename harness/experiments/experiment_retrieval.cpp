/// `kinsim experiment retrieval` (Kebüde's check of the VFH + chi-square kd-tree database):
/// every training view, queried, finds itself first; views of the same instances never seen
/// in training (other azimuths, Kinect noise) find that instance among their 3 nearest views.
/// The descriptor (with or without smoothing along the lines of sight) and the retrieval (all
/// views or the query's distance only; re-ranking by the view's metric size and its height
/// profile: share of points and silhouette width per 12.5 cm band) are chosen on
/// validation views: the database's azimuths seen again with Kinect noise, each searched with
/// its own azimuth left out. The queries choose nothing.

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "dataset/dataset_spec.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/rendered_views.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "recognition/global/vfh_recognizer.hpp"
#include "recognition/global/view_retrieval.hpp"

namespace kinsim::harness {

namespace {

const std::vector<std::string> kClasses = {"chair", "table", "bookshelf"};
constexpr std::size_t kMaxRank = 10;

std::string numbers(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return "[" + s.str() + "]";
}

enum class ViewSet { kDatabase, kValidation, kQueries };

/// The same instances (seeds 0..n-1 of each class) seen from `azimuths`: noise-free for the
/// database, with Kinect noise (the spec's seed sets the noise) for validation and queries.
std::string spec_yaml(int per_class, const std::vector<double>& azimuths, ViewSet set,
                      std::uint64_t seed) {
  const bool noisy = set != ViewSet::kDatabase;
  const char* name = set == ViewSet::kDatabase     ? "database"
                     : set == ViewSet::kValidation ? "validation"
                                                   : "query";
  const char* what = set == ViewSet::kDatabase     ? "database, noise-free views"
                     : set == ViewSet::kValidation ? "validation, database azimuths, Kinect noise"
                                                   : "queries, other azimuths, Kinect noise";
  std::ostringstream s;
  s << "# kinsim experiment retrieval: " << name << " views\n"
    << "description: \"retrieval " << what << "\""
    << "\nseed: " << seed << "\nsensors: [kinect-qvga]\n"
    << "views: {azimuths_deg: " << numbers(azimuths)
    << ", distances: [1.0, 2.0, 3.5], sensor_height: 1.0}\nmodels:\n";
  for (const std::string& c : kClasses)
    s << "  - {generator: " << c << ", count: " << per_class
      << ", first_seed: 0, split: " << (set == ViewSet::kDatabase ? "train" : name)
      << ", noise: " << (noisy ? "kinect" : "none") << "}\n";
  return s.str();
}

/// Same instance / same class among the first k matches, k = 1..kMaxRank, and the top 3 by
/// class and by distance.
struct RetrievalCounts {
  std::vector<std::size_t> instance_at = std::vector<std::size_t>(kMaxRank + 1),
                           class_at = std::vector<std::size_t>(kMaxRank + 1);
  std::size_t queries = 0, described = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_class;  // top-3 hits, queries
  std::map<double, std::pair<std::size_t, std::size_t>> by_distance;

  void add(const DatasetView& q, const std::vector<recognition::RetrievedView>& m,
           const recognition::VfhViewDatabase& db) {
    ++queries;
    auto& [hits, total] = by_class[q.record.class_name];
    ++total;
    auto& [d_hits, d_total] = by_distance[q.record.distance];
    ++d_total;
    if (!q.signature) return;
    ++described;
    bool same_instance = false, same_class = false;
    for (std::size_t k = 1; k <= kMaxRank; ++k) {
      if (k <= m.size()) {
        const recognition::ViewRecord& v = db.records()[m[k - 1].index];
        same_instance = same_instance || v.instance == q.record.instance;
        same_class = same_class || v.class_name == q.record.class_name;
      }
      instance_at[k] += same_instance;
      class_at[k] += same_class;
      if (k == 3) {
        hits += same_instance;
        d_hits += same_instance;
      }
    }
  }
  double instance_top(std::size_t k) const {
    return queries ? double(instance_at[k]) / double(queries) : 0.0;
  }
  double class_top(std::size_t k) const {
    return queries ? double(class_at[k]) / double(queries) : 0.0;
  }
  nlohmann::json top3_by_class() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [c, ht] : by_class)
      j[c] = ht.second ? double(ht.first) / double(ht.second) : 0.0;
    return j;
  }
  nlohmann::json top3_by_distance() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [d, ht] : by_distance) {
      char key[32];
      std::snprintf(key, sizeof key, "%.1f", d);
      j[key] = ht.second ? double(ht.first) / double(ht.second) : 0.0;
    }
    return j;
  }
};

/// The retrieval settings compared on the validation views, simplest first (a tie keeps the
/// earlier): chi-square alone, over all views or at the query's distance only; then the first
/// 30, 100 or 200 chi-square neighbours (200: every view at one distance) re-ranked by the size
/// check at a range of weights, with and without the width; last the size check with the
/// height profile's terms.
std::vector<recognition::RetrievalOptions> retrieval_candidates() {
  std::vector<recognition::RetrievalOptions> out;
  for (bool by_distance : {false, true}) out.push_back({by_distance, 0, 0.0f, true});
  for (bool width : {true, false})
    for (bool by_distance : {false, true})
      for (std::size_t rerank : {30, 100, 200})
        for (float w : {64.0f, 128.0f, 256.0f, 512.0f, 1024.0f})
          out.push_back({by_distance, rerank, w, width});
  // Then the first 200 re-ranked by the size and the height profile together: instances of
  // one generator differ in seat height, shelf count, top height, where the profile's point
  // shares and band widths differ across the line of sight, through the depth noise.
  for (float w : {128.0f, 256.0f, 512.0f})
    for (float share : {256.0f, 512.0f, 1024.0f})
      for (float band_width : {0.0f, 32.0f, 64.0f}) {
        recognition::RetrievalOptions o{false, 200, w, true};
        o.profile_share_weight = share;
        o.profile_width_weight = band_width;
        out.push_back(o);
      }
  return out;
}

nlohmann::json options_json(const recognition::RetrievalOptions& o) {
  return {{"nearest_distance_only", o.nearest_distance_only},
          {"rerank", o.rerank},
          {"extent_weight", o.extent_weight},
          {"extent_width", o.extent_width},
          {"profile_share_weight", o.profile_share_weight},
          {"profile_width_weight", o.profile_width_weight}};
}

std::string options_text(const recognition::RetrievalOptions& o) {
  std::ostringstream s;
  s << (o.nearest_distance_only ? "views at the query's distance" : "all views");
  const bool reranked =
      o.rerank && (o.extent_weight > 0 || o.profile_share_weight > 0 || o.profile_width_weight > 0);
  if (!reranked) return s.str() + ", chi-square order";
  s << ", first " << o.rerank << " re-ranked by chi-square";
  if (o.extent_weight > 0)
    s << " + " << o.extent_weight << " x extent mismatch (m; top, height"
      << (o.extent_width ? ", width)" : ")");
  if (o.profile_share_weight > 0)
    s << " + " << o.profile_share_weight << " x height-profile share L1 distance";
  if (o.profile_width_weight > 0)
    s << " + " << o.profile_width_weight << " x height-profile band width mismatch (m)";
  return s.str();
}

/// The descriptors compared on the validation views, `kinsim experiment caran`'s choice first
/// (the normal radius grows with the distance; chosen there on noisy room views of instances
/// seen nowhere here), then the same with the points smoothed along their lines of sight over
/// about 6 QVGA pixels (1/290 rad each; a window twice as wide costs four times the time, too
/// much for the default run).
std::vector<std::pair<std::string, recognition::ObjectVfhOptions>> descriptor_candidates() {
  std::vector<std::pair<std::string, recognition::ObjectVfhOptions>> out;
  recognition::ObjectVfhOptions base;
  base.normal_radius_per_metre = 0.03f;
  out.emplace_back("normals r = max(5 cm, 3 cm per m of distance)", base);
  for (float angle : {0.02f}) {
    recognition::ObjectVfhOptions smoothed = base;
    smoothed.smoothing_half_angle = angle;
    char name[160];
    std::snprintf(name, sizeof name,
                  "points smoothed along their lines of sight (%.2f rad, %.0f x the Kinect's "
                  "noise), then normals r = max(5 cm, 3 cm per m)",
                  angle, smoothed.smoothing_sigmas);
    out.emplace_back(name, smoothed);
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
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
  // Validation: every other database azimuth seen again with Kinect noise (another noise seed
  // than the queries'), each searched with its own azimuth left out of the database. It stands
  // in for the queries (noisy, azimuth unseen; the gap is 15 to 60 degrees, wider than the
  // queries') and chooses the retrieval settings; the queries choose nothing.
  std::vector<double> validation_az;
  for (std::size_t i = 0; i < train_az.size(); i += 2) validation_az.push_back(train_az[i]);
  recognition::SvmTrainingOptions svm;  // the SVM is not used here: a one-point grid
  svm.log2_c = {1};
  svm.log2_gamma = {-5};
  svm.threads = options.threads;

  // Each descriptor candidate describes the database and the validation views; each retrieval
  // setting is then scored on the validation views, and the best pair (first on ties) is kept.
  const std::vector<std::pair<std::string, recognition::ObjectVfhOptions>> descriptors =
      descriptor_candidates();
  const std::vector<recognition::RetrievalOptions> candidates = retrieval_candidates();
  nlohmann::json candidates_json = nlohmann::json::array();
  std::size_t best_d = 0, best_r = 0;
  double best_top3 = -1;
  std::optional<recognition::VfhRecognizer> model;
  std::vector<DatasetView> database_views, validation;
  for (std::size_t d = 0; d < descriptors.size(); ++d) {
    std::vector<DatasetView> db_views = rendered_views(
        options, "database", spec_yaml(per_class, train_az, ViewSet::kDatabase, options.seed),
        descriptors[d].second);
    std::vector<DatasetView> val_views =
        rendered_views(options, "validation",
                       spec_yaml(per_class, validation_az, ViewSet::kValidation, options.seed + 2),
                       descriptors[d].second);
    recognition::VfhRecognizer m =
        recognition::VfhRecognizer::train(view_database(db_views), descriptors[d].second, svm);
    const recognition::VfhViewDatabase& db = m.database();
    // Each validation view searches the database without the views at its own azimuth.
    std::map<double, recognition::ViewRetrieval> held_out;
    for (double a : validation_az) {
      std::vector<bool> keep(db.size());
      for (std::size_t i = 0; i < db.size(); ++i) keep[i] = db.records()[i].azimuth_deg != a;
      held_out.emplace(a, recognition::ViewRetrieval(db, keep));
    }
    bool improved = false;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      RetrievalCounts counts;
      for (const DatasetView& v : val_views) {
        std::vector<recognition::RetrievedView> found;
        if (v.signature)
          found = held_out.at(v.record.azimuth_deg)
                      .nearest(*v.signature, v.range, v.extent, v.profile, kMaxRank, candidates[c]);
        counts.add(v, found, db);
      }
      const double top3 = counts.instance_top(3);
      candidates_json.push_back({{"descriptor", descriptors[d].first},
                                 {"retrieval", options_json(candidates[c])},
                                 {"validation_same_instance_top3", top3},
                                 {"validation_same_instance_top1", counts.instance_top(1)}});
      if (top3 > best_top3) {
        best_top3 = top3;
        best_d = d;
        best_r = c;
        improved = true;
      }
    }
    if (improved) {
      model.emplace(std::move(m));
      database_views = std::move(db_views);
      validation = std::move(val_views);
    }
  }
  const recognition::ObjectVfhOptions& descriptor = descriptors[best_d].second;
  const recognition::RetrievalOptions chosen = candidates[best_r];
  const recognition::VfhViewDatabase& db = model->database();
  const std::size_t dims = db.features().dims;
  const std::vector<DatasetView> queries = rendered_views(
      options, "queries", spec_yaml(per_class, query_az, ViewSet::kQueries, options.seed + 1),
      descriptor);
  const recognition::ViewRetrieval retrieval(db);

  // Where the misses come from, on the validation views (no query is looked at), with the
  // chosen descriptor: a noisy view against its own noise-free twin (same instance, azimuth,
  // distance), against the same instance's other azimuths, and against the nearest view of
  // another instance (same distance). Twin nearer than every other instance: the noise alone
  // keeps the instance; other azimuth nearer: the azimuth gap does too.
  std::size_t twin_wins = 0, neighbour_wins = 0, compared = 0;
  std::vector<double> twin_ratio, neighbour_ratio;
  for (const DatasetView& v : validation) {
    if (!v.signature) continue;
    float twin = -1, neighbour = -1, other = -1;
    for (std::size_t i = 0; i < db.size(); ++i) {
      const recognition::ViewRecord& r = db.records()[i];
      if (r.distance != v.record.distance) continue;
      const float d =
          recognition::chi_square_distance(v.signature->data(), db.features().row(i), dims);
      float& slot = r.instance != v.record.instance         ? other
                    : r.azimuth_deg == v.record.azimuth_deg ? twin
                                                            : neighbour;
      if (slot < 0 || d < slot) slot = d;
    }
    if (twin < 0 || neighbour < 0 || other <= 0) continue;
    ++compared;
    twin_wins += twin < other;
    neighbour_wins += neighbour < other;
    twin_ratio.push_back(twin / other);
    neighbour_ratio.push_back(neighbour / other);
  }

  // Self-retrieval: each stored view, described again from its file, is its own nearest view.
  std::size_t self_first = 0, self_exact = 0;
  std::size_t row = 0;
  nlohmann::json self_failures = nlohmann::json::array();
  for (const DatasetView& v : database_views) {
    if (!v.signature) continue;
    const std::vector<recognition::RetrievedView> m =
        retrieval.nearest(*v.signature, v.range, v.extent, v.profile, 1, chosen);
    if (m.at(0).index != row && self_failures.size() < 20)
      self_failures.push_back({{"view", db.records()[row].sample},
                               {"found", db.records()[m.at(0).index].sample},
                               {"distance", m.at(0).chi_square}});
    self_first += m.at(0).index == row;
    // A symmetric instance seen from opposite sides gives the same cloud mirrored, hence a
    // bit-identical VFH: then a twin at distance 0 may come first. Counted apart.
    self_exact += m.at(0).chi_square == 0.0f;
    ++row;
  }
  // Unseen views: the same instance within the first k matches, with the chosen settings; and
  // with chi-square alone over every view, as before the settings were chosen.
  RetrievalCounts counts, plain;
  for (const DatasetView& q : queries) {
    std::vector<recognition::RetrievedView> m, p;
    if (q.signature) {
      m = retrieval.nearest(*q.signature, q.range, q.extent, q.profile, kMaxRank, chosen);
      p = retrieval.nearest(*q.signature, q.range, q.extent, kMaxRank, {});
    }
    counts.add(q, m, db);
    plain.add(q, p, db);
  }

  const double n_db = static_cast<double>(db.size());
  ExperimentResult r;
  r.metrics["self_retrieval_first"] = db.size() ? double(self_first) / n_db : 0.0;
  r.metrics["self_retrieval_distance0"] = db.size() ? double(self_exact) / n_db : 0.0;
  r.metrics["unseen_same_instance_top3"] = counts.instance_top(3);
  r.metrics["unseen_same_instance_top1"] = counts.instance_top(1);
  r.metrics["unseen_same_class_top1"] = counts.class_top(1);
  r.metrics["per_class_accuracy"] = counts.top3_by_class();  // same instance in the top 3
  r.metrics["unseen_same_instance_top3_by_distance"] = counts.top3_by_distance();
  r.metrics["validation_same_instance_top3"] = best_top3;
  r.metrics["database_views"] = db.size();
  r.metrics["validation_views"] = validation.size();
  r.metrics["query_views"] = queries.size();
  r.metrics["query_views_undescribed"] = queries.size() - counts.described;
  r.targets = {{"self_retrieval_distance0", 1.0}, {"unseen_same_instance_top3", 0.95}};
  r.met = r.metrics["self_retrieval_distance0"].get<double>() >= 1.0 &&
          r.metrics["unseen_same_instance_top3"].get<double>() >= 0.95;
  nlohmann::json curve = nlohmann::json::array();
  PlotSeries inst{"same instance", {}, {}, "#1f77b4", true, false};
  PlotSeries cls{"same class", {}, {}, "#d62728", true, true};
  for (std::size_t k = 1; k <= kMaxRank; ++k) {
    const double a = counts.instance_top(k), b = counts.class_top(k);
    curve.push_back({{"k", k}, {"same_instance", a}, {"same_class", b}});
    inst.x.push_back(double(k));
    inst.y.push_back(a);
    cls.x.push_back(double(k));
    cls.y.push_back(b);
  }
  const double n_cmp = compared ? double(compared) : 1.0;
  const nlohmann::json diagnosis = {
      {"validation_views_compared", compared},
      {"noisy_view_nearer_its_clean_twin_than_any_other_instance", double(twin_wins) / n_cmp},
      {"noisy_view_nearer_its_instance_at_another_azimuth_than_any_other_instance",
       double(neighbour_wins) / n_cmp},
      {"median_chi_square_twin_over_other_instance", median(twin_ratio)},
      {"median_chi_square_other_azimuth_over_other_instance", median(neighbour_ratio)}};
  r.details = {
      {"top_k", curve},
      {"self_retrieval_failures", self_failures},
      {"descriptor_chosen", descriptors[best_d].first},
      {"retrieval_chosen", options_json(chosen)},
      {"retrieval_candidates", candidates_json},
      {"diagnosis", diagnosis},
      {"chi_square_alone",
       {{"unseen_same_instance_top3", plain.instance_top(3)},
        {"unseen_same_instance_top1", plain.instance_top(1)},
        {"unseen_same_class_top1", plain.class_top(1)},
        {"unseen_same_instance_top3_by_distance", plain.top3_by_distance()}}},
      {"protocol",
       {{"instances",
         std::to_string(per_class) + " per class (chair, table, bookshelf), seeds 0.."},
        {"database_azimuths_deg", train_az},
        {"validation_azimuths_deg", validation_az},
        {"query_azimuths_deg", query_az},
        {"distances", {1.0, 2.0, 3.5}},
        {"database_noise", "none"},
        {"validation_noise", "kinect, spec seed + 2; each view's azimuth left out of the database"},
        {"query_noise", "kinect, spec seed + 1"},
        {"descriptor", descriptors[best_d].first},
        {"search", "FLANN KDTreeSingleIndex, chi-square, unlimited checks (exact)"},
        {"retrieval", options_text(chosen)},
        {"specs", {"database.yaml", "validation.yaml", "queries.yaml"}}}}};
  char buf[4096];
  std::snprintf(
      buf, sizeof buf,
      "VFH + chi-square nearest views on a FLANN kd-tree: %zu noise-free database views of %d "
      "instances per class; %zu query views of the same instances from azimuths half-way "
      "between the database's, with Kinect noise. Retrieval chosen on %zu validation views "
      "(database azimuths, other noise seeds, own azimuth left out; same instance in the top 3: "
      "%.1f%%): %s; descriptor: %s.\n\n"
      "| check | kinsim | chi-square alone (same descriptor) | target |\n|---|---|---|---|\n"
      "| training view: itself first (%.1f%%, %zu/%zu) or a bit-identical twin, distance "
      "0 | %zu | | all |\n"
      "| unseen view: same instance in the top 3 | %.1f%% | %.1f%% | >= 95%% |\n"
      "| unseen view: same instance first | %.1f%% | %.1f%% | |\n"
      "| unseen view: same class first | %.1f%% | %.1f%% | |\n\n"
      "Validation views (%zu compared): nearer their own noise-free twin than any other "
      "instance's view %.1f%%, nearer their instance at another azimuth %.1f%%.\n",
      db.size(), per_class, queries.size(), validation.size(), 100 * best_top3,
      options_text(chosen).c_str(), descriptors[best_d].first.c_str(),
      100 * r.metrics["self_retrieval_first"].get<double>(), self_first, db.size(), self_exact,
      100 * counts.instance_top(3), 100 * plain.instance_top(3), 100 * counts.instance_top(1),
      100 * plain.instance_top(1), 100 * counts.class_top(1), 100 * plain.class_top(1), compared,
      100 * double(twin_wins) / n_cmp, 100 * double(neighbour_wins) / n_cmp);
  r.markdown = buf;
  Plot plot;
  plot.title = "retrieval: unseen views with a match among the k nearest";
  plot.x_label = "k";
  plot.y_label = "share of query views";
  plot.series = {inst, cls};
  r.plots.push_back({"top_k.svg", plot.svg()});
  return r;
}

}  // namespace kinsim::harness
