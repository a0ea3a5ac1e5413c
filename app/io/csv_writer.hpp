// Per-step diagnostics as CSV: one header line of column names, then one row of numbers per
// step.
//
// Rows are formatted with fmt into a reused buffer and written out at most every
// `flushEveryRows` rows or `flushEverySeconds` of wall time, and at close(), so a run that is
// killed loses at most that much and a script tailing the file sees whole rows. Doubles are
// written in the shortest form that reads back to the same double (bit-exact round trip,
// e.g. 0.1, 1e-05, 0.30000000000000004); NaN as "nan", infinities as "inf" / "-inf", which
// strtod, numpy and pandas all read back.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

namespace fipsph::io {

class CsvWriter {
 public:
  struct Options {
    std::size_t flushEveryRows = 100;  // rows
    double flushEverySeconds = 5.0;    // [s] wall time since the last flush
    // Continue an existing file (a resumed run): its header must be these columns; its rows
    // are kept and counted, new rows are appended.
    bool append = false;
  };

  // Creates (truncates) `file` and writes the header. Throws std::invalid_argument for no
  // columns, an empty or repeated name, or a name with a comma, quote or line break;
  // std::runtime_error naming the file if it cannot be opened.
  CsvWriter(std::filesystem::path file, std::vector<std::string> columns);
  CsvWriter(std::filesystem::path file, std::vector<std::string> columns, Options options);
  ~CsvWriter();  // close(); errors are swallowed there, call close() to see them

  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Appends the next value of the current row (bool as 0/1). Throws std::invalid_argument if
  // the row already has a value for every column.
  template <class T>
    requires std::is_arithmetic_v<T>
  CsvWriter& add(T value) {
    if constexpr (std::is_floating_point_v<T>) {
      addDouble(static_cast<double>(value));
    } else if constexpr (std::is_same_v<T, bool>) {
      addSigned(value ? 1 : 0);
    } else if constexpr (std::is_signed_v<T>) {
      addSigned(static_cast<std::int64_t>(value));
    } else {
      addUnsigned(static_cast<std::uint64_t>(value));
    }
    return *this;
  }

  // Ends the row. Throws std::invalid_argument (and drops the partial row) if it does not
  // have one value per column.
  void endRow();

  // A whole row at once: row(step, t, dt, energy, ...).
  template <class... T>
  void row(T... values) {
    (add(values), ...);
    endRow();
  }

  // Writes buffered rows to the file now. Throws std::runtime_error on an I/O error.
  void flush();
  // Flushes and closes; later add()/endRow() throw std::logic_error. Idempotent.
  void close();

  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] std::size_t rows() const { return rows_; }  // complete rows so far
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  void beginValue();
  void addDouble(double v);
  void addSigned(std::int64_t v);
  void addUnsigned(std::uint64_t v);

  std::filesystem::path file_;
  std::vector<std::string> columns_;
  Options options_;
  std::FILE* out_ = nullptr;
  fmt::memory_buffer buffer_;      // rows not yet written
  std::size_t rowStart_ = 0;       // buffer_ offset of the current row
  std::size_t valuesInRow_ = 0;
  std::size_t rows_ = 0;
  std::size_t rowsBuffered_ = 0;
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace fipsph::io
