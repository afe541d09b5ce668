#pragma once
// Helpers that declare one parameter each in a Teuchos valid-parameter list: its name,
// type, default, unit or range, and one sentence of documentation. Modules build their
// valid_parameters() from these, so that every key a user can write is documented and
// checked (see validate.hpp).
#include <Teuchos_ParameterList.hpp>

#include <limits>
#include <string>
#include <vector>

namespace ispg::params {

constexpr double kInf = std::numeric_limits<double>::infinity();

void add_real(Teuchos::ParameterList& list, const std::string& name, double default_value,
              const std::string& unit, const std::string& doc, double min = -kInf, double max = kInf);
void add_integer(Teuchos::ParameterList& list, const std::string& name, int default_value,
                 const std::string& doc, int min = std::numeric_limits<int>::min(),
                 int max = std::numeric_limits<int>::max());
void add_boolean(Teuchos::ParameterList& list, const std::string& name, bool default_value,
                 const std::string& doc);
void add_text(Teuchos::ParameterList& list, const std::string& name,
              const std::string& default_value, const std::string& doc);
void add_choice(Teuchos::ParameterList& list, const std::string& name,
                const std::string& default_value, const std::vector<std::string>& choices,
                const std::string& doc);
/// A file path; relative paths are taken from the case file's folder and must exist
/// (an empty default means "none").
void add_file(Teuchos::ParameterList& list, const std::string& name,
              const std::string& default_value, const std::string& doc);
void add_real_array(Teuchos::ParameterList& list, const std::string& name,
                    const std::vector<double>& default_value, const std::string& unit,
                    const std::string& doc, int size = -1, double min = -kInf, double max = kInf);
void add_text_array(Teuchos::ParameterList& list, const std::string& name,
                    const std::vector<std::string>& default_value, const std::string& doc,
                    const std::vector<std::string>& choices = {});
/// A section of declared keys; returns it so the caller declares its keys. An optional
/// section is left out (not filled with defaults) when the input does not give it; its
/// presence then means something (for example, a physics module that is switched on).
Teuchos::ParameterList& add_section(Teuchos::ParameterList& list, const std::string& name,
                                    const std::string& doc, bool optional = false);
/// A section whose keys belong to a library that validates them itself (MueLu, Ifpack2).
void add_open_section(Teuchos::ParameterList& list, const std::string& name, const std::string& doc);
/// A section of user-named sections (for example scene blocks); returns the template
/// that every named section is validated against. Without fill_defaults the entries are
/// only checked, so their consumer can tell what the user gave from what it defaults to.
Teuchos::ParameterList& add_named_sections(Teuchos::ParameterList& list, const std::string& name,
                                           const std::string& doc, bool fill_defaults = true);
/// The name under which add_named_sections stores its template.
inline const char* kTemplateName = "<name>";

}  // namespace ispg::params
