#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/io/pvd_series.hpp"
#include "io_test_dir.hpp"

using fipsph::io::PvdSeries;
using namespace fipsph::io::test;

namespace {

struct Entry {
  double time;
  std::string file;
};

// The DataSet entries of a .pvd, in file order; also checks the document is closed.
std::vector<Entry> readPvd(const std::filesystem::path& file) {
  const std::string text = readFile(file);
  REQUIRE(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0) == 0);
  const std::string tail = "  </Collection>\n</VTKFile>\n";
  REQUIRE(text.size() > tail.size());
  REQUIRE(text.substr(text.size() - tail.size()) == tail);
  static const std::regex re(R"re(<DataSet timestep="([^"]*)" group="" part="0" file="([^"]*)"/>)re");
  std::vector<Entry> entries;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    entries.push_back({std::strtod((*it)[1].str().c_str(), nullptr), (*it)[2].str()});
  }
  return entries;
}

}  // namespace

TEST_CASE("PVD series: lists the frames in order and is valid after every frame", "[io][pvd]") {
  const auto dir = freshDir("pvd_order");
  PvdSeries series(dir / "drop.pvd");
  CHECK_FALSE(std::filesystem::exists(dir / "drop.pvd"));  // nothing before the first frame

  const std::vector<double> times = {0.0, 0.1, 0.1 + 0.2, 1e-5 * 3, 2.5, 2.5};
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const auto frame = dir / "frames" / fmt::format("drop_{:06d}.vtu", k);  // absolute path
    series.add(sorted[k], frame);
    const auto entries = readPvd(dir / "drop.pvd");
    REQUIRE(entries.size() == k + 1);
    for (std::size_t j = 0; j <= k; ++j) {
      CHECK(entries[j].time == sorted[j]);  // bit-exact: shortest round-trip text
      CHECK(entries[j].file == fmt::format("frames/drop_{:06d}.vtu", j));  // relative
    }
    CHECK_FALSE(std::filesystem::exists(dir / "drop.pvd.tmp"));
  }
  CHECK(series.size() == sorted.size());
}

TEST_CASE("PVD series: rejects decreasing or non-finite times and frames outside", "[io][pvd]") {
  const auto dir = freshDir("pvd_errors");
  PvdSeries series(dir / "s.pvd");
  series.add(1.0, dir / "a.vtu");
  CHECK_THROWS_WITH(series.add(0.5, dir / "b.vtu"), Catch::Contains("times must not decrease"));
  CHECK_THROWS_WITH(series.add(std::nan(""), dir / "b.vtu"), Catch::Contains("finite time"));
  CHECK_THROWS_WITH(series.add(2.0, dir.parent_path() / "c.vtu"), Catch::Contains("not inside"));
  CHECK(readPvd(dir / "s.pvd").size() == 1);
  CHECK(series.size() == 1);
}

TEST_CASE("PVD series: frames recorded without a rewrite are in the next write", "[io][pvd]") {
  const auto dir = freshDir("pvd_record_only");
  {
    PvdSeries full(dir / "a.pvd");
    for (int k = 0; k < 3; ++k) full.add(0.1 * k, dir / fmt::format("f{}.vtu", k));
  }
  PvdSeries resumed(dir / "b.pvd");
  resumed.add(0.0, dir / "f0.vtu", false);
  resumed.add(0.1, dir / "f1.vtu", false);
  CHECK_FALSE(std::filesystem::exists(dir / "b.pvd"));  // nothing written yet
  CHECK(resumed.size() == 2);
  resumed.add(0.2, dir / "f2.vtu");
  CHECK(readFile(dir / "b.pvd") == readFile(dir / "a.pvd"));
}
