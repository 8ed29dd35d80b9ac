#include "adaptive_bt/core/document_models.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <vector>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
namespace
{
/// Attributes every node takes that are no ports (Groot2 treats them itself).
bool isNodeAttribute(const std::string& attribute)
{
  return attribute == "name" || attribute == "ID" || (!attribute.empty() && attribute[0] == '_');
}

struct Usage
{
  /// Names of the <Strategy> elements of the document: a strategy registers node types of its own,
  /// `<name>.<Local>`, only when its task is instantiated, so no factory knows them beforehand.
  std::vector<std::string> strategy_names;
  /// Such a strategy node's ID -> its attributes in order of first use, with their first value.
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> strategy_nodes;
  std::vector<std::string> node_ids;
  /// Subtree ID -> its remapped attributes in order of first use, with their first value.
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> subtrees;
};

void collect(const NodeFactory& factory, const XmlElement& e, Usage& usage)
{
  if (e.tag == "SubTree")
  {
    const std::string* id = e.attribute("ID");
    if (!id || id->empty())
      throw LoadError(e.fileName(), e.line, "<SubTree> needs an ID attribute");
    auto& ports = usage.subtrees[*id];
    for (const auto& [name, value] : e.attributes)
    {
      if (isNodeAttribute(name))
        continue;
      if (std::none_of(ports.begin(), ports.end(), [&](const auto& p) { return p.first == name; }))
        ports.emplace_back(name, value);
    }
  }
  else
  {
    const NodeManifest* manifest = factory.manifest(e.tag);
    const size_t dot = e.tag.find('.');
    if (!manifest && !factory.elementModel(e.tag) && dot != std::string::npos &&
        std::find(usage.strategy_names.begin(), usage.strategy_names.end(), e.tag.substr(0, dot)) !=
            usage.strategy_names.end())
    {
      auto& ports = usage.strategy_nodes[e.tag];
      for (const auto& [name, value] : e.attributes)
        if (!isNodeAttribute(name) &&
            std::none_of(ports.begin(), ports.end(), [&](const auto& p) { return p.first == name; }))
          ports.emplace_back(name, value);
      for (const XmlElement& child : e.children)
        collect(factory, child, usage);
      return;
    }
    if (!manifest && !factory.elementModel(e.tag))
      throw LoadError(e.fileName(), e.line,
                      "<" + e.tag +
                          "> is neither a registered node type nor an element model; load the node library "
                          "that has it (bt_run --plugins NAME)");
    if ((!manifest || !manifest->builtin) &&
        std::find(usage.node_ids.begin(), usage.node_ids.end(), e.tag) == usage.node_ids.end())
      usage.node_ids.push_back(e.tag);
  }
  for (const XmlElement& child : e.children)
    collect(factory, child, usage);
}

void collectStrategyNames(const XmlElement& e, std::vector<std::string>& names)
{
  if (e.tag == "Strategy")
    if (const std::string* name = e.attribute("name"))
      names.push_back(*name);
  for (const XmlElement& child : e.children)
    collectStrategyNames(child, names);
}

XmlElement portOfUse(const std::string& name, const std::string& value)
{
  XmlElement port;
  const bool is_reference = value.size() >= 2 && value.front() == '{' && value.back() == '}';
  port.tag = is_reference ? "inout_port" : "input_port";
  port.attributes.emplace_back("name", name);
  return port;
}

bool isBlank(const std::string& text, size_t from, size_t to)
{
  return std::all_of(text.begin() + long(from), text.begin() + long(to),
                     [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}
}  // namespace

XmlElement documentNodesModel(const NodeFactory& factory, const XmlElement& document)
{
  Usage usage;
  std::map<std::string, const XmlElement*> written_subtrees;
  for (const XmlElement& child : document.children)
    if (child.tag == "BehaviorTree")
      collectStrategyNames(child, usage.strategy_names);
  for (const XmlElement& child : document.children)
  {
    if (child.tag == "BehaviorTree")
      for (const XmlElement& node : child.children)
        collect(factory, node, usage);
    else if (child.tag == "TreeNodesModel")
      for (const XmlElement& model : child.children)
        if (const std::string* id = model.attribute("ID"); id && model.tag == "SubTree")
          written_subtrees[*id] = &model;
  }
  XmlElement models;
  models.tag = "TreeNodesModel";
  std::sort(usage.node_ids.begin(), usage.node_ids.end());
  for (const std::string& id : usage.node_ids)
    models.children.push_back(factory.nodeModel(id));
  // A strategy's own node: an Action with the ports the document gives it.
  for (const auto& [id, used_ports] : usage.strategy_nodes)
  {
    XmlElement action;
    action.tag = "Action";
    action.attributes.emplace_back("ID", id);
    for (const auto& [name, value] : used_ports)
      action.children.push_back(portOfUse(name, value));
    models.children.push_back(std::move(action));
  }
  for (const auto& [id, used_ports] : usage.subtrees)
  {
    XmlElement subtree;
    subtree.tag = "SubTree";
    subtree.attributes.emplace_back("ID", id);
    auto written = written_subtrees.find(id);
    if (written != written_subtrees.end())
    {
      for (const XmlElement& port : written->second->children)
      {
        XmlElement kept;
        kept.tag = port.tag;
        kept.attributes = port.attributes;
        kept.text = port.text;
        subtree.children.push_back(std::move(kept));
      }
    }
    for (const auto& [name, value] : used_ports)
    {
      const bool declared = std::any_of(subtree.children.begin(), subtree.children.end(),
                                        [&](const XmlElement& p)
                                        {
                                          const std::string* n = p.attribute("name");
                                          return n && *n == name;
                                        });
      if (declared)
        continue;
      subtree.children.push_back(portOfUse(name, value));
    }
    models.children.push_back(std::move(subtree));
  }
  return models;
}

std::string withTreeNodesModel(const std::string& text, const XmlElement& model, const std::string& file_name)
{
  // The model as root's child: writeXml's indentation of a root child, without the root.
  XmlElement root;
  root.tag = "root";
  root.children.push_back(model);
  const std::string written = writeXml(root);
  const size_t first_line_end = written.find('\n');
  const size_t root_end = written.rfind("</root>");
  if (first_line_end == std::string::npos || root_end == std::string::npos)
    throw LogicError("withTreeNodesModel(): unexpected output of writeXml()");
  const std::string model_lines = written.substr(first_line_end + 1, root_end - first_line_end - 1);

  // Where the document's own model is, outside comments.
  size_t model_begin = std::string::npos, model_end = std::string::npos, root_close = std::string::npos;
  for (size_t i = 0; i < text.size(); ++i)
  {
    if (text.compare(i, 4, "<!--") == 0)
    {
      const size_t close = text.find("-->", i + 4);
      if (close == std::string::npos)
        throw LoadError(file_name, 0, "a comment is not closed (no '-->')");
      i = close + 2;
      continue;
    }
    if (model_begin == std::string::npos && text.compare(i, 15, "<TreeNodesModel") == 0 &&
        (i + 15 < text.size() &&
         (text[i + 15] == '>' || text[i + 15] == '/' || std::isspace((unsigned char)text[i + 15]))))
    {
      model_begin = i;
      const size_t tag_end = text.find('>', i);
      if (tag_end == std::string::npos)
        throw LoadError(file_name, 0, "the <TreeNodesModel> tag is not closed");
      if (text[tag_end - 1] == '/')
        model_end = tag_end + 1;
      else
      {
        const size_t close = text.find("</TreeNodesModel>", tag_end);
        if (close == std::string::npos)
          throw LoadError(file_name, 0, "<TreeNodesModel> has no </TreeNodesModel>");
        model_end = close + 17;
      }
      i = model_end - 1;
      continue;
    }
    if (text.compare(i, 7, "</root>") == 0)
      root_close = i;
  }
  if (model_begin != std::string::npos)
  {
    // Whole lines when the element has its lines to itself.
    const size_t line_begin =
        text.rfind('\n', model_begin) == std::string::npos ? 0 : text.rfind('\n', model_begin) + 1;
    size_t line_end = text.find('\n', model_end);
    line_end = line_end == std::string::npos ? text.size() : line_end + 1;
    if (isBlank(text, line_begin, model_begin) && isBlank(text, model_end, line_end - (text[line_end - 1] == '\n')))
      return text.substr(0, line_begin) + model_lines + text.substr(line_end);
    return text.substr(0, model_begin) + model_lines + text.substr(model_end);
  }
  if (root_close == std::string::npos)
    throw LoadError(file_name, 0, "the document has no </root> to put the <TreeNodesModel> before");
  const size_t line_begin = text.rfind('\n', root_close) == std::string::npos ? 0 : text.rfind('\n', root_close) + 1;
  if (!isBlank(text, line_begin, root_close))
    return text.substr(0, root_close) + "\n" + model_lines + text.substr(root_close);
  const bool blank_before = line_begin >= 2 && text[line_begin - 2] == '\n';
  return text.substr(0, line_begin) + (blank_before ? "" : "\n") + model_lines + text.substr(line_begin);
}

}  // namespace adaptive_bt
