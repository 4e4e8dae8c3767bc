#pragma once
/// The dataset browser's page: one static HTML file (inline CSS and JavaScript, no server, no
/// network) that shows every sample's thumbnails, filters them by class, split and sensor, and
/// shows a sample's manifest entry when it is clicked (the address then ends in #KEY, so a link
/// opens the page with that sample shown).

#include <string>

#include <nlohmann/json.hpp>

namespace kinsim::harness {

/// The page for `data`: {"title": text, "summary": text, "samples": [{"key", "class", "split",
/// "sensor", "pictures": [{"what", "path"}] (paths relative to the page), "record": the
/// manifest line}]}. Every string reaches the page as data, never as markup.
std::string dataset_page_html(const nlohmann::json& data);

}  // namespace kinsim::harness
