// A standing interfacial wave in a box (docs/cases.md 3.6): the densest fluid below, at most one
// lighter fluid above it (or a free surface), in [x0, x0 + L], released from rest with its
// interface displaced along the box's first sloshing mode cos(k (x - x0)), k = pi / L.
// Exact (linear, inviscid; Lamb, Hydrodynamics, art. 231): the mode's amplitude
// a(t) = a0 cos(omega t) with
//   omega^2 = g k (rho1 - rho2) / (rho1 coth(k h1) + rho2 coth(k h2)),
// rho1, h1 the lower fluid's density and mean depth, rho2, h2 the upper one's (rho2 = 0 for a
// free surface: omega^2 = g k tanh(k h1)).
//
// Measured: a(t) = (2 / L) sum over the lower fluid's particles of V_i cos(k (x_i - x0)), the
// integral of the lower fluid's depth against the mode. It is exact for any interface shape
// (the flat part of the layer integrates to zero against the mode) and needs no interface
// reconstruction; a0 is its value on the initial particles. The period from the zero crossings
// of a(t) (linear interpolation between samples): T = 2 (t_last - t_first) / (crossings - 1).
#pragma once

#include <vector>

#include "app/references/reference.hpp"

namespace fipsph {

// The linear theory's angular frequency [1/s] (rho2 = 0, h2 = 0: a free surface).
double interfacialWaveOmega(double g, double k, double rho1, double h1, double rho2, double h2);

class InterfacialWaveReference final : public Reference {
 public:
  InterfacialWaveReference(const Scene& scene, const StateView& state);
  [[nodiscard]] std::vector<std::string> columns() const override;
  void sample(const StateView& state, std::vector<double>& values) override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> errors() const override;
  void saveState(StateArchive& archive, const std::string& prefix) const override;
  void restoreState(const StateArchive& archive, const std::string& prefix) override;

 private:
  [[nodiscard]] double amplitude(const StateView& state) const;  // a(t) [m]

  std::uint8_t lower_ = 0;       // the lower fluid's phase
  double x0_ = 0.0, k_ = 0.0;    // the box's left side [m], the mode's wavenumber [1/m]
  double L_ = 0.0;               // the box's width [m]
  double omega_ = 0.0;           // exact angular frequency [1/s]
  double a0_ = 0.0;              // a(0) [m]
  std::vector<double> t_, a_;    // sampled time [s] and a [m]
};

}  // namespace fipsph
