#pragma once
// What a declared parameter accepts. Every entry of a valid-parameter list carries one
// ParameterSpec as its Teuchos validator, so the same declaration drives input
// validation, defaults, `ispg describe` and `ispg --help`.
#include <Teuchos_ParameterEntry.hpp>
#include <Teuchos_ParameterEntryValidator.hpp>

#include <limits>
#include <string>
#include <vector>

namespace ispg::params {

enum class Kind {
  Real,          ///< double (an integer literal is accepted and converted)
  Integer,       ///< int
  Boolean,       ///< bool
  Text,          ///< free string
  Choice,        ///< string from a fixed list
  File,          ///< path of an existing file, relative to the case file's folder
  RealArray,     ///< [a, b, c] of doubles
  TextArray,     ///< [a, b] of strings (optionally from a fixed list)
  Section,       ///< a sublist whose keys are declared
  OpenSection,   ///< a sublist passed unvalidated to a library that checks its own keys
  NamedSections  ///< a sublist of user-named sublists, each validated against one template
};

class ParameterSpec : public Teuchos::ParameterEntryValidator {
 public:
  Kind kind = Kind::Real;
  std::string unit;                   ///< physical unit, or empty
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;   ///< Choice / TextArray
  int array_size = -1;                ///< fixed array length, or -1 for any
  bool optional = false;              ///< a section that is not filled in when absent
  bool fill_defaults = true;          ///< NamedSections: fill each entry's defaults

  const std::string getXMLTypeName() const override { return "ispg_parameter_spec"; }
  void printDoc(const std::string& doc, std::ostream& out) const override;
  ValidStringsList validStringValues() const override;
  /// Validation is done by params::validate(), which gives better messages; this
  /// override exists so that Teuchos' own validation stays consistent.
  void validate(const Teuchos::ParameterEntry&, const std::string&, const std::string&) const override {}

  /// Type name for messages and `describe` ("real", "integer", "choice", ...).
  std::string type_name() const;
  /// Range or choices in words, e.g. "> 0", "in [0, 1]", "one of: a, b"; empty if none.
  std::string constraint_text() const;
  bool has_range() const { return min > -std::numeric_limits<double>::infinity() ||
                                  max < std::numeric_limits<double>::infinity(); }
};

/// The spec attached to an entry of a valid list. Entries declared without the helpers
/// of declare.hpp (for example a library's own valid list) get one inferred from the
/// default's type; their sublists are passed through unvalidated.
ParameterSpec spec_of(const Teuchos::ParameterEntry& entry);

}  // namespace ispg::params
