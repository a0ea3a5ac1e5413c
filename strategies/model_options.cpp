#include "strategies/model_options.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <stdexcept>

namespace fipsph {

namespace {

std::string keysOf(const std::vector<ModelOption>& declared) {
  std::vector<std::string> keys;
  for (const ModelOption& o : declared) keys.push_back(o.key);
  return keys.empty() ? std::string("none") : fmt::format("{}", fmt::join(keys, ", "));
}

std::string shown(const ParamValue& v) {
  if (const auto* s = std::get_if<std::string>(&v.value)) return "'" + *s + "'";
  if (const auto* d = std::get_if<double>(&v.value)) return fmt::format("{}", *d);
  if (const auto* l = std::get_if<long long>(&v.value)) return fmt::format("{}", *l);
  if (const auto* b = std::get_if<bool>(&v.value)) return *b ? "true" : "false";
  return "a map";
}

}  // namespace

ModelOptions::ModelOptions(std::string_view model, const std::vector<ModelOption>& declared,
                           const ParamList& given)
    : model_(model), declared_(declared), options_(given) {
  for (const ParamEntry& e : given.entries) {
    const bool known = std::any_of(declared.begin(), declared.end(),
                                   [&](const ModelOption& o) { return o.key == e.key; });
    if (!known)
      throw std::invalid_argument(fmt::format(
          "{}interface.options.{}: unknown option of interface.model = {}; allowed: {}",
          e.location.empty() ? "" : e.location + ": ", e.key, model_, keysOf(declared)));
  }
}

const ModelOption& ModelOptions::declaration(const std::string& key) const {
  for (const ModelOption& o : declared_)
    if (o.key == key) return o;
  throw std::logic_error("model option '" + key + "' read but not declared by " + model_);
}

std::string ModelOptions::where(const std::string& key) const {
  const ParamEntry* e = options_.find(key);
  return e && !e->location.empty() ? e->location + ": " : std::string();
}

std::string ModelOptions::choice(const std::string& key, const std::string& fallback) const {
  const ModelOption& o = declaration(key);
  const ParamEntry* e = options_.find(key);
  if (!e) return fallback;
  const auto* s = std::get_if<std::string>(&e->value.value);
  if (s) {
    if (std::find(o.choices.begin(), o.choices.end(), *s) != o.choices.end()) return *s;
    for (const auto& [old, now] : o.renamed) {
      if (*s != old) continue;
      static std::atomic<bool> told{false};  // once per process: ablations build many models
      if (!told.exchange(true))
        fmt::print(stderr, "note: interface.options.{} = {} is deprecated; it is now called {}\n", key, old, now);
      return now;
    }
  }
  throw std::invalid_argument(fmt::format("{}interface.options.{} = {}: must be one of {} (interface.model = {})",
                                          where(key), key, shown(e->value), fmt::join(o.choices, ", "), model_));
}

std::string ModelOptions::choice(const std::string& key) const {
  const ModelOption& o = declaration(key);
  if (std::find(o.choices.begin(), o.choices.end(), o.defaultValue) == o.choices.end())
    throw std::logic_error(fmt::format("interface.options.{} of {}: its declared default '{}' is not one of its "
                                       "choices; the model must give the default",
                                       key, model_, o.defaultValue));
  return choice(key, o.defaultValue);
}

double ModelOptions::positive(const std::string& key) const {
  const ModelOption& o = declaration(key);
  std::size_t used = 0;
  double value = std::nan("");
  try {
    value = std::stod(o.defaultValue, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != o.defaultValue.size() || !(value > 0.0) || !std::isfinite(value))
    throw std::logic_error(fmt::format("interface.options.{} of {}: its declared default '{}' is not a number > 0; "
                                       "the model must give the default",
                                       key, model_, o.defaultValue));
  return positive(key, value);
}

double ModelOptions::positive(const std::string& key, double fallback) const {
  const ModelOption& o = declaration(key);
  const ParamEntry* e = options_.find(key);
  if (!e) return fallback;
  const auto* d = std::get_if<double>(&e->value.value);
  const auto* l = std::get_if<long long>(&e->value.value);
  const double v = d ? *d : l ? static_cast<double>(*l) : std::nan("");
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(fmt::format("{}interface.options.{} = {}: must be a finite number > 0 ({})",
                                            where(key), key, shown(e->value), o.doc));
  return v;
}

}  // namespace fipsph
