// Named arrays that hold the state a run continues from (a checkpoint, docs/output.md).
//
// Each part of a run (the stepper, the interface model, the solver, the references, the run
// loop) puts the members a later step reads under its own prefix ("stepper.x", "model.slot_guess")
// and gets them back by the same name; a missing name, a wrong type or a wrong length is an
// error that names the entry. Doubles are stored bit for bit, so a resumed run continues
// bit-identically. serialize() / parse() turn an archive into bytes and back (the file,
// its header and checksum are app/run/checkpoint.cpp's).
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fipsph {

// A checkpoint that cannot be read or does not fit the run it is restored into.
class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  void put(const std::string& name, std::span<const double> values);
  void put(const std::string& name, std::span<const std::int64_t> values);
  void put(const std::string& name, std::span<const std::int32_t> values);
  void put(const std::string& name, std::span<const std::uint8_t> values);
  void put(const std::string& name, double value) { put(name, std::span<const double>(&value, 1)); }
  void put(const std::string& name, std::int64_t value) { put(name, std::span<const std::int64_t>(&value, 1)); }
  void putText(const std::string& name, std::string_view text);

  // The arrays back, resized to the stored length. Throw StateError naming the entry when it
  // is missing or of another type; the span overloads also when the length differs.
  void get(const std::string& name, std::vector<double>& out) const;
  void get(const std::string& name, std::vector<std::int64_t>& out) const;
  void get(const std::string& name, std::vector<std::int32_t>& out) const;
  void get(const std::string& name, std::vector<std::uint8_t>& out) const;
  void get(const std::string& name, std::span<double> out) const;
  [[nodiscard]] double real(const std::string& name) const;
  [[nodiscard]] std::int64_t integer(const std::string& name) const;
  [[nodiscard]] std::string text(const std::string& name) const;
  [[nodiscard]] bool has(const std::string& name) const { return entries_.count(name) != 0; }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

  // Every entry, in name order: name, type tag, count, bytes.
  [[nodiscard]] std::string serialize() const;
  // Throws StateError naming `source` when the bytes are not a serialized archive.
  [[nodiscard]] static StateArchive parse(std::string_view bytes, const std::string& source);

 private:
  enum class Type : std::uint8_t { Real = 1, Int64 = 2, Int32 = 3, Byte = 4, Text = 5 };
  struct Entry {
    Type type;
    std::uint64_t count;
    std::string bytes;
  };
  void putRaw(const std::string& name, Type type, std::uint64_t count, const void* data, std::size_t bytes);
  const Entry& find(const std::string& name, Type type) const;
  std::map<std::string, Entry> entries_;
};

}  // namespace fipsph
