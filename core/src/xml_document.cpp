#include "adaptive_bt/core/xml_document.h"

#include <algorithm>
#include <cstring>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
namespace
{
// Deeper documents are refused before anything recurses over them (expansion, validation,
// instantiation and the destructor all do). tinyxml2, which read the files before, stopped at
// about the same depth, so no tree that loaded before is refused now.
constexpr int kMaxElementDepth = 100;

bool isXmlSpace(char c)
{
  return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
// Names as tinyxml2 reads them (a superset of XML names: any byte >= 0x80 is allowed, so
// UTF-8 names pass). Looked up in a table: names are most of what a tree file holds.
struct NameCharTable
{
  bool start[256] = {};
  bool part[256] = {};
};
constexpr NameCharTable makeNameCharTable()
{
  NameCharTable t;
  for (int c = 0; c < 256; ++c)
  {
    t.start[c] = c >= 0x80 || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
    t.part[c] = t.start[c] || (c >= '0' && c <= '9') || c == '.' || c == '-';
  }
  return t;
}
constexpr NameCharTable kNameChars = makeNameCharTable();

bool isNameStart(char c)
{
  return kNameChars.start[static_cast<unsigned char>(c)];
}
bool isNameChar(char c)
{
  return kNameChars.part[static_cast<unsigned char>(c)];
}
bool isXmlChar(unsigned long code)
{
  return code == 0x9 || code == 0xA || code == 0xD || (code >= 0x20 && code <= 0xD7FF) ||
         (code >= 0xE000 && code <= 0xFFFD) || (code >= 0x10000 && code <= 0x10FFFF);
}
void appendUtf8(std::string& out, unsigned long code)
{
  if (code < 0x80)
  {
    out += char(code);
  }
  else if (code < 0x800)
  {
    out += char(0xC0 | (code >> 6));
    out += char(0x80 | (code & 0x3F));
  }
  else if (code < 0x10000)
  {
    out += char(0xE0 | (code >> 12));
    out += char(0x80 | ((code >> 6) & 0x3F));
    out += char(0x80 | (code & 0x3F));
  }
  else
  {
    out += char(0xF0 | (code >> 18));
    out += char(0x80 | ((code >> 12) & 0x3F));
    out += char(0x80 | ((code >> 6) & 0x3F));
    out += char(0x80 | (code & 0x3F));
  }
}

/// One character of the input for a message (a control character shows as its code).
std::string shownChar(char c)
{
  if (static_cast<unsigned char>(c) < 0x20)
    return "\\x" + std::string(1, "0123456789abcdef"[(c >> 4) & 0xF]) + "0123456789abcdef"[c & 0xF];
  return std::string(1, c);
}

/// A short, printable excerpt of the input for a message.
std::string excerpt(const char* p, const char* end, size_t max_chars = 20)
{
  std::string out;
  for (; p < end && out.size() < max_chars && *p != '\n' && *p != '\r'; ++p)
    out += (static_cast<unsigned char>(*p) < 0x20) ? ' ' : *p;
  if (p < end && *p != '\n' && *p != '\r')
    out += "...";
  return out;
}

/// Reads XML text straight into XmlElements in one pass. It accepts what tinyxml2 (the parser
/// BehaviorTree.CPP uses) accepts in attribute values and text, so every tree that loads in
/// BT.CPP reads the same here: '<', '>' and a '&' that starts no known entity are taken
/// literally; the five predefined entities and character references are decoded; line ends
/// become "\n"; text is whitespace-collapsed. It refuses, in plain words, what is malformed:
/// unclosed and mismatched elements, broken attributes, bad character references, anything
/// but comments after the root element, an empty document.
class XmlReader
{
public:
  XmlReader(const std::string& text, const std::string& file_name)
      : p_(text.data()), end_(text.data() + text.size()), file_name_(file_name)
  {
  }

  XmlElement read()
  {
    file_ = std::make_shared<const std::string>(file_name_);
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0)
      p_ += 3;  // UTF-8 byte order mark
    XmlElement root;
    int root_line = 0;
    int root_closed_line = 0;
    while (true)
    {
      skipSpace();
      if (p_ == end_)
        break;
      if (*p_ != '<')
      {
        if (stack_.empty())
          failOutsideRoot(root_line, root_closed_line, "text '" + excerpt(p_, end_) + "'");
        readText();
        continue;
      }
      if (startsWith("<!--"))
      {
        skipComment();  // not a child node for the text rule: tinyxml2's GetText() skips comments
        continue;
      }
      if (startsWith("<![CDATA["))
      {
        if (stack_.empty())
          failOutsideRoot(root_line, root_closed_line, "a CDATA section");
        readCData();
        continue;
      }
      if (startsWith("<?"))
      {
        skipPast("?>", "the processing instruction (such as <?xml ...?>)", "'?>'");
        noteChildNode();
        continue;
      }
      if (startsWith("<!"))
      {
        skipPast(">", "the declaration '" + excerpt(p_, end_) + "'", "'>'");
        noteChildNode();
        continue;
      }
      if (startsWith("</"))
      {
        readEndTag();
        if (stack_.empty())
          root_closed_line = line_;
        continue;
      }
      // A start tag.
      const int line = line_;
      if (stack_.empty())
      {
        if (root_line > 0)
          failOutsideRoot(root_line, root_closed_line, "element <" + peekName() + ">");
        root_line = line;
        readStartTag(root, line);
        if (stack_.empty())
          root_closed_line = line_;  // <root/>
      }
      else
      {
        Open& parent = stack_.back();
        parent.had_child_node = true;
        parent.element->text.clear();  // an element with children keeps no text (as before)
        // Collected apart and moved into the parent once it closes, into a vector of the right
        // size: growing the parent's vector child by child reallocates it and moves every
        // child so far each time. The open element stays the last of its level's vector until
        // it closes, so the pointer kept on stack_ stays valid.
        const size_t depth = stack_.size() - 1;
        if (pending_children_.size() <= depth + 1)
          pending_children_.resize(depth + 2);
        std::vector<XmlElement>& siblings = pending_children_[depth];
        siblings.emplace_back();
        readStartTag(siblings.back(), line);
      }
    }
    if (!stack_.empty())
    {
      const Open& innermost = stack_.back();
      fail(innermost.line, "element <" + innermost.element->tag + "> opened at line " + std::to_string(innermost.line) +
                               " is never closed; the document ends before its </" + innermost.element->tag + ">");
    }
    if (root_line == 0)
      fail(1, "the document is empty (no element); expected <root BTCPP_format=\"4\">");
    return root;
  }

private:
  struct Open
  {
    XmlElement* element;
    int line;
    bool had_child_node;  // text is kept only when it is the element's first child node
  };

  [[noreturn]] void fail(int line, const std::string& message) const
  {
    throw LoadError(file_name_, line, "malformed XML: " + message);
  }

  [[noreturn]] void failOutsideRoot(int root_line, int root_closed_line, const std::string& what) const
  {
    if (root_line == 0)
      fail(line_, what + " at line " + std::to_string(line_) +
                      " comes before the root element; a document starts with its root element, e.g. <root "
                      "BTCPP_format=\"4\">");
    fail(line_, what + " at line " + std::to_string(line_) + " comes after the root element (opened at line " +
                    std::to_string(root_line) + ", closed at line " + std::to_string(root_closed_line) +
                    "); a document has exactly one root element and only comments may follow it");
  }

  bool startsWith(const char* literal) const
  {
    const size_t n = std::strlen(literal);
    return size_t(end_ - p_) >= n && std::memcmp(p_, literal, n) == 0;
  }

  void skipSpace()
  {
    while (p_ != end_ && isXmlSpace(*p_))
    {
      if (*p_ == '\n')
        ++line_;
      ++p_;
    }
  }

  /// Advances past the next `terminator`, counting lines; fails naming `what` if there is none.
  void skipPast(const char* terminator, const std::string& what, const char* expected)
  {
    const int start_line = line_;
    const size_t n = std::strlen(terminator);
    for (const char* q = p_; size_t(end_ - q) >= n; ++q)
    {
      if (*q == '\n')
        ++line_;
      else if (*q == terminator[0] && std::memcmp(q, terminator, n) == 0)
      {
        p_ = q + n;
        return;
      }
    }
    line_ = start_line;
    fail(start_line, what + " opened at line " + std::to_string(start_line) + " is never closed; expected " + expected);
  }

  void skipComment()
  {
    p_ += 4;
    const int start_line = line_;
    for (const char* q = p_; end_ - q >= 3; ++q)
    {
      if (*q == '\n')
        ++line_;
      else if (q[0] == '-' && q[1] == '-' && q[2] == '>')
      {
        p_ = q + 3;
        return;
      }
    }
    fail(start_line, "the comment opened at line " + std::to_string(start_line) + " is never closed; expected '-->'");
  }

  void noteChildNode()
  {
    if (!stack_.empty())
      stack_.back().had_child_node = true;
  }

  std::string peekName() const
  {
    const char* q = p_ + 1;
    while (q != end_ && isNameChar(*q))
      ++q;
    return std::string(p_ + 1, q);
  }

  /// Reads a name at p_. `what` and `tag` say what it names, for the message when there is none.
  StringView readName(const char* what, const std::string* tag = nullptr)
  {
    const char* start = p_;
    if (p_ == end_ || !isNameStart(*p_))
    {
      std::string context = what;
      if (tag)
        context += " <" + *tag + ">";
      if (p_ == end_)
        fail(line_, context + " at line " + std::to_string(line_) + ": the document ends where a name was expected");
      fail(line_, context + " at line " + std::to_string(line_) + ": '" + shownChar(*p_) +
                      "' cannot start a name; names start with a letter, '_' or ':'");
    }
    while (p_ != end_ && isNameChar(*p_))
      ++p_;
    return StringView(start, size_t(p_ - start));
  }

  void readStartTag(XmlElement& element, int line)
  {
    if (int(stack_.size()) >= kMaxElementDepth)
      fail(line, "elements are nested more than " + std::to_string(kMaxElementDepth) + " deep at line " +
                     std::to_string(line) + "; no behavior tree is that deep");
    ++p_;  // '<'
    if (p_ != end_ && isXmlSpace(*p_))
      fail(line, "'<' at line " + std::to_string(line) +
                     " is followed by a space; an element name must follow '<' directly (write &lt; for a "
                     "literal '<' in text)");
    const StringView name = readName("the tag opened by '<'");
    element.tag.assign(name.data(), name.size());
    element.file = file_;
    element.line = line;
    suspect_value_line_ = 0;
    try
    {
      while (true)
      {
        skipSpace();
        if (p_ == end_)
          fail(line, "the start tag <" + element.tag + "> at line " + std::to_string(line) +
                         " is never closed; expected '>' or '/>'");
        if (*p_ == '>')
        {
          ++p_;
          stack_.push_back({ &element, line, false });
          return;
        }
        if (*p_ == '/')
        {
          if (p_ + 1 == end_ || p_[1] != '>')
            fail(line_, "in the start tag <" + element.tag + "> at line " + std::to_string(line_) +
                            ": '/' must be followed by '>' to end an empty element");
          p_ += 2;
          return;
        }
        if (*p_ == '<')
          fail(line, "the start tag <" + element.tag + "> at line " + std::to_string(line) +
                         " is never closed: '<' at line " + std::to_string(line_) + " comes before its '>' or '/>'");
        if (!isNameStart(*p_))
          fail(line_, "unexpected '" + shownChar(*p_) + "' in the start tag <" + element.tag + "> at line " +
                          std::to_string(line_) + "; expected an attribute (name=\"value\"), '>' or '/>'");
        readAttribute(element);
      }
    }
    catch (const LoadError& error)
    {
      // A missing closing quote swallows markup into a value and the error surfaces later in
      // the tag: name the value that looks like the cause.
      if (suspect_value_line_ == 0)
        throw;
      throw LoadError(error.file(), error.line(),
                      error.detail() + "; the value of attribute '" + suspect_value_name_ + "' opened at line " +
                          std::to_string(suspect_value_line_) +
                          " runs across lines and contains '<': is its closing quote missing?");
    }
  }

  void readAttribute(XmlElement& element)
  {
    const StringView name = readName("an attribute of", &element.tag);
    // Built only for a message: this runs once per attribute of every tree loaded.
    const auto where = [&]
    { return "attribute '" + std::string(name) + "' of <" + element.tag + "> at line " + std::to_string(line_); };
    for (const auto& a : element.attributes)
      if (a.first == name)
        fail(line_, where() + " is given twice");
    skipSpace();
    if (p_ == end_ || *p_ != '=')
      fail(line_, where() + " has no value; expected " + std::string(name) + "=\"...\"");
    ++p_;
    skipSpace();
    if (p_ == end_ || (*p_ != '"' && *p_ != '\''))
    {
      const char* word_end = p_;
      while (word_end != end_ && !isXmlSpace(*word_end) && *word_end != '>' && *word_end != '/' && *word_end != '<')
        ++word_end;
      fail(line_, "the value of " + where() + " is not in quotes; expected " + std::string(name) + "=\"" +
                      std::string(p_, word_end) + "\"");
    }
    const char quote = *p_++;
    const int value_line = line_;
    const char* start = p_;
    const char* close = static_cast<const char*>(std::memchr(p_, quote, size_t(end_ - p_)));
    if (!close)
      fail(value_line, "the value of " + where() + " has no closing " + quote + " (the document ends first)");
    element.attributes.emplace_back(std::string(name), std::string());
    std::string& value = element.attributes.back().second;
    decode(start, close, value, false);
    p_ = close + 1;
    if (line_ != value_line && suspect_value_line_ == 0 && value.find('<') != std::string::npos)
    {
      suspect_value_line_ = value_line;
      suspect_value_name_ = std::string(name);
    }
  }

  void readEndTag()
  {
    const int line = line_;
    p_ += 2;
    const StringView name = readName("the closing tag opened by '</'");
    skipSpace();
    if (p_ == end_ || *p_ != '>')
      fail(line,
           "the closing tag </" + std::string(name) + "> at line " + std::to_string(line) + " is not closed by '>'");
    ++p_;
    if (stack_.empty())
      fail(line, "the closing tag </" + std::string(name) + "> at line " + std::to_string(line) +
                     " has no matching opening tag");
    const Open& top = stack_.back();
    if (top.element->tag != name)
    {
      for (size_t i = stack_.size() - 1; i-- > 0;)
        if (stack_[i].element->tag == name)
          fail(top.line, "element <" + top.element->tag + "> opened at line " + std::to_string(top.line) +
                             " is never closed: </" + std::string(name) + "> at line " + std::to_string(line) +
                             " closes <" + std::string(name) + "> (opened at line " + std::to_string(stack_[i].line) +
                             ") first");
      fail(line, "the closing tag </" + std::string(name) + "> at line " + std::to_string(line) +
                     " does not match the open element <" + top.element->tag + "> (opened at line " +
                     std::to_string(top.line) + ")");
    }
    adoptPendingChildren();
    stack_.pop_back();
  }

  /// Moves the children collected for the innermost open element into it.
  void adoptPendingChildren()
  {
    const size_t depth = stack_.size() - 1;
    if (depth >= pending_children_.size())
      return;
    std::vector<XmlElement>& children = pending_children_[depth];
    if (children.empty())
      return;
    std::vector<XmlElement>& into = stack_.back().element->children;
    into.reserve(children.size());
    for (XmlElement& c : children)
      into.push_back(std::move(c));
    children.clear();  // keeps its capacity for the next element at this depth
  }

  void readText()
  {
    Open& open = stack_.back();
    const char* start = p_;
    const char* lt = static_cast<const char*>(std::memchr(p_, '<', size_t(end_ - p_)));
    const char* stop = lt ? lt : end_;
    std::string decoded;
    decode(start, stop, decoded, true);
    if (!open.had_child_node)
      open.element->text = collapseSpace(decoded);
    open.had_child_node = true;
    p_ = stop;
  }

  void readCData()
  {
    Open& open = stack_.back();
    const int start_line = line_;
    p_ += 9;
    const char* start = p_;
    for (const char* q = p_; end_ - q >= 3; ++q)
    {
      if (*q == '\n')
        ++line_;
      else if (q[0] == ']' && q[1] == ']' && q[2] == '>')
      {
        if (!open.had_child_node)
        {
          std::string value;
          normalizeLineEnds(start, q, value);
          open.element->text = std::move(value);
        }
        open.had_child_node = true;
        p_ = q + 3;
        return;
      }
    }
    fail(start_line,
         "the CDATA section opened at line " + std::to_string(start_line) + " is never closed; expected ']]>'");
  }

  static void normalizeLineEnds(const char* p, const char* end, std::string& out)
  {
    out.reserve(size_t(end - p));
    for (; p < end; ++p)
    {
      if (*p == '\r')
      {
        out += '\n';
        if (p + 1 < end && p[1] == '\n')
          ++p;
      }
      else
      {
        out += *p;
      }
    }
  }

  static std::string collapseSpace(const std::string& text)
  {
    std::string out;
    out.reserve(text.size());
    bool pending_space = false;
    for (char c : text)
    {
      if (isXmlSpace(c))
      {
        pending_space = !out.empty();
        continue;
      }
      if (pending_space)
        out += ' ';
      pending_space = false;
      out += c;
    }
    return out;
  }

  /// Decodes [p, end) into `out`: line ends, the five entities and character references.
  /// Counts the lines it passes. A NUL byte or a malformed character reference is an error.
  void decode(const char* p, const char* end, std::string& out, bool is_text)
  {
    const char* run = p;
    auto flush = [&](const char* upto) { out.append(run, size_t(upto - run)); };
    while (p < end)
    {
      const char c = *p;
      if (c == '\n')
      {
        ++line_;
        ++p;
        continue;
      }
      if (c == '\r')
      {
        flush(p);
        out += '\n';
        p += (p + 1 < end && p[1] == '\n') ? 2 : 1;
        if (p[-1] == '\n')
          ++line_;
        run = p;
        continue;
      }
      if (c == '\0')
        fail(line_, std::string("a NUL byte at line ") + std::to_string(line_) + " in " +
                        (is_text ? "text" : "an attribute value") + "; a tree file is text");
      if (c != '&')
      {
        ++p;
        continue;
      }
      flush(p);
      p = decodeReference(p, end, out);
      run = p;
    }
    flush(p);
  }

  /// At a '&': appends what it stands for and returns the position after it.
  const char* decodeReference(const char* p, const char* end, std::string& out) const
  {
    struct Entity
    {
      const char* name;
      size_t length;
      char value;
    };
    static const Entity kEntities[] = {
      { "amp;", 4, '&' }, { "lt;", 3, '<' }, { "gt;", 3, '>' }, { "quot;", 5, '"' }, { "apos;", 5, '\'' },
    };
    if (p + 1 < end && p[1] == '#')
    {
      const char* q = p + 2;
      const bool hex = q < end && *q == 'x';
      if (hex)
        ++q;
      const char* digits = q;
      unsigned long code = 0;
      bool too_large = false;
      for (; q < end; ++q)
      {
        int d = -1;
        if (*q >= '0' && *q <= '9')
          d = *q - '0';
        else if (hex && *q >= 'a' && *q <= 'f')
          d = *q - 'a' + 10;
        else if (hex && *q >= 'A' && *q <= 'F')
          d = *q - 'A' + 10;
        if (d < 0)
          break;
        code = code * (hex ? 16 : 10) + unsigned(d);
        too_large |= code > 0x10FFFF;
        if (too_large)
          code = 0x110000;
      }
      if (q == digits || q == end || *q != ';' || too_large || !isXmlChar(code))
      {
        const char* semi = static_cast<const char*>(std::memchr(p, ';', size_t(std::min<ptrdiff_t>(end - p, 16))));
        const std::string ref = semi ? std::string(p, semi + 1) : excerpt(p, end, 12);
        std::string why;
        if (q == digits || q == end || *q != ';')
          why = std::string("expected ") + (hex ? "hexadecimal digits" : "decimal digits") + " and then ';'";
        else
          why = "it names no character allowed in XML";
        fail(line_, "bad character reference '" + ref + "' at line " + std::to_string(line_) + ": " + why +
                        "; write &#DDDD; or &#xHHHH; (or &amp; for a literal '&')");
      }
      appendUtf8(out, code);
      return q + 1;
    }
    for (const Entity& e : kEntities)
    {
      if (size_t(end - p - 1) >= e.length && std::memcmp(p + 1, e.name, e.length) == 0)
      {
        out += e.value;
        return p + 1 + e.length;
      }
    }
    // Not an entity: a literal '&', as tinyxml2 (and so BT.CPP) reads it ("a && b" in a script).
    out += '&';
    return p + 1;
  }

  const char* p_;
  const char* const end_;
  const std::string& file_name_;
  std::shared_ptr<const std::string> file_;
  int line_ = 1;
  std::vector<Open> stack_;
  /// pending_children_[d]: the children read so far of the open element stack_[d].
  std::vector<std::vector<XmlElement>> pending_children_;
  // The first attribute value of the current start tag that spans lines and holds a '<'.
  int suspect_value_line_ = 0;
  std::string suspect_value_name_;
};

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
  return XmlReader(text, file_name).read();
}

std::string writeXml(const XmlElement& root, int indent_spaces)
{
  std::string out;
  writeElement(out, root, 0, indent_spaces);
  return out;
}

}  // namespace adaptive_bt
