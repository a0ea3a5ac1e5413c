#include "app/io/vtu_writer.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "app/io/atomic_file.hpp"
#include "app/io/xml_escape.hpp"

namespace fipsph::io {
namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "VTK files need a plain little- or big-endian byte order");
constexpr const char* kByteOrder =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

// Points interleaved per chunk of 65536 x 3 doubles = 1.5 MiB: large enough that the kernel
// copies big spans per write() call (docs/output.md, "Cost of a frame"), small enough to reuse.
constexpr std::size_t kChunkPoints = 65536;
constexpr std::uint8_t kVtkVertex = 1;  // VTK cell type id of a single point

}  // namespace

void VtuWriter::setPoints(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) {
    throw std::invalid_argument(fmt::format(
        "VTU points: x has {} values but y has {}; they must have one per particle", x.size(),
        y.size()));
  }
  x_ = x;
  y_ = y;
  hasPoints_ = true;
}

VtuWriter::Array& VtuWriter::nextSlot(std::string_view name, Type type, int components,
                                      const void* data, std::size_t size) {
  if (count_ == arrays_.size()) arrays_.emplace_back();
  Array& a = arrays_[count_++];
  a.name.assign(name.data(), name.size());  // reuses the slot's capacity
  a.type = type;
  a.components = components;
  a.data = data;
  a.dataY = nullptr;
  a.size = size;
  return a;
}

void VtuWriter::addScalar(std::string_view name, std::span<const double> values) {
  nextSlot(name, Type::Float64, 1, values.data(), values.size());
}
void VtuWriter::addScalar(std::string_view name, std::span<const std::int32_t> values) {
  nextSlot(name, Type::Int32, 1, values.data(), values.size());
}
void VtuWriter::addScalar(std::string_view name, std::span<const std::int64_t> values) {
  nextSlot(name, Type::Int64, 1, values.data(), values.size());
}
void VtuWriter::addScalar(std::string_view name, std::span<const std::uint8_t> values) {
  nextSlot(name, Type::UInt8, 1, values.data(), values.size());
}

void VtuWriter::addVector(std::string_view name, std::span<const double> vx,
                          std::span<const double> vy) {
  if (vx.size() != vy.size()) {
    throw std::invalid_argument(fmt::format(
        "VTU array '{}': x component has {} values but y component has {}", name, vx.size(),
        vy.size()));
  }
  nextSlot(name, Type::Float64, 3, vx.data(), vx.size()).dataY = vy.data();
}

void VtuWriter::setTime(double time) {
  time_ = time;
  hasTime_ = true;
}

void VtuWriter::validate(const std::filesystem::path& file) const {
  if (!hasPoints_) {
    throw std::invalid_argument(
        fmt::format("VTU frame '{}': setPoints() was not called", file.string()));
  }
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < count_; ++i) {
    const Array& a = arrays_[i];
    if (a.name.empty()) {
      throw std::invalid_argument(
          fmt::format("VTU frame '{}': point array {} has an empty name", file.string(), i));
    }
    if (a.size != n) {
      throw std::invalid_argument(fmt::format(
          "VTU frame '{}': point array '{}' has {} values, the frame has {} points (one per point "
          "required)",
          file.string(), a.name, a.size, n));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (arrays_[j].name == a.name) {
        throw std::invalid_argument(fmt::format(
            "VTU frame '{}': point array name '{}' is used twice", file.string(), a.name));
      }
    }
  }
}

void VtuWriter::prepareCells(std::size_t n) {
  if (n == cellsFor_) return;
  cells64_ = n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  if (cells64_) {
    connectivity64_.resize(n);
    offsets64_.resize(n);
    std::iota(connectivity64_.begin(), connectivity64_.end(), std::int64_t{0});
    std::iota(offsets64_.begin(), offsets64_.end(), std::int64_t{1});
    connectivity32_ = {};
    offsets32_ = {};
  } else {
    connectivity32_.resize(n);
    offsets32_.resize(n);
    std::iota(connectivity32_.begin(), connectivity32_.end(), std::int32_t{0});
    std::iota(offsets32_.begin(), offsets32_.end(), std::int32_t{1});
    connectivity64_ = {};
    offsets64_ = {};
  }
  types_.assign(n, kVtkVertex);
  cellsFor_ = n;
}

const char* VtuWriter::typeName(Type t) {
  switch (t) {
    case Type::Float64: return "Float64";
    case Type::Int32: return "Int32";
    case Type::Int64: return "Int64";
    case Type::UInt8: return "UInt8";
  }
  return "?";
}

std::size_t VtuWriter::typeSize(Type t) {
  switch (t) {
    case Type::Float64: return 8;
    case Type::Int32: return 4;
    case Type::Int64: return 8;
    case Type::UInt8: return 1;
  }
  return 0;
}

std::size_t VtuWriter::write(const std::filesystem::path& file) {
  // Forget this frame's arrays whatever happens: the views must not outlive the call.
  struct Reset {
    VtuWriter& w;
    ~Reset() {
      w.count_ = 0;
      w.hasPoints_ = false;
      w.hasTime_ = false;
      w.x_ = {};
      w.y_ = {};
    }
  } reset{*this};

  validate(file);
  const std::size_t n = x_.size();
  prepareCells(n);
  formatHeader(n);
  AtomicFile f(file);
  f.write(header_.data(), header_.size());
  writeBlocks(f, n);
  f.write(std::string_view("\n  </AppendedData>\n</VTKFile>\n"));
  f.commit();
  return f.bytesWritten();
}

// The XML header into header_. Offsets count from the byte after '_' and include each block's
// UInt64 size.
void VtuWriter::formatHeader(std::size_t n) {
  auto out = std::back_inserter(header_);
  header_.clear();
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" "
                 "header_type=\"UInt64\">\n"
                 "  <UnstructuredGrid>\n",
                 kByteOrder);
  if (hasTime_) {
    // Shortest representation that reads back to the same double.
    fmt::format_to(out,
                   "    <FieldData>\n"
                   "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                   "format=\"ascii\">{}</DataArray>\n"
                   "    </FieldData>\n",
                   time_);
  }
  fmt::format_to(out, "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);

  std::uint64_t offset = 0;
  auto tag = [&](std::string_view name, Type type, int components) {
    header_.append(std::string_view("        <DataArray type=\""));
    header_.append(std::string_view(typeName(type)));
    header_.append(std::string_view("\" Name=\""));
    appendXmlEscaped(header_, name);
    fmt::format_to(out, "\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
                   components, offset);
    offset += sizeof(std::uint64_t) + n * static_cast<std::size_t>(components) * typeSize(type);
  };
  header_.append(std::string_view("      <PointData>\n"));
  for (std::size_t i = 0; i < count_; ++i) tag(arrays_[i].name, arrays_[i].type, arrays_[i].components);
  header_.append(std::string_view("      </PointData>\n      <Points>\n"));
  tag("Points", Type::Float64, 3);
  header_.append(std::string_view("      </Points>\n      <Cells>\n"));
  const Type cellType = cells64_ ? Type::Int64 : Type::Int32;
  tag("connectivity", cellType, 1);
  tag("offsets", cellType, 1);
  tag("types", Type::UInt8, 1);
  header_.append(std::string_view("      </Cells>\n"
                                  "    </Piece>\n"
                                  "  </UnstructuredGrid>\n"
                                  "  <AppendedData encoding=\"raw\">\n"
                                  "   _"));
}

// The binary blocks, in the order of the header's offsets.
void VtuWriter::writeBlocks(AtomicFile& f, std::size_t n) {
  auto block = [&](const void* data, std::size_t bytes) {
    const std::uint64_t size = bytes;
    f.write(&size, sizeof size);
    f.write(data, bytes);
  };
  for (std::size_t i = 0; i < count_; ++i) {
    const Array& a = arrays_[i];
    if (a.components == 3) {
      writeInterleaved(f, n, static_cast<const double*>(a.data), a.dataY);
    } else {
      block(a.data, n * typeSize(a.type));
    }
  }
  writeInterleaved(f, n, x_.data(), y_.data());
  if (cells64_) {
    block(connectivity64_.data(), n * sizeof(std::int64_t));
    block(offsets64_.data(), n * sizeof(std::int64_t));
  } else {
    block(connectivity32_.data(), n * sizeof(std::int32_t));
    block(offsets32_.data(), n * sizeof(std::int32_t));
  }
  block(types_.data(), n);
}

// A 3-component block (a, b, 0) per point, written in chunks through chunk_.
void VtuWriter::writeInterleaved(AtomicFile& f, std::size_t n, const double* a, const double* b) {
  const std::uint64_t size = n * 3 * sizeof(double);
  f.write(&size, sizeof size);
  chunk_.resize(3 * std::min(n, kChunkPoints));
  for (std::size_t start = 0; start < n; start += kChunkPoints) {
    const std::size_t m = std::min(kChunkPoints, n - start);
    double* c = chunk_.data();
    for (std::size_t i = 0; i < m; ++i) {
      c[3 * i] = a[start + i];
      c[3 * i + 1] = b[start + i];
      c[3 * i + 2] = 0.0;
    }
    f.write(c, 3 * m * sizeof(double));
  }
}

}  // namespace fipsph::io
