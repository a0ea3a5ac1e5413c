// The particle decomposition over MPI ranks (core/parallel/decomposition.hpp), run under
// `mpiexec -np 2` (and 3): after partition + migration every particle is owned by exactly one
// rank with all its data and its global id, the load is balanced within the tolerance, the
// parts are compact boxes, the halo is exactly the other ranks' particles within the margin
// of this rank's box (checked against the whole set, which every rank can generate), and a
// second migration after the particles moved keeps every id.
#include <catch2/catch.hpp>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/parallel/decomposition.hpp"

using namespace fipsph;

namespace {

constexpr double kD = 0.01;  // lattice spacing [m]

// The whole set, the same on every rank: a jittered 60 x 40 lattice with a deterministic
// velocity field, two phases, a few walls.
Particles wholeSet() {
  Particles P;
  GlobalId id = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 60; ++i) {
      const double jx = 0.1 * kD * std::sin(1.3 * i + 0.7 * j), jy = 0.1 * kD * std::cos(0.9 * i - 1.1 * j);
      const Kind kind = j == 0 ? Kind::Wall : Kind::Fluid;
      P.add((i + 0.5) * kD + jx, (j + 0.5) * kD + jy, std::sin(0.1 * i), std::cos(0.1 * j), 1e-4 * (1 + i % 3),
            i < 30 ? 1000.0 : 1.0, static_cast<std::uint8_t>(i < 30 ? 0 : 1), kind, id);
      P.p[static_cast<std::size_t>(id)] = 9.81 * j;
      ++id;
    }
  return P;
}

std::vector<long> allGather(const std::vector<long>& mine) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<long> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), n, MPI_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG, MPI_COMM_WORLD);
  return all;
}

// This rank's share of a scattered start: every ranks-th particle (no spatial order at all).
Particles scatteredStart(const Particles& whole, const Decomposition& dec) {
  Particles P;
  for (Index i = dec.rank(); i < whole.size(); i += dec.ranks()) {
    P.add(whole.x[i], whole.y[i], whole.u[i], whole.v[i], whole.m[i], whole.rho[i], whole.phase[i], whole.kind[i],
          whole.gid[i]);
    P.p.back() = whole.p[i];
  }
  return P;
}

// Every particle once, with its own data, sorted by global id; returns the owner of each gid.
std::vector<int> checkOwnership(const Particles& P, const Particles& whole, const Decomposition& dec) {
  REQUIRE(std::is_sorted(P.gid.begin(), P.gid.end()));
  for (Index i = 0; i < P.size(); ++i) {
    const auto g = static_cast<std::size_t>(P.gid[i]);
    REQUIRE(g < static_cast<std::size_t>(whole.size()));
    CHECK(P.x[i] == whole.x[g]);
    CHECK(P.u[i] == whole.u[g]);
    CHECK(P.p[i] == whole.p[g]);
    CHECK(P.m[i] == whole.m[g]);
    CHECK(P.V[i] == whole.V[g]);
    CHECK(P.phase[i] == whole.phase[g]);
    CHECK(P.kind[i] == whole.kind[g]);
  }
  std::vector<long> mine(P.gid.begin(), P.gid.end());
  std::vector<long> all = allGather(mine);
  REQUIRE(all.size() == static_cast<std::size_t>(whole.size()));
  std::vector<int> owner(all.size(), -1);
  int ranks = dec.ranks();
  std::vector<int> counts(static_cast<std::size_t>(ranks));
  const int n = P.size();
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t k = 0;
  for (int r = 0; r < ranks; ++r)
    for (int c = 0; c < counts[r]; ++c, ++k) {
      REQUIRE(owner[static_cast<std::size_t>(all[k])] == -1);  // owned once
      owner[static_cast<std::size_t>(all[k])] = r;
    }
  return owner;
}

}  // namespace

TEST_CASE("decomposition: partition and migration give every particle one owner in balanced boxes",
          "[mpi][decomposition]") {
  Decomposition dec;
  REQUIRE(dec.ranks() >= 2);
  Particles whole = wholeSet();
  Particles P = scatteredStart(whole, dec);
  const std::vector<int> owner = dec.partition(P);
  dec.migrate(P, owner);
  (void)checkOwnership(P, whole, dec);

  // balanced: max load / mean load within the tolerance asked (1.05), up to one particle
  int n = P.size(), most = 0;
  MPI_Allreduce(&n, &most, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  const double mean = static_cast<double>(whole.size()) / dec.ranks();
  CHECK(most <= 1.05 * mean + 1.0);
  // compact: the parts' bounding boxes together cover about the whole set's box (strips or
  // blocks, not interleaved particles), 5 % slack for the jitter at the cuts
  double xlo = *std::min_element(P.x.begin(), P.x.end()), xhi = *std::max_element(P.x.begin(), P.x.end());
  double ylo = *std::min_element(P.y.begin(), P.y.end()), yhi = *std::max_element(P.y.begin(), P.y.end());
  double area = (xhi - xlo) * (yhi - ylo), total = 0.0;
  MPI_Allreduce(&area, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  CHECK(total <= 1.05 * (60 * kD) * (40 * kD));
}

TEST_CASE("decomposition: the halo is the other ranks' particles within the margin of this rank's box",
          "[mpi][decomposition]") {
  Decomposition dec;
  Particles whole = wholeSet();
  Particles P = scatteredStart(whole, dec);
  dec.migrate(P, dec.partition(P));
  const std::vector<int> owner = checkOwnership(P, whole, dec);
  const double margin = 2.5 * kD;  // e.g. the kernel support plus the stabilisation reach
  const Particles h = dec.halo(P, margin);
  const double xlo = *std::min_element(P.x.begin(), P.x.end()), xhi = *std::max_element(P.x.begin(), P.x.end());
  const double ylo = *std::min_element(P.y.begin(), P.y.end()), yhi = *std::max_element(P.y.begin(), P.y.end());
  std::vector<GlobalId> expected;
  for (Index i = 0; i < whole.size(); ++i)
    if (owner[static_cast<std::size_t>(i)] != dec.rank() && whole.x[i] >= xlo - margin && whole.x[i] <= xhi + margin &&
        whole.y[i] >= ylo - margin && whole.y[i] <= yhi + margin)
      expected.push_back(whole.gid[i]);
  CHECK(h.gid == expected);  // sorted by gid, none missing, none extra
  CHECK(!expected.empty());
  for (Index i = 0; i < h.size(); ++i) {
    const auto g = static_cast<std::size_t>(h.gid[i]);
    CHECK(h.x[i] == whole.x[g]);
    CHECK(h.v[i] == whole.v[g]);
    CHECK(h.rho[i] == whole.rho[g]);
  }
  // every pair within the margin across the cut is seen from this side: each owned particle's
  // neighbours within the margin are owned here or in the halo
  std::vector<char> seen(static_cast<std::size_t>(whole.size()), 0);
  for (GlobalId g : P.gid) seen[static_cast<std::size_t>(g)] = 1;
  for (GlobalId g : h.gid) seen[static_cast<std::size_t>(g)] = 1;
  long missing = 0;
  for (Index i = 0; i < P.size(); ++i)
    for (Index j = 0; j < whole.size(); ++j)
      if (std::hypot(P.x[i] - whole.x[j], P.y[i] - whole.y[j]) < margin && !seen[static_cast<std::size_t>(j)]) ++missing;
  CHECK(missing == 0);
}

TEST_CASE("decomposition: after the particles move repartition and migration keep every id", "[mpi][decomposition]") {
  Decomposition dec;
  Particles whole = wholeSet();
  Particles P = scatteredStart(whole, dec);
  dec.migrate(P, dec.partition(P));
  // a shear: the top moves right by 20 d, the bottom stays (the old parts are now skewed)
  for (Index i = 0; i < whole.size(); ++i) whole.x[i] += 20 * kD * whole.y[i] / (40 * kD);
  for (Index i = 0; i < P.size(); ++i) P.x[i] += 20 * kD * P.y[i] / (40 * kD);
  dec.migrate(P, dec.partition(P));
  (void)checkOwnership(P, whole, dec);
}
