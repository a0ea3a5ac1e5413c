#include "core/state_archive.hpp"

#include <cstring>
#include <fmt/format.h>

namespace fipsph {

namespace {

const char* typeName(int t) {
  switch (t) {
    case 1: return "real";
    case 2: return "int64";
    case 3: return "int32";
    case 4: return "byte";
    case 5: return "text";
    default: return "unknown";
  }
}

std::size_t elementSize(int t) {
  switch (t) {
    case 1: case 2: return 8;
    case 3: return 4;
    case 4: case 5: return 1;
    default: return 0;
  }
}

void appendU64(std::string& s, std::uint64_t v) {
  char b[8];
  std::memcpy(b, &v, 8);
  s.append(b, 8);
}

template <class T>
void copyOut(const std::string& bytes, std::uint64_t count, std::vector<T>& out) {
  out.resize(static_cast<std::size_t>(count));
  if (count > 0) std::memcpy(out.data(), bytes.data(), bytes.size());
}

}  // namespace

void StateArchive::putRaw(const std::string& name, Type type, std::uint64_t count, const void* data,
                          std::size_t bytes) {
  Entry e{type, count, std::string()};
  if (bytes > 0) e.bytes.assign(static_cast<const char*>(data), bytes);
  entries_[name] = std::move(e);
}

void StateArchive::put(const std::string& name, std::span<const double> v) {
  putRaw(name, Type::Real, v.size(), v.data(), v.size_bytes());
}
void StateArchive::put(const std::string& name, std::span<const std::int64_t> v) {
  putRaw(name, Type::Int64, v.size(), v.data(), v.size_bytes());
}
void StateArchive::put(const std::string& name, std::span<const std::int32_t> v) {
  putRaw(name, Type::Int32, v.size(), v.data(), v.size_bytes());
}
void StateArchive::put(const std::string& name, std::span<const std::uint8_t> v) {
  putRaw(name, Type::Byte, v.size(), v.data(), v.size_bytes());
}
void StateArchive::putText(const std::string& name, std::string_view text) {
  putRaw(name, Type::Text, text.size(), text.data(), text.size());
}

const StateArchive::Entry& StateArchive::find(const std::string& name, Type type) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw StateError(fmt::format("checkpoint has no entry '{}'", name));
  if (it->second.type != type)
    throw StateError(fmt::format("checkpoint entry '{}' is {}, expected {}", name,
                                 typeName(static_cast<int>(it->second.type)), typeName(static_cast<int>(type))));
  return it->second;
}

void StateArchive::get(const std::string& name, std::vector<double>& out) const {
  const Entry& e = find(name, Type::Real);
  copyOut(e.bytes, e.count, out);
}
void StateArchive::get(const std::string& name, std::vector<std::int64_t>& out) const {
  const Entry& e = find(name, Type::Int64);
  copyOut(e.bytes, e.count, out);
}
void StateArchive::get(const std::string& name, std::vector<std::int32_t>& out) const {
  const Entry& e = find(name, Type::Int32);
  copyOut(e.bytes, e.count, out);
}
void StateArchive::get(const std::string& name, std::vector<std::uint8_t>& out) const {
  const Entry& e = find(name, Type::Byte);
  copyOut(e.bytes, e.count, out);
}
void StateArchive::get(const std::string& name, std::span<double> out) const {
  const Entry& e = find(name, Type::Real);
  if (e.count != out.size())
    throw StateError(fmt::format("checkpoint entry '{}' has {} values, the run has {}", name, e.count, out.size()));
  if (!out.empty()) std::memcpy(out.data(), e.bytes.data(), e.bytes.size());
}
double StateArchive::real(const std::string& name) const {
  const Entry& e = find(name, Type::Real);
  if (e.count != 1) throw StateError(fmt::format("checkpoint entry '{}' has {} values, expected 1", name, e.count));
  double v;
  std::memcpy(&v, e.bytes.data(), 8);
  return v;
}
std::int64_t StateArchive::integer(const std::string& name) const {
  const Entry& e = find(name, Type::Int64);
  if (e.count != 1) throw StateError(fmt::format("checkpoint entry '{}' has {} values, expected 1", name, e.count));
  std::int64_t v;
  std::memcpy(&v, e.bytes.data(), 8);
  return v;
}
std::string StateArchive::text(const std::string& name) const { return find(name, Type::Text).bytes; }

// entry: u64 name length, name, u8 type, u64 count, count * element size bytes
std::string StateArchive::serialize() const {
  std::string s;
  appendU64(s, entries_.size());
  for (const auto& [name, e] : entries_) {
    appendU64(s, name.size());
    s += name;
    s.push_back(static_cast<char>(e.type));
    appendU64(s, e.count);
    s += e.bytes;
  }
  return s;
}

StateArchive StateArchive::parse(std::string_view bytes, const std::string& source) {
  std::size_t pos = 0;
  const auto fail = [&](const std::string& why) -> StateError {
    return StateError(fmt::format("{}: not a readable checkpoint ({} at byte {})", source, why, pos));
  };
  const auto readU64 = [&]() {
    if (bytes.size() - pos < 8) throw fail("truncated");
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + pos, 8);
    pos += 8;
    return v;
  };
  StateArchive a;
  const std::uint64_t n = readU64();
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::uint64_t len = readU64();
    if (len > bytes.size() - pos) throw fail("truncated entry name");
    std::string name(bytes.substr(pos, len));
    pos += len;
    if (pos >= bytes.size()) throw fail("truncated entry");
    const int type = static_cast<unsigned char>(bytes[pos++]);
    const std::size_t size = elementSize(type);
    if (size == 0) throw fail(fmt::format("entry '{}' of unknown type {}", name, type));
    const std::uint64_t count = readU64();
    if (count > (bytes.size() - pos) / size) throw fail(fmt::format("entry '{}' truncated", name));
    Entry e{static_cast<Type>(type), count, std::string(bytes.substr(pos, count * size))};
    pos += count * size;
    a.entries_[std::move(name)] = std::move(e);
  }
  if (pos != bytes.size()) throw fail("trailing bytes");
  return a;
}

}  // namespace fipsph
