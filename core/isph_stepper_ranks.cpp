// IsphStepper on several MPI ranks (docs/parallel.md): the rank's share of the particles, and
// the PPE's global numbering. A rank assembles the system of its owned particles and halo
// copies in its own layout,
//   owned particle rows | halo particle rows | owned extra rows | halo extra columns
// (extra: the treatment's unknowns that belong to particles, FIP pressures), keeps the owned
// rows and hands the solver its part of the global system in Tpetra's layout,
//   owned rows (particle rows, then extra rows) | halo columns (particle rows, then extras).
// Global numbers: every rank's particle rows first (rank after rank, particle order), then
// every rank's extra unknowns (rank after rank, the treatment's order), so that a particle row
// keeps its number while the extra unknowns come and go.
#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "core/isph_stepper.hpp"

namespace fipsph {

// Several ranks: each owned particle row gets its global number (the rows of the ranks
// before, then this rank's in particle order), and the halo copies learn their owners'.
void IsphStepper::numberRowsGlobally() {
  const Index n = P_.size();
  globalRow_.assign(n, -1.0);
  ownedRows_ = 0;
  for (Index i = 0; i < owned_; ++i)
    if (P_.kind[i] != Kind::Dummy) globalRow_[i] = ownedRows_++;  // the order updateGeometry numbers rows in
  rowOffset_ = domain_->exclusiveSum(ownedRows_);
  globalParticleRows_ = domain_->sum(static_cast<std::int64_t>(ownedRows_));
  for (Index i = 0; i < owned_; ++i)
    if (globalRow_[i] >= 0.0) globalRow_[i] += static_cast<double>(rowOffset_);
  domain_->refresh({globalRow_});
  haloRows_.clear();
  for (Index i = owned_; i < n; ++i)
    if (P_.kind[i] != Kind::Dummy) {
      haloRows_.push_back(static_cast<std::int64_t>(globalRow_[i]));
    }
}

// Several ranks, after this rank's share changed (distribute, redistribute): where the halo's
// growth is measured from, the global row numbers, the work arrays at the new size.
void IsphStepper::shareChanged() {
  haloX0_.assign(P_.x.begin(), P_.x.end());
  haloY0_.assign(P_.y.begin(), P_.y.end());
  numberRowsGlobally();
  resizeWork();
}

void IsphStepper::redistribute() {
  owned_ = domain_->redistribute(P_, owned_, haloMargin_);
  shareChanged();
  // the rows stand for other particles: a kept preconditioner no longer fits (the halo
  // alone changes only the column map, not the rows a preconditioner works on)
  if (domain_->ownersChanged()) reordered_ = true;
}

bool IsphStepper::haloOutgrown() const {
  const double halfSkin = 0.5 * (search_.listRadius() - search_.supportRadius());
  for (Index i = 0; i < P_.size(); ++i) {
    if (P_.kind[i] != Kind::Fluid) continue;
    const double dx = P_.x[i] - haloX0_[i], dy = P_.y[i] - haloY0_[i];
    if (dx * dx + dy * dy > halfSkin * halfSkin) return true;
  }
  return false;
}

// The global numbers of the treatment's particle unknowns in the system just assembled: the
// owned ones (its extra rows) follow every rank's particle rows and the extra rows of the
// ranks before; a halo copy's is its owner's, by one exchange. Fills extraGlobal_ (owned
// extras, then halo extras, in column order).
void IsphStepper::numberParticleUnknowns(const std::vector<std::int32_t>& column) {
  const Index n = P_.size();
  const std::int32_t first = particleRows_, extra = system_.numExtraRows;
  if (static_cast<Index>(column.size()) != n)
    throw std::logic_error(fmt::format("several ranks: the treatment names unknowns of {} particles, not {}",
                                       column.size(), n));
  const std::int64_t offset = globalParticleRows_ + domain_->exclusiveSum(static_cast<std::int64_t>(extra));
  extraGlobalOf_.assign(static_cast<std::size_t>(n), -1.0);
  for (Index i = 0; i < owned_; ++i) {
    const std::int32_t c = column[static_cast<std::size_t>(i)];
    if (c < 0) continue;
    if (c < first || c >= first + extra)
      throw std::logic_error(fmt::format("several ranks: particle {}'s unknown is column {}, not one of the "
                                         "treatment's rows [{}, {})", P_.gid[i], c, first, first + extra));
    extraGlobalOf_[static_cast<std::size_t>(i)] = static_cast<double>(offset + (c - first));
  }
  domain_->refresh({extraGlobalOf_});
  haloExtras_ = 0;
  for (Index i = owned_; i < n; ++i) haloExtras_ += column[static_cast<std::size_t>(i)] >= 0;
  ownedExtras_ = extra;
  extraGlobal_.resize(static_cast<std::size_t>(extra + haloExtras_));
  for (std::int32_t s = 0; s < extra; ++s) extraGlobal_[static_cast<std::size_t>(s)] = offset + s;
  for (Index i = owned_; i < n; ++i) {
    const std::int32_t c = column[static_cast<std::size_t>(i)];
    if (c < 0) continue;
    const std::int32_t k = c - first - extra;
    const double g = extraGlobalOf_[static_cast<std::size_t>(i)];
    if (k < 0 || k >= haloExtras_ || !(g >= 0.0))
      throw std::logic_error(fmt::format(
          "several ranks: the halo copy of particle {} has an unknown (column {}) that its owner does not "
          "have this step", P_.gid[i], c));
    extraGlobal_[static_cast<std::size_t>(extra + k)] = static_cast<std::int64_t>(g);
  }
}

// Several ranks: the assembly wrote a row for every particle with one, halo copies included
// (their rows come after the owned ones), then the treatment's extra rows (owned particles'
// unknowns) with columns after them for the halo copies' unknowns. The rank keeps its owned
// rows, moves its extra rows after them and renumbers the columns into the solver's layout,
// in which a column >= numRows names the unknown PressureSystem::haloGlobal gives.
void IsphStepper::keepOwnedRows() {
  const auto halo = static_cast<std::int32_t>(haloRows_.size());
  const std::int32_t extra = system_.numExtraRows, first = ownedRows_ + halo;
  if (system_.numRows != first + extra || particleRows_ != first)
    throw std::logic_error(fmt::format("several ranks: {} PPE rows for {} owned, {} halo and {} extra rows",
                                       system_.numRows, ownedRows_, halo, extra));
  if (extra > 0 && !model_->particleUnknowns())
    throw std::logic_error("several ranks: the treatment added unknowns without saying whose "
                           "(InterfaceModel::particleUnknowns)");
  if (!model_->particleUnknowns()) ownedExtras_ = haloExtras_ = 0;
  const std::int32_t r = ownedRows_, kept = r + ownedExtras_;
  // the extra rows move down, after the owned particle rows (never onto what is still to move)
  std::int64_t to = system_.rowPtr[static_cast<std::size_t>(r)];
  for (std::int32_t q = 0; q < extra; ++q) {
    const auto from = static_cast<std::size_t>(first + q), dest = static_cast<std::size_t>(r + q);
    const std::int64_t b = system_.rowPtr[from], e = system_.rowPtr[from + 1];
    std::copy(system_.col.begin() + b, system_.col.begin() + e, system_.col.begin() + to);
    std::copy(system_.val.begin() + b, system_.val.begin() + e, system_.val.begin() + to);
    to += e - b;
    system_.rowPtr[dest + 1] = to;
    for (auto* a : {&system_.rhs, &system_.source, &system_.guess, &system_.coordX, &system_.coordY})
      if (a->size() > from) (*a)[dest] = (*a)[from];
  }
  const std::int64_t nnz = system_.rowPtr[static_cast<std::size_t>(kept)];
  system_.rowPtr.resize(static_cast<std::size_t>(kept) + 1);
  system_.col.resize(static_cast<std::size_t>(nnz));
  system_.val.resize(static_cast<std::size_t>(nnz));
  for (auto* a : {&system_.rhs, &system_.source, &system_.guess, &system_.coordX, &system_.coordY})
    if (a->size() > static_cast<std::size_t>(kept)) a->resize(static_cast<std::size_t>(kept));
  system_.numRows = kept;
  system_.numExtraRows = ownedExtras_;
  if (ownedExtras_ + haloExtras_ > 0) {
    // columns: owned rows stay; halo rows go after the owned extras; owned extras after the
    // owned rows; halo extras after the halo rows. Each row is sorted again.
    const auto solverColumn = [&](std::int32_t c) {
      if (c < r) return c;
      if (c < first) return kept + (c - r);
      if (c < first + extra) return r + (c - first);
      return kept + halo + (c - first - extra);
    };
    for (std::int32_t row = 0; row < kept; ++row) {
      const std::int64_t b = system_.rowPtr[static_cast<std::size_t>(row)],
                         e = system_.rowPtr[static_cast<std::size_t>(row) + 1];
      for (std::int64_t k = b; k < e; ++k) system_.col[k] = solverColumn(system_.col[k]);
      for (std::int64_t a = b + 1; a < e; ++a) {  // insertion sort: a row is short and nearly sorted
        const std::int32_t c = system_.col[a];
        const double v = system_.val[a];
        std::int64_t q = a;
        for (; q > b && system_.col[q - 1] > c; --q) {
          system_.col[q] = system_.col[q - 1];
          system_.val[q] = system_.val[q - 1];
        }
        system_.col[q] = c;
        system_.val[q] = v;
      }
    }
  }
  system_.rowGlobal.resize(static_cast<std::size_t>(kept));
  for (std::int32_t k = 0; k < r; ++k) system_.rowGlobal[static_cast<std::size_t>(k)] = rowOffset_ + k;
  std::copy(extraGlobal_.begin(), extraGlobal_.begin() + ownedExtras_, system_.rowGlobal.begin() + r);
  system_.haloGlobal.assign(haloRows_.begin(), haloRows_.end());
  system_.haloGlobal.insert(system_.haloGlobal.end(), extraGlobal_.begin() + ownedExtras_,
                            extraGlobal_.begin() + ownedExtras_ + haloExtras_);
}

// Several ranks: x in the solver's layout (owned rows, owned extras) into the assembly's
// (owned rows, halo rows, owned extras, halo extras), the halo entries from their owners by one
// exchange: the gradient reads its neighbours' pressures (and a FIP its neighbours' FIPs).
void IsphStepper::completeOnHalo(std::vector<double>& x) {
  const Index n = P_.size();
  const std::vector<std::int32_t>* column = model_->particleUnknowns();
  const std::int32_t r = ownedRows_, first = particleRows_, extra = ownedExtras_;
  haloValue_.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < owned_; ++i) haloValue_[i] = row_[i] >= 0 ? x[static_cast<std::size_t>(row_[i])] : 0.0;
  if (column) {
    haloExtraValue_.resize(static_cast<std::size_t>(n));
    for (Index i = 0; i < owned_; ++i) {
      const std::int32_t c = (*column)[static_cast<std::size_t>(i)];
      haloExtraValue_[i] = c >= 0 ? x[static_cast<std::size_t>(r + (c - first))] : 0.0;
    }
    domain_->refresh({haloValue_, haloExtraValue_});
  } else {
    domain_->refresh({haloValue_});
  }
  x.resize(static_cast<std::size_t>(first + extra + haloExtras_));
  if (extra > 0) std::copy_backward(x.begin() + r, x.begin() + r + extra, x.begin() + first + extra);
  for (Index i = owned_; i < n; ++i) {
    if (row_[i] >= 0) x[static_cast<std::size_t>(row_[i])] = haloValue_[i];
    if (column && (*column)[static_cast<std::size_t>(i)] >= 0)
      x[static_cast<std::size_t>((*column)[static_cast<std::size_t>(i)])] = haloExtraValue_[i];
  }
}

}  // namespace fipsph
