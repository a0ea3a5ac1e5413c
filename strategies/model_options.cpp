#include "strategies/model_options.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>

namespace fipsph::options_detail {

namespace {

std::string shown(const ParamValue& v) {
  if (const auto* s = std::get_if<std::string>(&v.value)) return "'" + *s + "'";
  if (const auto* d = std::get_if<double>(&v.value)) return fmt::format("{}", *d);
  if (const auto* l = std::get_if<long long>(&v.value)) return fmt::format("{}", *l);
  if (const auto* b = std::get_if<bool>(&v.value)) return *b ? "true" : "false";
  return "a map";
}

std::string where(const ParamEntry& e) { return e.location.empty() ? std::string() : e.location + ": "; }

}  // namespace

void refuseUnknownKeys(std::string_view model, const std::vector<std::string>& keys, const ParamList& given) {
  for (const ParamEntry& e : given.entries)
    if (std::find(keys.begin(), keys.end(), e.key) == keys.end())
      throw std::invalid_argument(fmt::format(
          "{}interface.options.{}: unknown option of interface.model = {}; allowed: {}", where(e), e.key, model,
          keys.empty() ? std::string("none") : fmt::format("{}", fmt::join(keys, ", "))));
}

std::string readWord(std::string_view model, const ParamEntry& e, const std::vector<std::string>& choices,
                     const std::vector<std::pair<std::string, std::string>>& renamed) {
  if (const auto* s = std::get_if<std::string>(&e.value.value)) {
    if (std::find(choices.begin(), choices.end(), *s) != choices.end()) return *s;
    for (const auto& [old, now] : renamed) {
      if (*s != old) continue;
      static std::atomic<bool> told{false};  // once per process: ablations build many models
      if (!told.exchange(true))
        fmt::print(stderr, "note: interface.options.{} = {} is deprecated; it is now called {}\n", e.key, old, now);
      return now;
    }
  }
  throw std::invalid_argument(fmt::format("{}interface.options.{} = {}: must be one of {} (interface.model = {})",
                                          where(e), e.key, shown(e.value), fmt::join(choices, ", "), model));
}

double readPositive(const ParamEntry& e, const std::string& doc) {
  const auto* d = std::get_if<double>(&e.value.value);
  const auto* l = std::get_if<long long>(&e.value.value);
  const double v = d ? *d : l ? static_cast<double>(*l) : std::nan("");
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(fmt::format("{}interface.options.{} = {}: must be a finite number > 0 ({})", where(e),
                                            e.key, shown(e.value), doc));
  return v;
}

std::string numberText(double v) {
  std::string s = fmt::format("{}", v);
  if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

void unknownWord(const std::string& key, const std::string& word) {
  throw std::logic_error(fmt::format("interface.options.{}: '{}' passed the check but names no value", key, word));
}

}  // namespace fipsph::options_detail
