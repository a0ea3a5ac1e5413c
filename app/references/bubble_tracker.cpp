#include "app/references/bubble_tracker.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "app/references/reference_phase.hpp"

namespace fipsph {

BubbleTracker::BubbleTracker(const Scene& scene, const StateView& state) {
  if (scene.fluids.size() < 2)
    throw std::invalid_argument("reference.type = bubbles: needs a scene with two or more fluids");
  const Particles& P = state.particles;
  heavy_ = densestPhase(state);
  link2_ = 1.5 * scene.d * 1.5 * scene.d;
  if (state.distributed()) {
    initialGroupsOverRanks(state);
    return;
  }
  (void)clusters(state);
  // the initial groups, ordered by the height of their centroid (bubble 1 is the lowest)
  std::vector<double> cy(static_cast<std::size_t>(P.size()), 0.0);
  for (Index i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::Fluid && P.phase[i] != heavy_) cy[find(i)] += P.y[i];
  std::vector<Index> roots;
  for (Index i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::Fluid && P.phase[i] != heavy_ && find(i) == i) roots.push_back(i);
  std::sort(roots.begin(), roots.end(), [&](Index a, Index b) { return cy[a] / sizes_[a] < cy[b] / sizes_[b]; });
  bubbles_ = static_cast<int>(std::min<std::size_t>(roots.size(), kMaxBubbles));
  if (roots.size() > kMaxBubbles)
    throw std::invalid_argument(fmt::format(
        "reference.type = bubbles: the light fluid forms {} separate groups at t = 0; at most {} "
        "bubbles are tracked", roots.size(), kMaxBubbles));
  GlobalId maxGid = 0;
  for (Index i = 0; i < P.size(); ++i) maxGid = std::max(maxGid, P.gid[i]);
  groupOfGid_.assign(static_cast<std::size_t>(maxGid) + 1, -1);
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid || P.phase[i] == heavy_) continue;
    const Index r = find(i);
    const auto it = std::find(roots.begin(), roots.end(), r);
    groupOfGid_[P.gid[i]] = static_cast<std::int8_t>(it - roots.begin());
  }
  for (int b = 0; b < bubbles_; ++b) y0_[b] = cy[roots[b]] / sizes_[roots[b]];
}

std::uint8_t BubbleTracker::bubbleBit(GlobalId gid) const {
  const auto g = static_cast<std::size_t>(gid);
  if (g >= groupOfGid_.size() || groupOfGid_[g] < 0) return 0;  // not light at t = 0 (or before the groups exist)
  return static_cast<std::uint8_t>(1u << groupOfGid_[g]);
}

Index BubbleTracker::find(Index a) {
  while (parent_[a] != a) {
    parent_[a] = parent_[parent_[a]];
    a = parent_[a];
  }
  return a;
}

int BubbleTracker::clusters(const StateView& state) {
  const Particles& P = state.particles;
  const SupportList& pairs = state.pairs;
  parent_.resize(static_cast<std::size_t>(P.size()));
  std::iota(parent_.begin(), parent_.end(), Index{0});
  const auto light = [&](Index i) { return P.kind[i] == Kind::Fluid && P.phase[i] != heavy_; };
  if (pairs.offsets.size() == static_cast<std::size_t>(P.size()) + 1)
    for (Index i = 0; i < P.size(); ++i) {
      if (!light(i)) continue;
      for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
        const Index j = pairs.j[k];
        if (!light(j) || pairs.dx[k] * pairs.dx[k] + pairs.dy[k] * pairs.dy[k] > link2_) continue;
        const Index a = find(i), b = find(j);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
      }
    }
  sizes_.assign(static_cast<std::size_t>(P.size()), 0);
  for (Index i = 0; i < P.size(); ++i)
    if (light(i)) ++sizes_[find(i)];
  int big = 0;
  for (Index i = 0; i < P.size(); ++i) big += light(i) && find(i) == i && sizes_[i] >= kMinClusterParticles;
  // merged: a group holding members of two initial bubbles
  bubblesIn_.assign(static_cast<std::size_t>(P.size()), 0);
  for (Index i = 0; i < P.size(); ++i)
    if (light(i)) bubblesIn_[static_cast<std::size_t>(find(i))] |= bubbleBit(P.gid[i]);
  merged_ = std::any_of(bubblesIn_.begin(), bubblesIn_.end(), [](std::uint8_t m) { return (m & (m - 1)) != 0; });
  return big;
}

// Several ranks: the light particles (global id, y) and their links (pairs of global ids closer
// than the link length, as each rank's support pairs have them) of every rank, on every rank;
// then the groups as on one rank, by global id. One gather of the light phase per step: cheap
// for bubbles (a few per cent of the particles), not for a large light phase.
int BubbleTracker::clustersOverRanks(const StateView& state) {
  const Particles& P = state.particles;
  const SupportList& pairs = state.pairs;
  const auto light = [&](Index i) { return P.kind[i] == Kind::Fluid && P.phase[i] != heavy_; };
  mine_.clear();
  links_.clear();
  const bool havePairs = pairs.offsets.size() == static_cast<std::size_t>(P.size()) + 1;
  for (Index i = 0; i < state.owned; ++i) {
    if (!light(i)) continue;
    mine_.push_back(static_cast<double>(P.gid[i]));
    mine_.push_back(P.y[i]);
    if (!havePairs) continue;
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      if (!light(j) || pairs.dx[k] * pairs.dx[k] + pairs.dy[k] * pairs.dy[k] > link2_) continue;
      links_.push_back(static_cast<double>(P.gid[i]));
      links_.push_back(static_cast<double>(P.gid[j]));
    }
  }
  const std::span<const double> nodes = state.domain->gather(mine_, true);
  nodes_.assign(nodes.begin(), nodes.end());  // (the next gather reuses the buffer)
  const std::span<const double> links = state.domain->gather(links_, true);
  // dense numbers by global id
  const std::size_t count = nodes_.size() / 2;
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return nodes_[2 * a] < nodes_[2 * b]; });
  GlobalId maxGid = 0;
  for (std::size_t k = 0; k < count; ++k) maxGid = std::max(maxGid, static_cast<GlobalId>(nodes_[2 * k]));
  denseOfGid_.assign(static_cast<std::size_t>(maxGid) + 1, -1);
  for (std::size_t k = 0; k < count; ++k) denseOfGid_[static_cast<std::size_t>(nodes_[2 * order_[k]])] = static_cast<Index>(k);
  parent_.resize(count);
  std::iota(parent_.begin(), parent_.end(), Index{0});
  for (std::size_t q = 0; q + 1 < links.size(); q += 2) {
    const auto ga = static_cast<std::size_t>(links[q]), gb = static_cast<std::size_t>(links[q + 1]);
    if (ga >= denseOfGid_.size() || gb >= denseOfGid_.size() || denseOfGid_[ga] < 0 || denseOfGid_[gb] < 0) continue;
    const Index a = find(denseOfGid_[ga]), b = find(denseOfGid_[gb]);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  sizes_.assign(count, 0);
  for (std::size_t k = 0; k < count; ++k) ++sizes_[static_cast<std::size_t>(find(static_cast<Index>(k)))];
  int big = 0;
  for (std::size_t k = 0; k < count; ++k)
    big += find(static_cast<Index>(k)) == static_cast<Index>(k) && sizes_[k] >= kMinClusterParticles;
  bubblesIn_.assign(count, 0);
  for (std::size_t k = 0; k < count; ++k)
    bubblesIn_[static_cast<std::size_t>(find(static_cast<Index>(k)))] |=
        bubbleBit(static_cast<GlobalId>(nodes_[2 * order_[k]]));
  merged_ = std::any_of(bubblesIn_.begin(), bubblesIn_.end(), [](std::uint8_t m) { return (m & (m - 1)) != 0; });
  return big;
}

// Several ranks: the initial groups from clustersOverRanks, ordered by the height of their
// centroid as on one rank.
void BubbleTracker::initialGroupsOverRanks(const StateView& state) {
  (void)clustersOverRanks(state);
  const std::size_t count = nodes_.size() / 2;
  std::vector<double> cy(count, 0.0);
  for (std::size_t k = 0; k < count; ++k) cy[static_cast<std::size_t>(find(static_cast<Index>(k)))] += nodes_[2 * order_[k] + 1];
  std::vector<Index> roots;
  for (std::size_t k = 0; k < count; ++k)
    if (find(static_cast<Index>(k)) == static_cast<Index>(k)) roots.push_back(static_cast<Index>(k));
  std::sort(roots.begin(), roots.end(), [&](Index a, Index b) { return cy[a] / sizes_[a] < cy[b] / sizes_[b]; });
  if (roots.size() > kMaxBubbles)
    throw std::invalid_argument(fmt::format(
        "reference.type = bubbles: the light fluid forms {} separate groups at t = 0; at most {} "
        "bubbles are tracked", roots.size(), kMaxBubbles));
  bubbles_ = static_cast<int>(roots.size());
  double maxGid = 0.0;
  for (Index i = 0; i < state.owned; ++i) maxGid = std::max(maxGid, static_cast<double>(state.particles.gid[i]));
  groupOfGid_.assign(static_cast<std::size_t>(state.max(maxGid)) + 1, -1);
  for (std::size_t k = 0; k < count; ++k) {
    const Index r = find(static_cast<Index>(k));
    const auto it = std::find(roots.begin(), roots.end(), r);
    groupOfGid_[static_cast<std::size_t>(nodes_[2 * order_[k]])] = static_cast<std::int8_t>(it - roots.begin());
  }
  for (int b = 0; b < bubbles_; ++b) y0_[b] = cy[roots[b]] / sizes_[roots[b]];
}

std::vector<std::string> BubbleTracker::columns() const {
  std::vector<std::string> c;
  for (int b = 1; b <= bubbles_; ++b) {
    c.push_back(fmt::format("bubble{}_x", b));
    c.push_back(fmt::format("bubble{}_y", b));
    c.push_back(fmt::format("bubble{}_v", b));
  }
  c.push_back("light_clusters");
  return c;
}

void BubbleTracker::sample(const StateView& state, std::vector<double>& values) {
  const Particles& P = state.particles;
  double sx[kMaxBubbles] = {}, sy[kMaxBubbles] = {}, sv[kMaxBubbles] = {}, sm[kMaxBubbles] = {};
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid || static_cast<std::size_t>(P.gid[i]) >= groupOfGid_.size()) continue;
    const int b = groupOfGid_[P.gid[i]];
    if (b < 0) continue;
    sx[b] += P.V[i] * P.x[i];
    sy[b] += P.V[i] * P.y[i];
    sv[b] += P.V[i] * P.v[i];
    sm[b] += P.V[i];
  }
  if (state.distributed()) {
    double sums[4 * kMaxBubbles];
    for (int b = 0; b < kMaxBubbles; ++b) {
      sums[4 * b] = sx[b];
      sums[4 * b + 1] = sy[b];
      sums[4 * b + 2] = sv[b];
      sums[4 * b + 3] = sm[b];
    }
    state.sum(sums);
    for (int b = 0; b < kMaxBubbles; ++b) {
      sx[b] = sums[4 * b];
      sy[b] = sums[4 * b + 1];
      sv[b] = sums[4 * b + 2];
      sm[b] = sums[4 * b + 3];
    }
  }
  for (int b = 0; b < bubbles_; ++b) {
    const double m = sm[b] > 0.0 ? sm[b] : 1.0;
    values.push_back(sx[b] / m);
    values.push_back(sy[b] / m);
    values.push_back(sv[b] / m);
    lastY_[b] = sy[b] / m;
    lastV_[b] = sv[b] / m;
  }
  const int n = state.distributed() ? clustersOverRanks(state) : clusters(state);
  values.push_back(n);
  if (mergeTime_ < 0.0 && bubbles_ > 1 && merged_) mergeTime_ = state.time;
  lastTime_ = state.time;
}

std::vector<std::pair<std::string, double>> BubbleTracker::errors() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<std::string, double>> e;
  e.push_back({"merge_time", mergeTime_ >= 0.0 ? mergeTime_ : nan});
  for (int b = 0; b < bubbles_; ++b) {
    e.push_back({fmt::format("bubble{}_rise", b + 1), lastY_[b] - y0_[b]});
    e.push_back({fmt::format("bubble{}_v_final", b + 1), lastV_[b]});
  }
  return e;
}

void BubbleTracker::saveState(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "merge_time", mergeTime_);
  archive.put(prefix + "last_y", std::span<const double>(lastY_));
  archive.put(prefix + "last_v", std::span<const double>(lastV_));
  archive.put(prefix + "last_time", lastTime_);
}

void BubbleTracker::restoreState(const StateArchive& archive, const std::string& prefix) {
  mergeTime_ = archive.real(prefix + "merge_time");
  archive.get(prefix + "last_y", std::span<double>(lastY_));
  archive.get(prefix + "last_v", std::span<double>(lastV_));
  lastTime_ = archive.real(prefix + "last_time");
}

}  // namespace fipsph
