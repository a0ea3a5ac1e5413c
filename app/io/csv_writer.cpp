#include "app/io/csv_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <utility>

namespace fipsph::io {

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<std::string> columns)
    : CsvWriter(std::move(file), std::move(columns), Options{}) {}

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<std::string> columns,
                     Options options)
    : file_(std::move(file)), columns_(std::move(columns)), options_(options) {
  if (columns_.empty()) {
    throw std::invalid_argument(
        fmt::format("CSV '{}': no columns given; at least one is required", file_.string()));
  }
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const std::string& c = columns_[i];
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument(fmt::format(
          "CSV '{}': column {} is named '{}'; names must be non-empty without comma, quote or "
          "line break",
          file_.string(), i, c));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (columns_[j] == c) {
        throw std::invalid_argument(
            fmt::format("CSV '{}': column name '{}' is used twice", file_.string(), c));
      }
    }
  }
  if (!(options_.flushEverySeconds >= 0.0)) {
    throw std::invalid_argument(fmt::format("CSV '{}': flushEverySeconds = {}, must be >= 0",
                                            file_.string(), options_.flushEverySeconds));
  }
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) header.push_back(',');
    header += columns_[i];
  }
  if (options_.append) {
    // a continued run: the file must carry these columns; its rows stay, new ones follow
    std::FILE* in = std::fopen(file_.c_str(), "rb");
    if (in == nullptr)
      throw std::runtime_error(fmt::format("CSV: cannot open '{}' to continue it: {}", file_.string(), std::strerror(errno)));
    std::string first;
    for (int c; (c = std::fgetc(in)) != EOF && c != '\n';) first.push_back(static_cast<char>(c));
    for (int c; (c = std::fgetc(in)) != EOF;) rows_ += c == '\n';
    std::fclose(in);
    if (first != header)
      throw std::invalid_argument(fmt::format("CSV '{}': cannot continue it: its header is not the run's columns", file_.string()));
    out_ = std::fopen(file_.c_str(), "ab");
  } else {
    out_ = std::fopen(file_.c_str(), "wb");
  }
  if (out_ == nullptr) {
    throw std::runtime_error(
        fmt::format("CSV: cannot open '{}': {}", file_.string(), std::strerror(errno)));
  }
  if (!options_.append) {
    buffer_.append(header);
    buffer_.push_back('\n');
  }
  rowStart_ = buffer_.size();
  flush();  // the header is there even if the run stops before its first row
}

CsvWriter::~CsvWriter() {
  try {
    close();
  } catch (...) {
    // a destructor must not throw; close() explicitly to get the error
  }
}

void CsvWriter::beginValue() {
  if (out_ == nullptr) {
    throw std::logic_error(fmt::format("CSV '{}': value added after close()", file_.string()));
  }
  if (valuesInRow_ == columns_.size()) {
    throw std::invalid_argument(fmt::format(
        "CSV '{}': row {} has more values than the {} columns (last column '{}')",
        file_.string(), rows_, columns_.size(), columns_.back()));
  }
  if (valuesInRow_ > 0) buffer_.push_back(',');
  ++valuesInRow_;
}

void CsvWriter::addDouble(double v) {
  beginValue();
  if (std::isnan(v)) {
    buffer_.append(std::string_view("nan"));  // also for a NaN with its sign bit set
  } else {
    fmt::format_to(std::back_inserter(buffer_), "{}", v);  // shortest round trip; inf, -inf
  }
}

void CsvWriter::addSigned(std::int64_t v) {
  beginValue();
  fmt::format_to(std::back_inserter(buffer_), "{}", v);
}

void CsvWriter::addUnsigned(std::uint64_t v) {
  beginValue();
  fmt::format_to(std::back_inserter(buffer_), "{}", v);
}

void CsvWriter::endRow() {
  if (out_ == nullptr) {
    throw std::logic_error(fmt::format("CSV '{}': endRow() after close()", file_.string()));
  }
  if (valuesInRow_ != columns_.size()) {
    const std::size_t got = valuesInRow_;
    buffer_.resize(rowStart_);
    valuesInRow_ = 0;
    throw std::invalid_argument(fmt::format(
        "CSV '{}': row {} has {} values, the header has {} columns (first missing: '{}'); "
        "the row is dropped",
        file_.string(), rows_, got, columns_.size(), columns_[got]));
  }
  buffer_.push_back('\n');
  rowStart_ = buffer_.size();
  valuesInRow_ = 0;
  ++rows_;
  ++rowsBuffered_;
  if (rowsBuffered_ >= options_.flushEveryRows ||
      std::chrono::duration<double>(std::chrono::steady_clock::now() - lastFlush_).count() >=
          options_.flushEverySeconds) {
    flush();
  }
}

void CsvWriter::flush() {
  if (out_ == nullptr) return;
  // Only whole rows leave the buffer; a row being built stays.
  const std::size_t complete = rowStart_;
  if (complete > 0 &&
      (std::fwrite(buffer_.data(), 1, complete, out_) != complete || std::fflush(out_) != 0)) {
    throw std::runtime_error(
        fmt::format("CSV: cannot write '{}': {}", file_.string(), std::strerror(errno)));
  }
  const std::size_t partial = buffer_.size() - complete;
  if (partial > 0) std::memmove(buffer_.data(), buffer_.data() + complete, partial);
  buffer_.resize(partial);
  rowStart_ = 0;
  rowsBuffered_ = 0;
  lastFlush_ = std::chrono::steady_clock::now();
}

void CsvWriter::close() {
  if (out_ == nullptr) return;
  std::exception_ptr error;
  try {
    flush();
  } catch (...) {
    error = std::current_exception();
  }
  std::FILE* f = std::exchange(out_, nullptr);
  if (std::fclose(f) != 0 && !error) {
    throw std::runtime_error(
        fmt::format("CSV: cannot close '{}': {}", file_.string(), std::strerror(errno)));
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace fipsph::io
