// IsphStepper::saveState / restoreState: what a checkpoint holds of the stepper (the rest of
// the stepper is rebuilt from the scene, exactly as at the start of the run).
#include <fmt/format.h>

#include "core/isph_stepper.hpp"
#include "core/particle_gather.hpp"

namespace fipsph {

namespace {

void putSystem(StateArchive& a, const std::string& p, const PressureSystem& s) {
  a.put(p + "num_rows", static_cast<std::int64_t>(s.numRows));
  a.put(p + "num_extra_rows", static_cast<std::int64_t>(s.numExtraRows));
  a.put(p + "row_ptr", std::span<const std::int64_t>(s.rowPtr));
  a.put(p + "col", std::span<const std::int32_t>(s.col));
  a.put(p + "val", std::span<const double>(s.val));
  a.put(p + "rhs", std::span<const double>(s.rhs));
  a.put(p + "guess", std::span<const double>(s.guess));
  a.put(p + "coord_x", std::span<const double>(s.coordX));
  a.put(p + "coord_y", std::span<const double>(s.coordY));
  const std::int64_t flags[3] = {s.symmetric, s.oneSidedCouplings, static_cast<std::int64_t>(s.layout)};
  a.put(p + "flags", std::span<const std::int64_t>(flags));
}

void getSystem(const StateArchive& a, const std::string& p, PressureSystem& s) {
  s.numRows = static_cast<std::int32_t>(a.integer(p + "num_rows"));
  s.numExtraRows = static_cast<std::int32_t>(a.integer(p + "num_extra_rows"));
  a.get(p + "row_ptr", s.rowPtr);
  a.get(p + "col", s.col);
  a.get(p + "val", s.val);
  a.get(p + "rhs", s.rhs);
  a.get(p + "guess", s.guess);
  a.get(p + "coord_x", s.coordX);
  a.get(p + "coord_y", s.coordY);
  std::vector<std::int64_t> flags;
  a.get(p + "flags", flags);
  if (flags.size() != 3 || s.rowPtr.size() != static_cast<std::size_t>(s.numRows) + 1 ||
      s.col.size() != static_cast<std::size_t>(s.rowPtr.back()) || s.val.size() != s.col.size() ||
      s.rhs.size() != static_cast<std::size_t>(s.numRows))
    throw StateError(fmt::format("checkpoint entry '{}': not a consistent pressure system", p));
  s.symmetric = flags[0] != 0;
  s.oneSidedCouplings = flags[1] != 0;
  s.layout = static_cast<std::uint64_t>(flags[2]);
}

void putSolver(StateArchive& a, const std::string& p, const SolverState& s) {
  a.put(p + "integers", std::span<const std::int64_t>(s.integers));
  a.put(p + "systems", static_cast<std::int64_t>(s.systems.size()));
  for (std::size_t k = 0; k < s.systems.size(); ++k) putSystem(a, fmt::format("{}system{}.", p, k), s.systems[k]);
  a.put(p + "parts", static_cast<std::int64_t>(s.parts.size()));
  for (std::size_t k = 0; k < s.parts.size(); ++k) putSolver(a, fmt::format("{}part{}.", p, k), s.parts[k]);
}

SolverState getSolver(const StateArchive& a, const std::string& p) {
  SolverState s;
  a.get(p + "integers", s.integers);
  s.systems.resize(static_cast<std::size_t>(a.integer(p + "systems")));
  for (std::size_t k = 0; k < s.systems.size(); ++k) getSystem(a, fmt::format("{}system{}.", p, k), s.systems[k]);
  const auto parts = a.integer(p + "parts");
  for (std::int64_t k = 0; k < parts; ++k) s.parts.push_back(getSolver(a, fmt::format("{}part{}.", p, k)));
  return s;
}

}  // namespace

// A checkpoint on several ranks holds what one rank's does, gathered: every particle in
// global-id order with the positions of its last list build; not the solver's kept state (each
// rank's part of a distributed preconditioner), so a resumed run builds its preconditioner anew
// and continues within the PPE tolerance, not bit for bit (docs/parallel.md, checkpoints).
// Collective; rank 0's archive is the one to write.
void IsphStepper::saveState(StateArchive& a) const {
  // several ranks: every rank's owned particles and the positions of their last list build,
  // on rank 0 in global-id order (empty on the other ranks, whose archive is not written)
  GatheredParticles gathered;
  const bool distributed = share_.distributed();
  if (distributed)
    gatherOwnedByGid(*share_.domain(), P_, ownedCount(), {search_.buildX(), search_.buildY()}, gathered);
  const Particles& P = distributed ? gathered.particles : P_;
  a.put("stepper.ranks", static_cast<std::int64_t>(share_.ranks()));
  a.put("stepper.x", std::span<const double>(P.x));
  a.put("stepper.y", std::span<const double>(P.y));
  a.put("stepper.u", std::span<const double>(P.u));
  a.put("stepper.v", std::span<const double>(P.v));
  a.put("stepper.p", std::span<const double>(P.p));
  a.put("stepper.m", std::span<const double>(P.m));
  a.put("stepper.V", std::span<const double>(P.V));
  a.put("stepper.rho", std::span<const double>(P.rho));
  a.put("stepper.phase", std::span<const std::uint8_t>(P.phase));
  a.put("stepper.kind", std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(P.kind.data()), P.kind.size()));
  a.put("stepper.gid", std::span<const std::int64_t>(P.gid));
  a.put("stepper.time", time_);
  a.put("stepper.steps", steps_);
  a.put("stepper.last_dt", lastDt_);
  a.put("stepper.max_pressure_acceleration", maxPressureAcceleration_);
  a.put("stepper.rebuilds_since_reorder", rebuildsSinceReorder_);
  a.put("stepper.search_x", distributed ? std::span<const double>(gathered.fields[0]) : std::span<const double>(search_.buildX()));
  a.put("stepper.search_y", distributed ? std::span<const double>(gathered.fields[1]) : std::span<const double>(search_.buildY()));
  a.put("stepper.system_layout", static_cast<std::int64_t>(system_.layout));
  a.put("stepper.uniform_response", std::span<const double>(gauge_->uniformResponse()));
  std::vector<double> stages;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) stages.push_back(timer_.seconds(static_cast<Stage>(s)));
  share_.max(std::span<double>(stages));  // the slowest rank's, as the run reports
  a.put("stepper.stage_seconds", std::span<const double>(stages));
  // the treatment's and the solver's state are one rank's own (several ranks: built anew)
  if (!distributed) model_->saveState(a, "model.");
  if (!distributed) putSolver(a, "solver.", solver_->saveState());
}

// A checkpoint of one rank restored on one rank continues bit for bit. Any other pairing (one
// rank's on several, several ranks' on one or on several) continues within the PPE tolerance:
// several ranks distribute the checkpoint's particles anew and every run builds its list and
// its preconditioner from the restored state.
void IsphStepper::restoreState(const StateArchive& a) {
  const std::int64_t savedRanks = a.has("stepper.ranks") ? a.integer("stepper.ranks") : 1;
  // several ranks: every rank reads the whole checkpoint, then keeps its share
  const std::size_t n = static_cast<std::size_t>(share_.sum(static_cast<std::int64_t>(ownedCount())));
  if (share_.distributed()) P_.resize(n);
  const auto same = [&](const char* name, std::size_t size) {
    if (size != n)
      throw StateError(fmt::format("checkpoint entry 'stepper.{}' has {} particles, the scene gives {}", name, size, n));
  };
  for (auto [name, array] : {std::pair{"x", &P_.x}, {"y", &P_.y}, {"u", &P_.u}, {"v", &P_.v}, {"p", &P_.p},
                             {"m", &P_.m}, {"V", &P_.V}, {"rho", &P_.rho}}) {
    a.get(std::string("stepper.") + name, *array);
    same(name, array->size());
  }
  a.get("stepper.phase", P_.phase);
  same("phase", P_.phase.size());
  std::vector<std::uint8_t> kind;
  a.get("stepper.kind", kind);
  same("kind", kind.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] > static_cast<std::uint8_t>(Kind::Dummy))
      throw StateError(fmt::format("checkpoint entry 'stepper.kind': {} is no particle kind", kind[i]));
    P_.kind[i] = static_cast<Kind>(kind[i]);
  }
  a.get("stepper.gid", P_.gid);
  same("gid", P_.gid.size());
  time_ = a.real("stepper.time");
  steps_ = a.integer("stepper.steps");
  lastDt_ = a.real("stepper.last_dt");
  maxPressureAcceleration_ = a.real("stepper.max_pressure_acceleration");
  rebuildsSinceReorder_ = a.integer("stepper.rebuilds_since_reorder");
  // the neighbour list as the run had it: built at the positions of its last build
  std::vector<double> bx, by;
  a.get("stepper.search_x", bx);
  a.get("stepper.search_y", by);
  same("search_x", bx.size());
  same("search_y", by.size());
  if (share_.distributed()) {
    // a share of the checkpoint's particles by the kept partition, a new halo, global rows,
    // and a list built where the particles are (the build positions stay with one rank)
    share_.distribute(P_, share_.haloMargin());
    resizeWork();
    search_.rebuild(P_);
  } else {
    P_.x.swap(bx);
    P_.y.swap(by);
    search_.rebuild(P_);
    P_.x.swap(bx);
    P_.y.swap(by);
  }
  system_.layout = static_cast<std::uint64_t>(a.integer("stepper.system_layout"));
  // a new preconditioner unless the solver's kept one comes back with it (one rank from one rank)
  const bool solverKept = !share_.distributed() && savedRanks == 1;
  reordered_ = !solverKept;  // (the next system then gets a new layout number)
  a.get("stepper.uniform_response", gauge_->uniformResponse());
  std::vector<double> stages;
  a.get("stepper.stage_seconds", stages);
  for (int s = 0; s < static_cast<int>(Stage::Count) && s < static_cast<int>(stages.size()); ++s)
    timer_.set(static_cast<Stage>(s), stages[static_cast<std::size_t>(s)]);
  if (solverKept) model_->restoreState(a, "model.");  // (several ranks: the treatment numbers its unknowns anew)
  if (solverKept) {
    try {
      solver_->restoreState(getSolver(a, "solver."));
    } catch (const std::invalid_argument& e) {
      throw StateError(e.what());
    }
  }
  chooseNextDt();
}

}  // namespace fipsph
