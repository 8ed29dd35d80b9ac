#include "adaptive_bt/core/xml_document.h"

#include <tinyxml2.h>

namespace adaptive_bt
{
namespace
{
void convert(const tinyxml2::XMLElement* in, XmlElement& out, const std::shared_ptr<const std::string>& file, int depth)
{
  // A tree deeper than this is not a behaviour tree anyone wrote by hand; refuse it rather
  // than risk the stack (the fuzzer finds such inputs).
  if (depth > 1000)
    throw LoadError(*file, in->GetLineNum(), "XML nested deeper than 1000 elements");
  out.tag = in->Name();
  out.file = file;
  out.line = in->GetLineNum();
  for (const tinyxml2::XMLAttribute* a = in->FirstAttribute(); a; a = a->Next())
    out.attributes.emplace_back(a->Name(), a->Value());
  for (const tinyxml2::XMLElement* c = in->FirstChildElement(); c; c = c->NextSiblingElement())
  {
    out.children.emplace_back();
    convert(c, out.children.back(), file, depth + 1);
  }
  if (out.children.empty() && in->GetText())
    out.text = in->GetText();
}

void escapeInto(std::string& out, const std::string& text)
{
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
}

void writeElement(std::string& out, const XmlElement& e, int depth, int indent)
{
  out.append(size_t(depth * indent), ' ');
  out += '<';
  out += e.tag;
  for (const auto& [name, value] : e.attributes)
  {
    out += ' ';
    out += name;
    out += "=\"";
    escapeInto(out, value);
    out += '"';
  }
  if (e.children.empty())
  {
    if (e.text.empty())
    {
      out += "/>\n";
      return;
    }
    out += '>';
    escapeInto(out, e.text);
    out += "</";
    out += e.tag;
    out += ">\n";
    return;
  }
  out += ">\n";
  for (const auto& c : e.children)
    writeElement(out, c, depth + 1, indent);
  out.append(size_t(depth * indent), ' ');
  out += "</";
  out += e.tag;
  out += ">\n";
}
}  // namespace

XmlElement parseXml(const std::string& text, const std::string& file_name)
{
  auto file = std::make_shared<const std::string>(file_name);
  tinyxml2::XMLDocument doc(true, tinyxml2::COLLAPSE_WHITESPACE);
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
  {
    std::string msg = doc.ErrorStr() ? doc.ErrorStr() : "malformed XML";
    // tinyxml2 prefixes its own "Error=... ErrorID=... Line number=N: "; keep the useful part.
    const size_t pos = msg.find(": ");
    if (msg.rfind("Error=", 0) == 0 && pos != std::string::npos)
      msg = msg.substr(pos + 2);
    throw LoadError(file_name, doc.ErrorLineNum(), "malformed XML: " + msg);
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root)
    throw LoadError(file_name, 1, "the document has no root element; expected <root BTCPP_format=\"4\">");
  XmlElement out;
  convert(root, out, file, 0);
  return out;
}

std::string writeXml(const XmlElement& root, int indent_spaces)
{
  std::string out;
  writeElement(out, root, 0, indent_spaces);
  return out;
}

}  // namespace adaptive_bt
