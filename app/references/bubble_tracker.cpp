#include "app/references/bubble_tracker.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "app/references/liquid_front.hpp"

namespace fipsph {

BubbleTracker::BubbleTracker(const Scene& scene, const StateView& state) {
  if (scene.fluids.size() < 2)
    throw std::invalid_argument("reference.type = bubbles: needs a scene with two or more fluids");
  if (state.distributed())
    throw std::invalid_argument(
        "reference.type = bubbles: runs on one MPI rank only (a bubble's particles are grouped by "
        "connected neighbours, and a bubble may span ranks; docs/parallel.md): run it without mpirun");
  const Particles& P = state.particles;
  heavy_ = densestPhase(state);
  link2_ = 1.5 * scene.d * 1.5 * scene.d;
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
  return big;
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
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid || static_cast<std::size_t>(P.gid[i]) >= groupOfGid_.size()) continue;
    const int b = groupOfGid_[P.gid[i]];
    if (b < 0) continue;
    sx[b] += P.V[i] * P.x[i];
    sy[b] += P.V[i] * P.y[i];
    sv[b] += P.V[i] * P.v[i];
    sm[b] += P.V[i];
  }
  for (int b = 0; b < bubbles_; ++b) {
    const double m = sm[b] > 0.0 ? sm[b] : 1.0;
    values.push_back(sx[b] / m);
    values.push_back(sy[b] / m);
    values.push_back(sv[b] / m);
    lastY_[b] = sy[b] / m;
    lastV_[b] = sv[b] / m;
  }
  const int n = clusters(state);
  values.push_back(n);
  if (mergeTime_ < 0.0 && bubbles_ > 1 && n < bubbles_) mergeTime_ = state.time;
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
