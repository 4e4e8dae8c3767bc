/// `kinsim experiment retrieval` (Kebüde's check of the VFH + chi-square kd-tree database):
/// every training view, queried, finds itself first; views of the same instances never seen
/// in training (other azimuths, Kinect noise) find that instance among their 3 nearest views.
/// The descriptor (with or without smoothing along the lines of sight) and the retrieval (all
/// views or the query's distance only; re-ranking by the view's metric size and its height
/// profile: share of points and silhouette width per 12.5 cm band) are chosen on
/// validation views: the database's azimuths seen again with Kinect noise, each searched with
/// its own azimuth left out. The queries choose nothing.

#include <map>
#include <optional>
#include <sstream>

#include "common/numbers.hpp"
#include "dataset/dataset_spec.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/rendered_views.hpp"
#include "harness/experiments/retrieval/retrieval_counts.hpp"
#include "harness/experiments/retrieval/retrieval_report.hpp"
#include "harness/experiments/retrieval/retrieval_settings.hpp"
#include "recognition/global/vfh_recognizer.hpp"

namespace kinsim::harness {

namespace {

const std::vector<std::string> kClasses = {"chair", "table", "bookshelf"};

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
    << "views: {azimuths_deg: " << number_list(azimuths)
    << ", distances: [1.0, 2.0, 3.5], sensor_height: 1.0}\nmodels:\n";
  for (const std::string& c : kClasses)
    s << "  - {generator: " << c << ", count: " << per_class
      << ", first_seed: 0, split: " << (set == ViewSet::kDatabase ? "train" : name)
      << ", noise: " << (noisy ? "kinect" : "none") << "}\n";
  return s.str();
}

/// The database: the full protocol's 16 azimuths (Caran's; 15 or 30 degrees apart). The
/// queries: the azimuths exactly half-way between two neighbouring database azimuths (7.5 or
/// 15 degrees from the nearest database view), with Kinect noise. Validation: every other
/// database azimuth seen again with Kinect noise (another noise seed than the queries'), each
/// searched with its own azimuth left out of the database. It stands in for the queries (noisy,
/// azimuth unseen; the gap is 15 to 60 degrees, wider than the queries') and chooses the
/// retrieval settings; the queries choose nothing.
RetrievalProtocol retrieval_protocol(const ExperimentOptions& options) {
  RetrievalProtocol p;
  p.per_class = options.full ? 20 : 4;
  p.database_az = caran_azimuths_deg();
  const std::vector<double>& train_az = p.database_az;
  for (std::size_t i = 0; i < train_az.size(); ++i) {
    const double next = i + 1 < train_az.size() ? train_az[i + 1] : train_az[0] + 360.0;
    p.query_az.push_back(0.5 * (train_az[i] + next));
  }
  for (std::size_t i = 0; i < train_az.size(); i += 2) p.validation_az.push_back(train_az[i]);
  return p;
}

/// The database's recognizer (the SVM is not used here: a one-point grid).
recognition::VfhRecognizer database_model(const ExperimentOptions& options,
                                          const std::vector<DatasetView>& views,
                                          const recognition::ObjectVfhOptions& descriptor) {
  recognition::SvmTrainingOptions svm;
  svm.log2_c = {1};
  svm.log2_gamma = {-5};
  svm.threads = options.threads;
  return recognition::VfhRecognizer::train(view_database(views), descriptor, svm);
}

/// Per validation azimuth, the database without the views at that azimuth.
std::map<double, recognition::ViewRetrieval> held_out_retrievals(
    const recognition::VfhViewDatabase& db, const std::vector<double>& validation_az) {
  std::map<double, recognition::ViewRetrieval> held_out;
  for (double a : validation_az) {
    std::vector<bool> keep(db.size());
    for (std::size_t i = 0; i < db.size(); ++i) keep[i] = db.records()[i].azimuth_deg != a;
    held_out.emplace(a, recognition::ViewRetrieval(db, keep));
  }
  return held_out;
}

/// The validation views searched with `settings`, each without its own azimuth.
RetrievalCounts score_validation(const std::vector<DatasetView>& validation,
                                 const std::map<double, recognition::ViewRetrieval>& held_out,
                                 const recognition::RetrievalOptions& settings,
                                 const recognition::VfhViewDatabase& db) {
  RetrievalCounts counts;
  for (const DatasetView& v : validation) {
    std::vector<recognition::RetrievedView> found;
    if (v.signature)
      found = held_out.at(v.record.azimuth_deg)
                  .nearest(*v.signature, v.range, v.extent, v.profile, kMaxRank, settings);
    counts.add(v, found, db);
  }
  return counts;
}

/// The descriptor and retrieval settings chosen, with the views and the model they kept.
struct RetrievalChoice {
  std::size_t descriptor = 0, retrieval = 0;
  double validation_top3 = -1;
  nlohmann::json candidates = nlohmann::json::array();
  std::optional<recognition::VfhRecognizer> model;
  std::vector<DatasetView> database_views, validation;
};

/// Each descriptor candidate describes the database and the validation views; each retrieval
/// setting is then scored on the validation views, and the best pair (first on ties) is kept.
RetrievalChoice choose_settings(const ExperimentOptions& options, const RetrievalProtocol& p,
                                const std::vector<NamedDescriptor>& descriptors,
                                const std::vector<recognition::RetrievalOptions>& candidates) {
  RetrievalChoice choice;
  for (std::size_t d = 0; d < descriptors.size(); ++d) {
    std::vector<DatasetView> db_views =
        rendered_views(options, "database",
                       spec_yaml(p.per_class, p.database_az, ViewSet::kDatabase, options.seed),
                       descriptors[d].second);
    std::vector<DatasetView> val_views = rendered_views(
        options, "validation",
        spec_yaml(p.per_class, p.validation_az, ViewSet::kValidation, options.seed + 2),
        descriptors[d].second);
    recognition::VfhRecognizer m = database_model(options, db_views, descriptors[d].second);
    const recognition::VfhViewDatabase& db = m.database();
    const std::map<double, recognition::ViewRetrieval> held_out =
        held_out_retrievals(db, p.validation_az);
    bool improved = false;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const RetrievalCounts counts = score_validation(val_views, held_out, candidates[c], db);
      const double top3 = counts.instance_top(3);
      choice.candidates.push_back({{"descriptor", descriptors[d].first},
                                   {"retrieval", options_json(candidates[c])},
                                   {"validation_same_instance_top3", top3},
                                   {"validation_same_instance_top1", counts.instance_top(1)}});
      if (top3 > choice.validation_top3) {
        choice.validation_top3 = top3;
        choice.descriptor = d;
        choice.retrieval = c;
        improved = true;
      }
    }
    if (improved) {
      choice.model.emplace(std::move(m));
      choice.database_views = std::move(db_views);
      choice.validation = std::move(val_views);
    }
  }
  return choice;
}

/// Twin nearer than every other instance: the noise alone keeps the instance; other azimuth
/// nearer: the azimuth gap does too. Looks at the validation views only, never a query.
MissDiagnosis diagnose_misses(const std::vector<DatasetView>& validation,
                              const recognition::VfhViewDatabase& db) {
  const std::size_t dims = db.features().dims;
  MissDiagnosis out;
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
    ++out.compared;
    out.twin_wins += twin < other;
    out.neighbour_wins += neighbour < other;
    out.twin_ratio.push_back(twin / other);
    out.neighbour_ratio.push_back(neighbour / other);
  }
  return out;
}

/// Each stored view, described again from its file, is its own nearest view.
SelfRetrieval self_retrieval(const std::vector<DatasetView>& database_views,
                             const recognition::ViewRetrieval& retrieval,
                             const recognition::RetrievalOptions& chosen,
                             const recognition::VfhViewDatabase& db) {
  SelfRetrieval out;
  std::size_t row = 0;
  for (const DatasetView& v : database_views) {
    if (!v.signature) continue;
    const std::vector<recognition::RetrievedView> m =
        retrieval.nearest(*v.signature, v.range, v.extent, v.profile, 1, chosen);
    if (m.at(0).index != row && out.failures.size() < 20)
      out.failures.push_back({{"view", db.records()[row].sample},
                              {"found", db.records()[m.at(0).index].sample},
                              {"distance", m.at(0).chi_square}});
    out.first += m.at(0).index == row;
    // A symmetric instance seen from opposite sides gives the same cloud mirrored, hence a
    // bit-identical VFH: then a twin at distance 0 may come first. Counted apart.
    out.exact += m.at(0).chi_square == 0.0f;
    ++row;
  }
  return out;
}

/// Unseen views: the same instance within the first k matches, with the chosen settings
/// (`counts`) and with chi-square alone over every view, as before the settings were chosen
/// (`plain`).
void score_queries(const std::vector<DatasetView>& queries,
                   const recognition::ViewRetrieval& retrieval,
                   const recognition::RetrievalOptions& chosen,
                   const recognition::VfhViewDatabase& db, RetrievalCounts& counts,
                   RetrievalCounts& plain) {
  for (const DatasetView& q : queries) {
    std::vector<recognition::RetrievedView> m, p;
    if (q.signature) {
      m = retrieval.nearest(*q.signature, q.range, q.extent, q.profile, kMaxRank, chosen);
      p = retrieval.nearest(*q.signature, q.range, q.extent, kMaxRank, {});
    }
    counts.add(q, m, db);
    plain.add(q, p, db);
  }
}

}  // namespace

ExperimentResult run_retrieval_experiment(const ExperimentOptions& options) {
  RetrievalOutcome o;
  o.protocol = retrieval_protocol(options);
  const std::vector<NamedDescriptor> descriptors = descriptor_candidates();
  const std::vector<recognition::RetrievalOptions> candidates = retrieval_candidates();
  RetrievalChoice choice = choose_settings(options, o.protocol, descriptors, candidates);
  o.descriptor = descriptors[choice.descriptor].first;
  o.chosen = candidates[choice.retrieval];
  o.validation_top3 = choice.validation_top3;
  o.candidates = std::move(choice.candidates);

  const recognition::VfhViewDatabase& db = choice.model->database();
  const std::vector<DatasetView> queries = rendered_views(
      options, "queries",
      spec_yaml(o.protocol.per_class, o.protocol.query_az, ViewSet::kQueries, options.seed + 1),
      descriptors[choice.descriptor].second);
  const recognition::ViewRetrieval retrieval(db);
  o.diagnosis = diagnose_misses(choice.validation, db);
  o.self = self_retrieval(choice.database_views, retrieval, o.chosen, db);
  score_queries(queries, retrieval, o.chosen, db, o.counts, o.plain);
  o.database_views = db.size();
  o.validation_views = choice.validation.size();
  o.query_views = queries.size();
  return retrieval_result(o);
}

}  // namespace kinsim::harness
