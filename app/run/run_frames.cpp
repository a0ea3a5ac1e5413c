#include "app/run/run_frames.hpp"

#include <cstdio>

namespace fipsph {

void addParticleFields(io::VtuWriter& vtu, const Particles& P) {
  vtu.setPoints(P.x, P.y);
  vtu.addVector("velocity", P.u, P.v);
  vtu.addScalar("pressure", std::span<const double>(P.p));
  vtu.addScalar("density", std::span<const double>(P.rho));
  vtu.addScalar("phase", std::span<const std::uint8_t>(P.phase));
  vtu.addScalar("kind", P.kind);
  vtu.addScalar("gid", std::span<const std::int64_t>(P.gid));
}

void writeMatrixMarket(const std::string& matrixFile, const std::string& rhsFile, const PressureSystem& A) {
  std::FILE* f = std::fopen(matrixFile.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "%%%%MatrixMarket matrix coordinate real general\n%% fipsph PPE, %d rows (%d extra)\n%d %d %lld\n",
               A.numRows, A.numExtraRows, A.numRows, A.numRows, static_cast<long long>(A.nonZeros()));
  for (std::int32_t r = 0; r < A.numRows; ++r)
    for (std::int64_t q = A.rowPtr[r]; q < A.rowPtr[r + 1]; ++q)
      std::fprintf(f, "%d %d %.17g\n", r + 1, A.col[q] + 1, A.val[q]);
  std::fclose(f);
  f = std::fopen(rhsFile.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "# rhs guess x y\n");
  for (std::int32_t r = 0; r < A.numRows; ++r)
    std::fprintf(f, "%.17g %.17g %.17g %.17g\n", A.rhs[r], A.guess[r], A.coordX[r], A.coordY[r]);
  std::fclose(f);
}

void writeState(const std::string& file, const Particles& P, double time) {
  io::VtuWriter vtu;
  addParticleFields(vtu, P);
  vtu.setTime(time);
  vtu.write(file);
}

void writeFailingState(const io::OutputDirectory* out, const IsphStepper& s, bool ppeFailed) {
  if (s.distributed()) {
    GatheredState g;
    g.gather(s);
    if (out) writeState(out->path("failing.vtu").string(), g.particles, s.time());
    return;
  }
  io::VtuWriter vtu;
  addParticleFields(vtu, s.particles());
  const auto parts = s.accelerationSplit();
  for (const auto& a : parts) vtu.addVector(a.name, a.ax, a.ay);
  vtu.setTime(s.time());
  vtu.write(out->path("failing.vtu"));
  if (ppeFailed) writeMatrixMarket(out->path("failing_ppe.mtx"), out->path("failing_ppe_rhs.txt"), s.lastSystem());
}

}  // namespace fipsph
