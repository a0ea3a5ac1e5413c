// The options a treatment reads from `interface.options`: a struct whose member initialisers
// are the defaults (written once), and a table of typed fields, each bound to one member:
// key, allowed words (or a finite number > 0), one-line doc. readOptions checks a scene's
// options against the table (unknown key, wrong type, value not allowed; each message names
// the field, the value, what is allowed and where in the scene file it was written) and
// fills the struct; the model-option table of docs/scene-reference.md is generated from the
// same fields (strategies/registry.hpp, modelOptionsMarkdown; a unit test fails when the page
// is stale). The scene's own fields work the same way (core/scene/scene_fields.hpp).
//
//   struct MyOptions { Link link = Link::Harmonic; double stiffness = 1000.0; };
//   const std::vector<OptionField<MyOptions>>& fields() {
//     static const std::vector<OptionField<MyOptions>> f{
//         choiceOption("link", &MyOptions::link, {{Link::Harmonic, "harmonic"}, {Link::Series, "series"}}, "..."),
//         positiveOption("stiffness", &MyOptions::stiffness, "..."),
//     };
//     return f;
//   }
//   MyModel(const ParamList& given) : options_(readOptions(kName, fields(), given)) {}
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solvers/param_tree.hpp"

namespace fipsph {

// One option as the docs table shows it (type-erased, for the registry).
struct OptionDoc {
  std::string key;
  std::vector<std::string> choices;  // allowed words; empty: a finite number > 0
  std::string defaultText;           // as a scene writes it, or a phrase when it depends
  std::string doc;                   // one line: what the choices mean
};

// One option of the options struct O, bound to a member.
template <class O>
struct OptionField {
  OptionDoc docs;  // key, choices, doc; docs.defaultText only where the default depends
  // earlier names of choices, still read with a deprecation note on stderr: {old, new}
  std::vector<std::pair<std::string, std::string>> renamed = {};
  std::function<void(const std::string& word, O&)> setWord = {};  // a choice
  std::function<void(double value, O&)> setNumber = {};          // a number
  std::function<std::string(const O&)> write = {};               // the value as a scene writes it
};

namespace options_detail {
// The messages shared by every options struct (model_options.cpp).
void refuseUnknownKeys(std::string_view model, const std::vector<std::string>& keys, const ParamList& given);
// The given word (a renamed one mapped to its new name); throws for a value not allowed.
std::string readWord(std::string_view model, const ParamEntry& e, const std::vector<std::string>& choices,
                     const std::vector<std::pair<std::string, std::string>>& renamed);
// The given number; throws unless finite and > 0.
double readPositive(const ParamEntry& e, const std::string& doc);
// The shortest text that reads back to v, with a '.' or an exponent (1000.0, 0.5, 1e-07).
std::string numberText(double v);
[[noreturn]] void unknownWord(const std::string& key, const std::string& word);
}  // namespace options_detail

// A choice among words, bound to an enum (or any comparable) member.
template <class O, class E>
OptionField<O> choiceOption(std::string key, E O::*member, std::vector<std::pair<E, std::string>> names,
                            std::string doc, std::string defaultText = {},
                            std::vector<std::pair<std::string, std::string>> renamed = {}) {
  OptionField<O> f;
  for (const auto& [value, word] : names) f.docs.choices.push_back(word);
  f.docs.key = key;
  f.docs.doc = std::move(doc);
  f.docs.defaultText = std::move(defaultText);
  f.renamed = std::move(renamed);
  f.setWord = [member, names, key](const std::string& word, O& o) {
    for (const auto& [value, w] : names)
      if (w == word) {
        o.*member = value;
        return;
      }
    options_detail::unknownWord(key, word);
  };
  f.write = [member, names](const O& o) {
    for (const auto& [value, w] : names)
      if (o.*member == value) return w;
    return std::string();
  };
  return f;
}

// on / off, bound to a bool member.
template <class O>
OptionField<O> switchOption(std::string key, bool O::*member, std::string doc) {
  return choiceOption<O, bool>(std::move(key), member, {{true, "on"}, {false, "off"}}, std::move(doc));
}

// A finite number > 0, bound to a double member.
template <class O>
OptionField<O> positiveOption(std::string key, double O::*member, std::string doc) {
  OptionField<O> f;
  f.docs.key = std::move(key);
  f.docs.doc = std::move(doc);
  f.setNumber = [member](double v, O& o) { o.*member = v; };
  f.write = [member](const O& o) { return options_detail::numberText(o.*member); };
  return f;
}

// The struct with the given options over its defaults (O{}); throws std::invalid_argument for
// an unknown key or a value the field does not allow.
template <class O>
O readOptions(std::string_view model, const std::vector<OptionField<O>>& fields, const ParamList& given) {
  std::vector<std::string> keys;
  for (const OptionField<O>& f : fields) keys.push_back(f.docs.key);
  options_detail::refuseUnknownKeys(model, keys, given);
  O o{};
  for (const OptionField<O>& f : fields) {
    const ParamEntry* e = given.find(f.docs.key);
    if (!e) continue;
    if (f.setWord)
      f.setWord(options_detail::readWord(model, *e, f.docs.choices, f.renamed), o);
    else if (f.setNumber)
      f.setNumber(options_detail::readPositive(*e, f.docs.doc), o);
    else
      throw std::logic_error("interface.options." + f.docs.key + " of " + std::string(model) + " has no setter");
  }
  return o;
}

// The value of option `key` as a scene writes it (for messages).
template <class O>
std::string optionText(const std::vector<OptionField<O>>& fields, const std::string& key, const O& o) {
  for (const OptionField<O>& f : fields)
    if (f.docs.key == key) return f.write(o);
  throw std::logic_error("option '" + key + "' is not declared");
}

// The docs rows of a table of fields, the defaults read from O{}.
template <class O>
std::vector<OptionDoc> optionDocs(const std::vector<OptionField<O>>& fields) {
  std::vector<OptionDoc> rows;
  const O defaults{};
  for (const OptionField<O>& f : fields) {
    OptionDoc d = f.docs;
    if (d.defaultText.empty()) d.defaultText = f.write(defaults);
    rows.push_back(std::move(d));
  }
  return rows;
}

}  // namespace fipsph
