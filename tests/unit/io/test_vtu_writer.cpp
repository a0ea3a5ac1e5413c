#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "app/io/vtu_writer.hpp"
#include "io_test_dir.hpp"
#include "vtu_reader.hpp"

using fipsph::io::VtuWriter;
using namespace fipsph::io::test;

namespace {

enum class TestKind : std::uint8_t { A = 0, B = 1, C = 2 };

// Values that exercise every bit pattern class: signed zero, subnormals, extremes, NaN, inf.
double specialOrSmooth(std::size_t i) {
  constexpr double specials[] = {0.0,
                                 -0.0,
                                 std::numeric_limits<double>::denorm_min(),
                                 std::numeric_limits<double>::max(),
                                 -std::numeric_limits<double>::lowest(),
                                 std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 0.1,
                                 1.0 / 3.0};
  if (i < std::size(specials)) return specials[i];
  return std::sin(0.37 * static_cast<double>(i)) * 1e3;
}

template <class T>
bool sameBytes(const std::vector<T>& got, const std::vector<T>& expected) {
  return got.size() == expected.size() &&
         (got.empty() || std::memcmp(got.data(), expected.data(), got.size() * sizeof(T)) == 0);  // data() may be null
}

struct Frame {
  std::vector<double> x, y, p, u, v;
  std::vector<std::int64_t> gid;
  std::vector<std::int32_t> cell;
  std::vector<std::uint8_t> phase;
  std::vector<TestKind> kind;

  explicit Frame(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      x.push_back(0.001 * static_cast<double>(i) + 1e-17);
      y.push_back(-0.5 * static_cast<double>(i % 97) / 3.0);
      p.push_back(specialOrSmooth(i));
      u.push_back(std::cos(0.1 * static_cast<double>(i)));
      v.push_back(specialOrSmooth(n - 1 - i));
      gid.push_back(static_cast<std::int64_t>(i) * 4'000'000'007LL - (std::int64_t{1} << 62));
      cell.push_back(static_cast<std::int32_t>(i * 2654435761u) - 7);
      phase.push_back(static_cast<std::uint8_t>(i * 37 % 256));
      kind.push_back(static_cast<TestKind>(i % 3));
    }
  }

  void addTo(VtuWriter& w) const {
    w.setPoints(x, y);
    w.addScalar("p", p);
    w.addVector("velocity", u, v);
    w.addScalar("gid", gid);
    w.addScalar("cell", cell);
    w.addScalar("phase", phase);
    w.addScalar("kind", kind);
    w.addScalar("rho<&\"'>", p);  // a name that needs XML escaping
  }

  void check(const VtuFile& f) const {
    const std::size_t n = x.size();
    CHECK(f.root.at("type") == "UnstructuredGrid");
    CHECK(f.root.at("header_type") == "UInt64");
    CHECK(f.root.at("byte_order") ==
          (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian"));
    CHECK(f.piece.at("NumberOfPoints") == std::to_string(n));
    CHECK(f.piece.at("NumberOfCells") == std::to_string(n));
    CHECK(f.trailer == "\n  </AppendedData>\n</VTKFile>\n");

    std::vector<double> xyz, uvw;
    std::vector<std::uint8_t> kindBytes(n), types(n, 1);
    std::vector<std::int32_t> connectivity(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
      xyz.insert(xyz.end(), {x[i], y[i], 0.0});
      uvw.insert(uvw.end(), {u[i], v[i], 0.0});
      kindBytes[i] = static_cast<std::uint8_t>(kind[i]);
      connectivity[i] = static_cast<std::int32_t>(i);
      offsets[i] = static_cast<std::int32_t>(i + 1);
    }

    const auto& points = f.arrays.at(f.arrays.size() - 4);
    CHECK(points.section == "Points");
    CHECK(points.attrs.at("NumberOfComponents") == "3");
    CHECK(points.attrs.at("type") == "Float64");
    CHECK(sameBytes(decode<double>(points.payload), xyz));

    CHECK(f.array("PointData", "p").attrs.at("type") == "Float64");
    CHECK(sameBytes(decode<double>(f.array("PointData", "p").payload), p));
    CHECK(sameBytes(decode<double>(f.array("PointData", "rho<&\"'>").payload), p));
    CHECK(f.array("PointData", "velocity").attrs.at("NumberOfComponents") == "3");
    CHECK(sameBytes(decode<double>(f.array("PointData", "velocity").payload), uvw));
    CHECK(f.array("PointData", "gid").attrs.at("type") == "Int64");
    CHECK(sameBytes(decode<std::int64_t>(f.array("PointData", "gid").payload), gid));
    CHECK(f.array("PointData", "cell").attrs.at("type") == "Int32");
    CHECK(sameBytes(decode<std::int32_t>(f.array("PointData", "cell").payload), cell));
    CHECK(f.array("PointData", "phase").attrs.at("type") == "UInt8");
    CHECK(sameBytes(decode<std::uint8_t>(f.array("PointData", "phase").payload), phase));
    CHECK(f.array("PointData", "kind").attrs.at("type") == "UInt8");
    CHECK(sameBytes(decode<std::uint8_t>(f.array("PointData", "kind").payload), kindBytes));

    CHECK(sameBytes(decode<std::int32_t>(f.array("Cells", "connectivity").payload), connectivity));
    CHECK(sameBytes(decode<std::int32_t>(f.array("Cells", "offsets").payload), offsets));
    CHECK(sameBytes(decode<std::uint8_t>(f.array("Cells", "types").payload), types));
  }
};

}  // namespace

TEST_CASE("VTU frame: every array reads back bit-exactly and the offsets tile the block", "[io][vtu]") {
  const auto dir = freshDir("vtu_roundtrip");
  // 10000 points: more than two interleaving chunks of 4096, plus a remainder.
  const Frame frame(10000);
  VtuWriter w;
  frame.addTo(w);
  w.setTime(0.1 + 0.2);
  const std::size_t bytes = w.write(dir / "f.vtu");

  const std::string text = readFile(dir / "f.vtu");
  CHECK(bytes == text.size());
  CHECK_FALSE(std::filesystem::exists(dir / "f.vtu.tmp"));
  const VtuFile f = parseVtu(text);
  frame.check(f);
  // 7 point arrays + points + 3 cell arrays + TimeValue, in that order after the field data.
  REQUIRE(f.arrays.size() == 12);
  const VtuArray& time = f.arrays.front();
  CHECK(time.section == "FieldData");
  CHECK(time.attrs.at("Name") == "TimeValue");
  CHECK(std::strtod(time.payload.c_str(), nullptr) == 0.1 + 0.2);  // shortest round trip
}

TEST_CASE("VTU writer: reused across frames of different sizes including empty ones", "[io][vtu]") {
  const auto dir = freshDir("vtu_reuse");
  VtuWriter w;
  for (const std::size_t n : {5000u, 3u, 0u, 4097u}) {
    const Frame frame(n);
    frame.addTo(w);
    const auto file = dir / fmt::format("f{}.vtu", n);
    w.write(file);
    const VtuFile f = parseVtu(readFile(file));
    frame.check(f);
    CHECK(f.arrays.size() == 11);  // no TimeValue when setTime() was not called
  }
}

TEST_CASE("VTU writer: bad arrays are rejected by name and leave the previous file", "[io][vtu]") {
  const auto dir = freshDir("vtu_errors");
  const auto file = dir / "f.vtu";
  writeText(file, "previous");
  const std::vector<double> x(4, 1.0), y(4, 2.0), short3(3, 0.0);
  VtuWriter w;

  w.setPoints(x, y);
  w.addScalar("pressure", short3);
  CHECK_THROWS_WITH(w.write(file), Catch::Contains("'pressure' has 3 values") &&
                                       Catch::Contains("4 points"));
  w.setPoints(x, y);
  w.addScalar("p", x);
  w.addScalar("p", y);
  CHECK_THROWS_WITH(w.write(file), Catch::Contains("'p' is used twice"));
  w.addScalar("p", x);  // the failed frame was forgotten: no points now
  CHECK_THROWS_WITH(w.write(file), Catch::Contains("setPoints() was not called"));
  CHECK_THROWS_WITH(w.addVector("vel", x, short3), Catch::Contains("'vel'"));
  CHECK_THROWS_WITH(w.setPoints(x, short3), Catch::Contains("y has 3"));

  CHECK(readFile(file) == "previous");
  CHECK_FALSE(std::filesystem::exists(dir / "f.vtu.tmp"));

  // An unwritable destination names the file.
  w.setPoints(x, y);
  CHECK_THROWS_WITH(w.write(dir / "no-such-dir" / "f.vtu"), Catch::Contains("no-such-dir/f.vtu.tmp"));
}
