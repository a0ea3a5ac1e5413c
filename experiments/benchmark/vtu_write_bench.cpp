// The cost of one VTU frame, against the two floors it cannot beat: copying the same bytes in
// memory, and writing the same bytes to a file. Run by hand:
//   build/experiments/fipsph_vtu_bench
// writing into a new folder under the working directory, or under $FIPSPH_BENCH_DIR if set
// (e.g. /dev/shm: tmpfs has no writeback, so the numbers are the CPU cost alone); it removes
// only the folder it made. It prints numbers (docs/output.md records them).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>  // mkdtemp (POSIX)
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/io/atomic_file.hpp"
#include "app/io/vtu_writer.hpp"

using namespace fipsph::io;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Samples {
  std::vector<double> s;
  [[nodiscard]] double best() const { return *std::min_element(s.begin(), s.end()); }
  [[nodiscard]] double median() {
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

}  // namespace

// A new folder of our own under base (never one that exists: we delete it at the end).
std::filesystem::path makeOwnFolder(const std::filesystem::path& base) {
  std::string name = (base / "fipsph-vtu-bench-XXXXXX").string();
  if (mkdtemp(name.data()) == nullptr)
    throw std::runtime_error("cannot create a folder under " + base.string());
  return name;
}

int main() {
  constexpr std::size_t n = 100'000;
  constexpr int repeats = 30;
  const char* benchDir = std::getenv("FIPSPH_BENCH_DIR");
  const auto dir = makeOwnFolder(benchDir != nullptr ? std::filesystem::path(benchDir)
                                                     : std::filesystem::current_path());

  // 10 point arrays: 6 double scalars, 2 double 2-vectors, int64 id, uint8 phase.
  std::vector<std::vector<double>> d(10, std::vector<double>(n));
  for (std::size_t k = 0; k < d.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) d[k][i] = std::sin(0.001 * static_cast<double>(i * (k + 1)));
  }
  std::vector<double> x(n), y(n);
  std::vector<std::int64_t> gid(n);
  std::vector<std::uint8_t> phase(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 0.01 * static_cast<double>(i % 316);
    y[i] = 0.01 * static_cast<double>(i / 316);
    gid[i] = static_cast<std::int64_t>(i);
    phase[i] = static_cast<std::uint8_t>(i % 2);
  }

  VtuWriter w;
  std::size_t bytes = 0;
  auto writeFrame = [&](int r) {
    w.setPoints(x, y);
    w.addScalar("p", d[0]);
    w.addScalar("rho", d[1]);
    w.addScalar("m", d[2]);
    w.addScalar("V", d[3]);
    w.addScalar("n", d[4]);
    w.addScalar("p_exact", d[5]);
    w.addVector("velocity", d[6], d[7]);
    w.addVector("acceleration", d[8], d[9]);
    w.addScalar("gid", gid);
    w.addScalar("phase", phase);
    w.setTime(1.0);
    // A new file each time, as in a run (replacing a file would add freeing its pages).
    bytes = w.write(dir / fmt::format("frame_{:06d}.vtu", r));
  };
  writeFrame(-1);  // sizes the buffers

  // Floors, measured in the same rounds so that load from other processes hits all three:
  // the same bytes copied in memory, and written to a file in one call (tmp + rename too).
  std::vector<char> src(bytes, 1), dst(bytes);
  Samples vtu, copy, raw;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    writeFrame(r);
    vtu.s.push_back(seconds(t0));

    t0 = std::chrono::steady_clock::now();
    std::memcpy(dst.data(), src.data(), bytes);
    copy.s.push_back(seconds(t0));
    if (dst[bytes / 2] != 1) return 1;  // keeps the copy from being optimised away

    t0 = std::chrono::steady_clock::now();
    AtomicFile f(dir / fmt::format("raw_{:06d}.bin", r));
    f.write(src.data(), bytes);
    f.commit();
    raw.s.push_back(seconds(t0));
  }

  auto report = [&](const char* what, Samples& t) {
    const double best = t.best();
    const double median = t.median();
    fmt::print("  {:<38} median {:6.2f} ms = {:5.1f} ns/particle ({:5.2f} GB/s); best {:6.2f} ms\n",
               what, 1e3 * median, 1e9 * median / n, static_cast<double>(bytes) / median / 1e9,
               1e3 * best);
  };
  fmt::print("in {}\n", dir.string());
  fmt::print("VTU frame: {} particles, 10 point arrays, {:.2f} MB ({:.1f} bytes/particle), {} rounds\n",
             n, static_cast<double>(bytes) / 1e6, static_cast<double>(bytes) / n, repeats);
  report("VtuWriter::write", vtu);
  report("floor: memcpy of the same bytes", copy);
  report("floor: one write() of the same bytes", raw);
  std::filesystem::remove_all(dir);
  return 0;
}
