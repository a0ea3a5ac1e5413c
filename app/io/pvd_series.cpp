#include "app/io/pvd_series.hpp"

#include <bit>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "app/io/atomic_file.hpp"
#include "app/io/xml_escape.hpp"

namespace fipsph::io {

PvdSeries::PvdSeries(std::filesystem::path file)
    : file_(std::move(file)), dir_(std::filesystem::absolute(file_).lexically_normal().parent_path()) {}

void PvdSeries::add(double time, const std::filesystem::path& frameFile, bool rewrite) {
  if (!std::isfinite(time)) {
    throw std::invalid_argument(
        fmt::format("PVD series '{}': frame '{}' has time {}, a finite time is required",
                    file_.string(), frameFile.string(), time));
  }
  if (frames_ > 0 && time < lastTime_) {
    throw std::invalid_argument(fmt::format(
        "PVD series '{}': frame '{}' has time {} < {} of the previous frame; times must not "
        "decrease",
        file_.string(), frameFile.string(), time, lastTime_));
  }
  const std::filesystem::path rel =
      std::filesystem::absolute(frameFile).lexically_normal().lexically_relative(dir_);
  if (rel.empty() || *rel.begin() == "..") {
    throw std::invalid_argument(fmt::format(
        "PVD series '{}': frame '{}' is not inside the series' directory '{}'", file_.string(),
        frameFile.string(), dir_.string()));
  }

  const std::size_t before = entries_.size();  // to drop the line again if the write fails
  // Time: the shortest text that reads back as the same double.
  auto out = std::back_inserter(entries_);
  fmt::format_to(out, "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"", time);
  appendXmlEscaped(entries_, rel.generic_string());
  entries_.append(std::string_view("\"/>\n"));

  if (!rewrite) {
    ++frames_;
    lastTime_ = time;
    return;
  }
  document_.clear();
  fmt::format_to(std::back_inserter(document_),
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"{}\">\n"
                 "  <Collection>\n",
                 std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
  document_.append(entries_);
  document_.append(std::string_view("  </Collection>\n</VTKFile>\n"));
  try {
    writeFileAtomically(file_, std::string_view(document_.data(), document_.size()));
  } catch (...) {
    entries_.resize(before);
    throw;
  }

  ++frames_;
  lastTime_ = time;
}

}  // namespace fipsph::io
