#include "recognition/temporal/temporal_validation.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace kinsim::recognition {

std::vector<TrackedDecision> TemporalValidator::update(
    const std::vector<Observation>& observations) {
  // Every (observation, track) pair within the gate, nearest first; ties by index, so the
  // assignment never depends on anything but the input.
  std::vector<std::tuple<float, std::size_t, std::size_t>> pairs;
  for (std::size_t o = 0; o < observations.size(); ++o)
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      const float d = (observations[o].centroid - tracks_[t].centroid).norm();
      if (d <= options_.gate) pairs.emplace_back(d, o, t);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> track_of(observations.size(), -1);
  std::vector<char> taken(tracks_.size(), 0);
  for (const auto& [d, o, t] : pairs)
    if (track_of[o] < 0 && !taken[t]) track_of[o] = int(t), taken[t] = 1;

  const std::size_t window = std::size_t(std::max(1, options_.window));
  const auto push = [window](Track& track, const std::string& label) {
    track.labels.push_back(label);
    while (track.labels.size() > window) track.labels.pop_front();
  };
  for (std::size_t t = 0; t < tracks_.size(); ++t)
    if (!taken[t]) {
      push(tracks_[t], "");
      ++tracks_[t].misses;
    }
  for (std::size_t o = 0; o < observations.size(); ++o)
    if (track_of[o] < 0) {
      Track track;
      track.id = next_id_++;
      tracks_.push_back(track);
      track_of[o] = int(tracks_.size() - 1);
    }

  std::vector<TrackedDecision> decisions(observations.size());
  for (std::size_t o = 0; o < observations.size(); ++o) {
    Track& track = tracks_[std::size_t(track_of[o])];
    track.centroid = observations[o].centroid;
    track.misses = 0;
    push(track, observations[o].label);
    std::map<std::string, int> votes;
    for (const std::string& l : track.labels)
      if (!l.empty() && l != "unknown") ++votes[l];
    TrackedDecision& decision = decisions[o];
    decision.track = track.id;
    decision.label = "unknown";
    for (const auto& [label, n] : votes)
      if (n >= options_.agree) decision.label = label, decision.accepted = true;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return t.misses >= int(window); }),
                tracks_.end());
  return decisions;
}

}  // namespace kinsim::recognition
