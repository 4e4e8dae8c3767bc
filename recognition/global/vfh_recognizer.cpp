#include "recognition/global/vfh_recognizer.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/json_count.hpp"

namespace kinsim::recognition {

using nlohmann::json;

namespace {

constexpr const char* kMagic = "kinsim-vfh-model 1";

const char* mode_name(core::VfhMode mode) {
  return mode == core::VfhMode::kCorrected ? "corrected" : "pcl-compatible";
}

}  // namespace

VfhRecognizer::VfhRecognizer(VfhViewDatabase database, const ObjectVfhOptions& descriptor,
                             SvmClassifier svm)
    : database_(std::move(database)),
      descriptor_(descriptor),
      svm_(std::move(svm)),
      index_(database_.features()) {}

VfhRecognizer VfhRecognizer::train(VfhViewDatabase database, const ObjectVfhOptions& descriptor,
                                   const SvmTrainingOptions& svm) {
  if (database.classes().size() < 2)
    throw std::invalid_argument("training needs views of two classes or more, got " +
                                std::to_string(database.classes().size()));
  SvmClassifier classifier = SvmClassifier::train(database.features(), database.labels(), svm);
  return VfhRecognizer(std::move(database), descriptor, std::move(classifier));
}

ClassPrediction VfhRecognizer::classify(const core::VfhSignature& signature) const {
  const SvmPrediction p = svm_.predict(signature.data());
  ClassPrediction out;
  out.class_name = database_.classes().at(static_cast<std::size_t>(p.label));
  out.confidence = p.confidence;
  if (const std::optional<Novelty> n = novelty(signature)) {
    out.novelty = n->score;
    out.unknown = n->unknown;
  }
  return out;
}

std::optional<Novelty> VfhRecognizer::novelty(const core::VfhSignature& signature) const {
  if (!gate_) return std::nullopt;
  return gate_->judge(index_.nearest(signature.data(), 1).front().distance);
}

void VfhRecognizer::measure_novelty_gate(double quantile) {
  gate_ = NoveltyGate::measure(database_, index_, quantile);
}

std::vector<ViewMatch> VfhRecognizer::nearest(const core::VfhSignature& signature,
                                              std::size_t k) const {
  std::vector<ViewMatch> out;
  for (const Neighbour& n : index_.nearest(signature.data(), k))
    out.push_back({&database_.records()[n.index], n.index, n.distance});
  return out;
}

std::string VfhRecognizer::serialize() const {
  const std::string svm = svm_.serialize();
  const std::string records = database_.records_jsonl();
  const std::string features = database_.features_bytes();
  const std::string payload = svm + records + features;
  const SvmParameters p = svm_.parameters();
  json header = {
      {"descriptor",
       {{"name", "vfh"},
        {"mode", mode_name(descriptor_.mode)},
        {"voxel", descriptor_.voxel},
        {"normal_radius", descriptor_.normal_radius},
        {"voxel_per_metre", descriptor_.voxel_per_metre},
        {"normal_radius_per_metre", descriptor_.normal_radius_per_metre},
        {"viewpoint",
         {descriptor_.viewpoint.x(), descriptor_.viewpoint.y(), descriptor_.viewpoint.z()}}}},
      {"classes", database_.classes()},
      {"views", database_.size()},
      {"svm",
       {{"c", p.c}, {"gamma", p.gamma}, {"cv_accuracy", svm_.cross_validation().best_accuracy}}},
      {"sections", {{"svm", svm.size()}, {"views", records.size()}, {"features", features.size()}}},
      {"fnv1a", std::to_string(payload_checksum(payload))}};
  if (gate_)
    header["novelty"] = {
        {"quantile", gate_->quantile}, {"limit", gate_->limit}, {"held_out", gate_->held_out}};
  // Written only when on, so models without smoothing keep their bytes.
  if (descriptor_.smoothing_half_angle > 0) {
    header["descriptor"]["smoothing_half_angle"] = descriptor_.smoothing_half_angle;
    header["descriptor"]["smoothing_sigmas"] = descriptor_.smoothing_sigmas;
  }
  return std::string(kMagic) + "\n" + header.dump() + "\n" + payload;
}

std::uint64_t VfhRecognizer::payload_checksum(const std::string& payload) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : payload) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

VfhRecognizer VfhRecognizer::deserialize(const std::string& bytes) {
  const std::size_t magic_end = bytes.find('\n');
  if (magic_end == std::string::npos || bytes.compare(0, magic_end, kMagic) != 0)
    throw std::runtime_error("not a kinsim VFH model (its first line is not '" +
                             std::string(kMagic) + "')");
  const std::size_t header_end = bytes.find('\n', magic_end + 1);
  if (header_end == std::string::npos) throw std::runtime_error("model header cut short");
  json header;
  std::size_t svm_size = 0, views_size = 0, features_size = 0;
  ObjectVfhOptions descriptor;
  std::string checksum;
  std::optional<NoveltyGate> gate;
  try {
    header = json::parse(bytes.substr(magic_end + 1, header_end - magic_end - 1));
    const json& s = header.at("sections");
    svm_size = json_count(s.at("svm"), "sections.svm");
    views_size = json_count(s.at("views"), "sections.views");
    features_size = json_count(s.at("features"), "sections.features");
    const json& d = header.at("descriptor");
    const auto mode = core::parse_vfh_mode(d.at("mode").get<std::string>());
    if (!mode) throw std::runtime_error("unknown VFH mode in the model header");
    descriptor.mode = *mode;
    descriptor.voxel = d.at("voxel").get<float>();
    descriptor.normal_radius = d.at("normal_radius").get<float>();
    descriptor.voxel_per_metre = d.value("voxel_per_metre", 0.0f);
    descriptor.normal_radius_per_metre = d.value("normal_radius_per_metre", 0.0f);
    descriptor.smoothing_half_angle = d.value("smoothing_half_angle", 0.0f);
    descriptor.smoothing_sigmas = d.value("smoothing_sigmas", descriptor.smoothing_sigmas);
    const auto vp = d.at("viewpoint").get<std::array<float, 3>>();
    descriptor.viewpoint = Eigen::Vector3f(vp[0], vp[1], vp[2]);
    checksum = header.at("fnv1a").get<std::string>();
    if (header.contains("novelty")) {
      const json& n = header.at("novelty");
      gate = NoveltyGate{n.at("quantile").get<double>(), n.at("limit").get<float>(),
                         json_count(n.at("held_out"), "novelty.held_out")};
      if (!(gate->limit > 0 && std::isfinite(gate->limit)) ||
          !(gate->quantile > 0 && gate->quantile <= 1))
        throw std::runtime_error("model header: novelty limit or quantile out of range");
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("model header: ") + e.what());
  }
  const std::string payload = bytes.substr(header_end + 1);
  // Compared one by one: sizes read from a file may add up past 2^64 and wrap.
  if (svm_size > payload.size() || views_size > payload.size() - svm_size ||
      payload.size() - svm_size - views_size != features_size)
    throw std::runtime_error("model truncated or padded: " + std::to_string(payload.size()) +
                             " bytes after the header, the sections add up to " +
                             std::to_string(svm_size + views_size + features_size));
  if (std::to_string(payload_checksum(payload)) != checksum)
    throw std::runtime_error("model corrupted: its checksum does not match");
  SvmClassifier svm = SvmClassifier::deserialize(payload.substr(0, svm_size));
  VfhViewDatabase db = VfhViewDatabase::from_parts(payload.substr(svm_size, views_size),
                                                   payload.substr(svm_size + views_size));
  if (svm.dims() != core::VfhSignature().size())
    throw std::runtime_error("model: the SVM takes " + std::to_string(svm.dims()) +
                             " features, a VFH has " + std::to_string(core::VfhSignature().size()));
  for (int label : svm.labels()) {
    if (label < 0 || static_cast<std::size_t>(label) >= db.classes().size())
      throw std::runtime_error("model: SVM label " + std::to_string(label) + " names no class");
  }
  if (svm.labels().size() != db.classes().size())
    throw std::runtime_error("model: the SVM knows " + std::to_string(svm.labels().size()) +
                             " classes, the views " + std::to_string(db.classes().size()));
  try {
    VfhRecognizer model(std::move(db), descriptor, std::move(svm));
    model.gate_ = gate;
    return model;
  } catch (const std::invalid_argument& e) {  // no views, or a negative or NaN feature
    throw std::runtime_error(std::string("model: ") + e.what());
  }
}

}  // namespace kinsim::recognition
