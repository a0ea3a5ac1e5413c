// The cost of one VTU frame, against the two floors it cannot beat: copying the same bytes in
// memory, and writing the same bytes to a file. Hidden ("[.]"): run by hand with
//   io_tests "[.bench]"
// writing under the build tree, or under $FIPSPH_BENCH_DIR if set (e.g. /dev/shm: tmpfs has no
// writeback, so the numbers are the CPU cost alone).
// It prints numbers and asserts nothing about time (docs/output.md records them).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "app/io/atomic_file.hpp"
#include "app/io/vtu_writer.hpp"
#include "io_test_dir.hpp"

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

TEST_CASE("VTU write cost: 100k particles, 10 arrays", "[.bench]") {
  constexpr std::size_t n = 100'000;
  constexpr int repeats = 30;
  const char* benchDir = std::getenv("FIPSPH_BENCH_DIR");
  const auto dir = benchDir != nullptr ? std::filesystem::path(benchDir) / "fipsph-vtu-bench"
                                       : test::freshDir("vtu_bench");
  std::filesystem::create_directories(dir);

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
    REQUIRE(dst[bytes / 2] == 1);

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
  CHECK(bytes > n * (6 * 8 + 2 * 24 + 8 + 1 + 24));
  std::filesystem::remove_all(dir);
}
