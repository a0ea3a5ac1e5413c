#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "app/io/csv_writer.hpp"
#include "io_test_dir.hpp"

using fipsph::io::CsvWriter;
using namespace fipsph::io::test;

namespace {

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(file));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("CSV: doubles and nan/inf and integers read back exactly", "[io][csv]") {
  const auto dir = freshDir("csv_roundtrip");
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      0.1 + 0.2,
                                      -0.0,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::lowest(),
                                      123456789012345678.0,
                                      std::numeric_limits<double>::quiet_NaN(),
                                      -std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity()};
  {
    CsvWriter csv(dir / "d.csv", {"step", "value", "count", "flag", "small"});
    for (std::size_t i = 0; i < values.size(); ++i) {
      csv.row(static_cast<std::int64_t>(i) - 3, values[i], std::numeric_limits<std::uint64_t>::max(),
              i % 2 == 0, static_cast<float>(0.25));
    }
    csv.add(std::numeric_limits<std::int64_t>::min())
        .add(2.0)
        .add(std::numeric_limits<std::int64_t>::max())
        .add(false)
        .add(0);
    csv.endRow();
    CHECK(csv.rows() == values.size() + 1);
    csv.close();
  }

  const auto rows = readCsv(dir / "d.csv");
  REQUIRE(rows.size() == values.size() + 2);
  CHECK(rows[0] == std::vector<std::string>{"step", "value", "count", "flag", "small"});
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto& r = rows[i + 1];
    REQUIRE(r.size() == 5);
    CHECK(std::strtoll(r[0].c_str(), nullptr, 10) == static_cast<long long>(i) - 3);
    const double back = std::strtod(r[1].c_str(), nullptr);
    if (std::isnan(values[i])) {
      CHECK(r[1] == "nan");  // whatever its sign bit
    } else {
      CHECK(std::bit_cast<std::uint64_t>(back) == std::bit_cast<std::uint64_t>(values[i]));
    }
    CHECK(r[2] == "18446744073709551615");
    CHECK(r[3] == (i % 2 == 0 ? "1" : "0"));
    CHECK(r[4] == "0.25");
  }
  CHECK(rows[values.size() - 1 + 1][1] == "-inf");
  CHECK(rows[values.size() + 1] ==
        std::vector<std::string>{"-9223372036854775808", "2", "9223372036854775807", "0", "0"});
}

TEST_CASE("CSV: rows reach the file every N rows and at close", "[io][csv]") {
  const auto dir = freshDir("csv_flush");
  const auto file = dir / "d.csv";
  CsvWriter csv(file, {"a", "b"}, {.flushEveryRows = 3, .flushEverySeconds = 1e9});
  CHECK(readFile(file) == "a,b\n");  // the header is written at once
  csv.row(1, 2.5);
  csv.row(2, 3.5);
  CHECK(readFile(file) == "a,b\n");
  csv.row(3, 4.5);
  CHECK(readFile(file) == "a,b\n1,2.5\n2,3.5\n3,4.5\n");
  csv.row(4, 5.5);
  csv.add(5);  // a partial row is never written
  csv.flush();
  CHECK(readFile(file) == "a,b\n1,2.5\n2,3.5\n3,4.5\n4,5.5\n");
  csv.add(6.5);
  csv.endRow();
  csv.close();
  CHECK(readFile(file) == "a,b\n1,2.5\n2,3.5\n3,4.5\n4,5.5\n5,6.5\n");
  CHECK_THROWS_AS(csv.add(1), std::logic_error);
}

TEST_CASE("CSV: flushEverySeconds = 0 writes every row", "[io][csv]") {
  const auto dir = freshDir("csv_flush_time");
  CsvWriter csv(dir / "d.csv", {"t"}, {.flushEveryRows = 1000, .flushEverySeconds = 0.0});
  csv.row(0.5);
  CHECK(readFile(dir / "d.csv") == "t\n0.5\n");
}

TEST_CASE("CSV: wrong row lengths and bad column names are rejected by name", "[io][csv]") {
  const auto dir = freshDir("csv_errors");
  CsvWriter csv(dir / "d.csv", {"step", "energy", "volume_error"});
  csv.add(1).add(2.0);
  CHECK_THROWS_WITH(csv.endRow(), Catch::Contains("2 values") && Catch::Contains("'volume_error'"));
  csv.row(1, 2.0, 3.0);  // the bad row was dropped: this one starts clean
  csv.add(1).add(2).add(3);
  CHECK_THROWS_WITH(csv.add(4), Catch::Contains("more values than the 3 columns"));
  csv.endRow();
  csv.close();
  CHECK(readFile(dir / "d.csv") == "step,energy,volume_error\n1,2,3\n1,2,3\n");

  CHECK_THROWS_WITH(CsvWriter(dir / "e.csv", {"a", "b,c"}), Catch::Contains("'b,c'"));
  CHECK_THROWS_WITH(CsvWriter(dir / "e.csv", {"a", "a"}), Catch::Contains("'a' is used twice"));
  CHECK_THROWS_WITH(CsvWriter(dir / "e.csv", {}), Catch::Contains("no columns"));
  CHECK_THROWS_WITH(CsvWriter(dir / "nope" / "e.csv", {"a"}), Catch::Contains("nope/e.csv"));
}

TEST_CASE("CSV: append continues a file with the same columns and refuses other columns", "[io][csv]") {
  const auto dir = freshDir("csv_append");
  const auto file = dir / "d.csv";
  {
    CsvWriter csv(file, {"step", "t"});
    csv.row(1, 0.1);
    csv.row(2, 0.2);
  }
  CsvWriter::Options append;
  append.append = true;
  {
    CsvWriter csv(file, {"step", "t"}, append);
    CHECK(csv.rows() == 2);  // the rows already there are counted
    csv.row(3, 0.30000000000000004);
  }
  CHECK(readFile(file) == "step,t\n1,0.1\n2,0.2\n3,0.30000000000000004\n");
  const std::string before = readFile(file);
  CHECK_THROWS_WITH(CsvWriter(file, {"step", "time"}, append),
                    Catch::Contains("cannot continue it: its header is not the run's columns"));
  CHECK(readFile(file) == before);  // a refused append leaves the file as it was
  CHECK_THROWS_WITH(CsvWriter(dir / "missing.csv", {"step"}, append), Catch::Contains("cannot open"));
}
