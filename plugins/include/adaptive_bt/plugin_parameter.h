#pragma once

#include <sstream>
#include <string>

namespace adaptive_bt
{
/// One parameter a plugin class accepts, as declared for tools (the Groot2 model of
/// `<AdaptiveTask>`'s plugin elements, `bt_run --models`). Declared in plugin_description.xml
/// (`<parameter name="" type="" default="">what it means</parameter>` in the class) or, for
/// those every plugin of a base reads, beside that base's reading code (Strategy::
/// commonParameters()). The plugin itself still reads its parameters with ParameterMap's
/// getters; a declaration only describes them.
struct PluginParameter
{
  std::string name;
  /// The value's C++ type as the engine names port types: "double", "int", "std::string",
  /// "std::vector<double>", ...
  std::string type;
  /// The value used when the parameter is absent, as text; empty when it has none (required,
  /// or computed from other parameters: the description says).
  std::string default_value;
  std::string description;
};

/// A default value as a parameter's text ("10", "0.05"), the way the getters read it back.
inline std::string parameterText(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace adaptive_bt
