#pragma once
/// What `kinsim experiment retrieval` chooses between on its validation views: the descriptors
/// and the retrieval settings, each with its JSON and its sentence for the report.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "recognition/global/object_vfh.hpp"
#include "recognition/global/view_retrieval.hpp"

namespace kinsim::harness {

/// The retrieval settings compared on the validation views, simplest first (a tie keeps the
/// earlier): chi-square alone, over all views or at the query's distance only; then the first
/// 30, 100 or 200 chi-square neighbours (200: every view at one distance) re-ranked by the size
/// check at a range of weights, with and without the width; last the size check with the
/// height profile's terms.
std::vector<recognition::RetrievalOptions> retrieval_candidates();

nlohmann::json options_json(const recognition::RetrievalOptions& o);
/// The settings in words: "all views, first 200 re-ranked by chi-square + ...".
std::string options_text(const recognition::RetrievalOptions& o);

/// A descriptor the experiment may choose: its name in the report and its settings.
using NamedDescriptor = std::pair<std::string, recognition::ObjectVfhOptions>;

/// The descriptors compared on the validation views, `kinsim experiment caran`'s choice first
/// (the normal radius grows with the distance; chosen there on noisy room views of instances
/// seen nowhere here), then the same with the points smoothed along their lines of sight over
/// about 6 QVGA pixels (1/290 rad each; a window twice as wide costs four times the time, too
/// much for the default run).
std::vector<NamedDescriptor> descriptor_candidates();

}  // namespace kinsim::harness
