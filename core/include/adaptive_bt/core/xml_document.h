#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adaptive_bt/core/basic_types.h"

namespace adaptive_bt
{
/// One XML element of a tree file, with where it came from. The loader reads XML into this
/// model, resolves <include>, runs expanders (macro elements such as an adaptive task), then
/// validates and instantiates; the same model is written back as BT.CPP-format XML.
struct XmlElement
{
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  /// Text content (kept for elements without children, e.g. a port description).
  std::string text;
  /// File the element was read from (shared by all elements of that file).
  std::shared_ptr<const std::string> file;
  int line = 0;

  const std::string* attribute(StringView name) const
  {
    for (const auto& a : attributes)
      if (a.first == name)
        return &a.second;
    return nullptr;
  }
  void setAttribute(const std::string& name, std::string value)
  {
    for (auto& a : attributes)
      if (a.first == name)
      {
        a.second = std::move(value);
        return;
      }
    attributes.emplace_back(name, std::move(value));
  }
  void removeAttribute(StringView name)
  {
    for (auto it = attributes.begin(); it != attributes.end(); ++it)
      if (it->first == name)
      {
        attributes.erase(it);
        return;
      }
  }
  const std::string& fileName() const
  {
    static const std::string none;
    return file ? *file : none;
  }
};

/// Parses XML text into elements. Throws LoadError with file and line on malformed XML.
XmlElement parseXml(const std::string& text, const std::string& file_name);

/// Writes an element tree as indented XML (attributes in their original order, escaped).
std::string writeXml(const XmlElement& root, int indent_spaces = 2);

}  // namespace adaptive_bt
