// A minimal treatment with options, as a researcher adds one: this one file plus one line in
// the table of strategies/registry.cpp (treatmentEntry<T>(name, summary)). It is plain multiphase's continuum with its own options struct: the
// member initialisers are the defaults, the fields bind each option to a member, and the
// docs table and every message come from them (strategies/model_options.hpp).
#pragma once

#include "strategies/continuum_model.hpp"
#include "strategies/model_options.hpp"

namespace fipsph::example {

struct ExampleOptions {
  InterfaceCoefficient link = InterfaceCoefficient::InterfaceAware;
  double relaxation = 0.5;  // [-]
  bool verbose = false;
};

class ExampleTreatment final : public ContinuumModel {
 public:
  static const std::vector<OptionField<ExampleOptions>>& optionFields() {
    using O = ExampleOptions;
    static const std::vector<OptionField<O>> fields{
        interfaceCoefficientOption(&O::link, "the link across an interface"),
        positiveOption("relaxation", &O::relaxation, "a number the example only stores"),
        switchOption("verbose", &O::verbose, "a switch the example only stores"),
    };
    return fields;
  }
  static constexpr std::string_view kName = "example";
  explicit ExampleTreatment(const ParamList& given) : ExampleTreatment(readOptions(kName, optionFields(), given)) {}
  [[nodiscard]] std::string_view name() const override { return kName; }
  void checkScene(const Scene&) const override {}
  [[nodiscard]] const ExampleOptions& options() const { return exampleOptions_; }
  // what the continuum the example builds on was given
  [[nodiscard]] const ContinuumOptions& continuumOptions() const { return options_; }

 private:
  explicit ExampleTreatment(const ExampleOptions& o) : ContinuumModel(continuumOf(o)), exampleOptions_(o) {}
  static ContinuumOptions continuumOf(const ExampleOptions& o) {
    ContinuumOptions c;
    c.interfaceCoefficient = o.link;
    return c;
  }
  ExampleOptions exampleOptions_;
};

}  // namespace fipsph::example
