// The engine's XML reader against tinyxml2, the parser BehaviorTree.CPP reads trees with: on
// every XML file of the repository and on inputs chosen for the corners of the format, both
// must give the same elements (tags, lines, attributes in order, text).
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "adaptive_bt/core/xml_document.h"

using namespace adaptive_bt;
namespace fs = std::filesystem;

namespace
{
/// What the engine used to build from tinyxml2's document: the same model, so the two can be
/// compared field by field.
XmlElement fromTinyXml(const tinyxml2::XMLElement& in)
{
  XmlElement out;
  out.tag = in.Name();
  out.line = in.GetLineNum();
  for (const tinyxml2::XMLAttribute* a = in.FirstAttribute(); a; a = a->Next())
    out.attributes.emplace_back(a->Name(), a->Value());
  for (const tinyxml2::XMLElement* c = in.FirstChildElement(); c; c = c->NextSiblingElement())
    out.children.push_back(fromTinyXml(*c));
  if (out.children.empty() && in.GetText())
    out.text = in.GetText();
  return out;
}

/// Empty when equal, else where the first difference is.
std::string difference(const XmlElement& ours, const XmlElement& theirs, const std::string& path = "")
{
  const std::string here = path + "/" + theirs.tag;
  if (ours.tag != theirs.tag)
    return here + ": tag <" + ours.tag + "> instead of <" + theirs.tag + ">";
  if (ours.line != theirs.line)
    return here + ": line " + std::to_string(ours.line) + " instead of " + std::to_string(theirs.line);
  if (ours.attributes != theirs.attributes)
    return here + ": the attributes differ";
  if (ours.text != theirs.text)
    return here + ": text [" + ours.text + "] instead of [" + theirs.text + "]";
  if (ours.children.size() != theirs.children.size())
    return here + ": " + std::to_string(ours.children.size()) + " children instead of " +
           std::to_string(theirs.children.size());
  for (size_t i = 0; i < ours.children.size(); ++i)
  {
    const std::string d = difference(ours.children[i], theirs.children[i], here);
    if (!d.empty())
      return d;
  }
  return "";
}

void expectSameAsTinyXml(const std::string& text, const std::string& name)
{
  SCOPED_TRACE(name);
  tinyxml2::XMLDocument doc(true, tinyxml2::COLLAPSE_WHITESPACE);
  ASSERT_EQ(doc.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  ASSERT_NE(doc.RootElement(), nullptr);
  XmlElement ours;
  ASSERT_NO_THROW(ours = parseXml(text, name));
  EXPECT_EQ(difference(ours, fromTinyXml(*doc.RootElement())), "");
}

std::string read(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(XmlReader, ReadsEveryXmlFileOfTheRepositoryAsTinyXmlDoes)
{
  size_t files = 0;
  for (const char* dir : { "trees", "test", "launch", "config" })
  {
    const fs::path root = fs::path(ABT_SOURCE_DIR) / dir;
    if (!fs::exists(root))
      continue;
    for (const auto& entry : fs::recursive_directory_iterator(root))
    {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".xml" || ext == ".launch"))
      {
        expectSameAsTinyXml(read(entry.path()), entry.path().string());
        ++files;
      }
    }
  }
  for (const char* file : { "package.xml", "plugin_description.xml" })
  {
    expectSameAsTinyXml(read(fs::path(ABT_SOURCE_DIR) / file), file);
    ++files;
  }
  // The shared benchmark trees sit beside the repository on the development machines, not in
  // a fresh clone (CI): read them when they are there.
  if (fs::is_directory(ABT_BENCH_TREES_DIR))
    for (const auto& entry : fs::directory_iterator(ABT_BENCH_TREES_DIR))
    {
      expectSameAsTinyXml(read(entry.path()), entry.path().string());
      ++files;
    }
  EXPECT_GT(files, 30u);
}

TEST(XmlReader, CornersOfTheFormatReadAsTinyXmlDoes)
{
  const char* const inputs[] = {
    // Entities and character references.
    R"(<a v="&lt;&gt;&amp;&quot;&apos; &#65;&#x42;&#xe9;&#x1F600;&#128512;&#9;&#10;"/>)",
    // A '&' that starts no entity is literal. (After a decoded entity in the same value,
    // tinyxml2 writes stale bytes in its place, a bug no tree can rely on; loader_test states
    // the literal reading for that case.)
    R"(<a v="a && b & c &unknown; &amp" w="x && y &lt; z"/>)",
    // Raw '<', '>' and '&&' in a value, as BT.CPP scripts write them; single quotes.
    R"(<a code="x < 3 && y > 2" w='say "hi"' v = "spaced" />)",
    // Line ends in values and text, CR LF and lone CR.
    "<a v=\"one\r\ntwo\rthree\">\r\n<b>x\r\ny</b>\r\n</a>\r\n",
    // Text: collapsed, kept only as the first child node of an element without children.
    "<a>\n  <b>  two \n\t words  </b><c><!-- c -->text</c><d>x<e/>y</d><f>&#32;&#32;</f><g> &lt;b&gt; </g></a>",
    // CDATA (not collapsed), comments, processing instructions, a DOCTYPE, a byte order mark.
    "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<?pi x?>\n<!DOCTYPE a>\n<!-- x -->\n<a><![CDATA[ keep  <this> ]]></a>\n",
    "<a><b><!DOCTYPE x>text</b><c><!-- one --><!-- two -->text</c></a>",
    "<a><b><![CDATA[ first ]]>then text</b><c>text<![CDATA[ then cdata ]]></c></a>",
    // Names with every allowed character, UTF-8 in names and values, an empty value.
    "<ns:a_b-c.d e.f-g_h:i=\"1\" x=\"\"><\xC3\xA9l\xC3\xA9ment v=\"\xE2\x82\xAC\"/></ns:a_b-c.d>",
    // Whitespace inside tags, closing tags with space before '>'.
    "<a\n  x=\"1\"\n  y=\"2\"\n></a >",
    // Attributes without space between them (tinyxml2 accepts it, so BT.CPP trees may have it).
    R"(<a x="1"y="2"/>)",
    // Deep and wide.
    "<a><b><c><d><e><f><g><h/></g></f></e></d></c></b><i/><j/><k/><l/><m/><n/><o/><p/><q/></a>",
  };
  for (const char* text : inputs)
    expectSameAsTinyXml(text, text);
}
