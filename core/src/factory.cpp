#include "adaptive_bt/core/factory.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "adaptive_bt/core/builtin_nodes.h"

namespace adaptive_bt
{
namespace fs = std::filesystem;

namespace
{
// Compared as string views, which test the length first: these run for every element.
constexpr StringView kSubTreeTag = "SubTree";
constexpr StringView kNameAttribute = "name";
constexpr StringView kIdAttribute = "ID";
constexpr StringView kWrapperTags[] = { "Action", "Condition", "Control", "Decorator" };

bool isWrapperTag(StringView tag)
{
  for (StringView w : kWrapperTags)
    if (tag == w)
      return true;
  return false;
}

int preConditionIndex(StringView attr)
{
  for (size_t i = 0; i < size_t(PreCond::COUNT_); ++i)
    if (attr == toStr(PreCond(i)))
      return int(i);
  return -1;
}

int postConditionIndex(StringView attr)
{
  for (size_t i = 0; i < size_t(PostCond::COUNT_); ++i)
    if (attr == toStr(PostCond(i)))
      return int(i);
  return -1;
}

std::string joinNames(const std::vector<std::string>& names)
{
  std::string out;
  for (const auto& n : names)
  {
    if (!out.empty())
      out += ", ";
    out += n;
  }
  return out;
}

std::string readFile(const std::string& path)
{
  // Tree files are small text files: refuse devices, folders and anything huge outright.
  constexpr std::uintmax_t kMaxTreeFileBytes = 16u << 20;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw LoadError(path, 0, fs::exists(path, ec) ? "not a regular file" : "the file does not exist");
  if (fs::file_size(path, ec) > kMaxTreeFileBytes)
    throw LoadError(path, 0, "the file is larger than 16 MiB; a tree file is expected");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw LoadError(path, 0, "cannot open the file: " + std::string(std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SimpleActionNode : public SyncActionNode
{
public:
  SimpleActionNode(const std::string& name, const NodeConfig& config, NodeFactory::SimpleTickFunctor f)
      : SyncActionNode(name, config), tick_(std::move(f))
  {
  }

protected:
  NodeStatus tick() override { return tick_(*this); }

private:
  NodeFactory::SimpleTickFunctor tick_;
};

class SimpleConditionNode : public ConditionNode
{
public:
  SimpleConditionNode(const std::string& name, const NodeConfig& config, NodeFactory::SimpleTickFunctor f)
      : ConditionNode(name, config), tick_(std::move(f))
  {
  }

protected:
  NodeStatus tick() override { return tick_(*this); }

private:
  NodeFactory::SimpleTickFunctor tick_;
};
}  // namespace

size_t editDistance(StringView a, StringView b)
{
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
    prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
  {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
    {
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({ prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1) });
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<std::string> closeMatches(StringView word, const std::vector<std::string>& candidates, size_t max)
{
  std::vector<std::pair<size_t, std::string>> scored;
  const size_t limit = std::max<size_t>(2, word.size() / 3);
  std::string lower_word(word);
  std::transform(lower_word.begin(), lower_word.end(), lower_word.begin(), ::tolower);
  for (const auto& c : candidates)
  {
    std::string lower_c = c;
    std::transform(lower_c.begin(), lower_c.end(), lower_c.begin(), ::tolower);
    const size_t d = editDistance(word, c);
    const bool contains =
        lower_word.size() >= 3 && lower_c.size() >= 3 &&
        (lower_c.find(lower_word) != std::string::npos || lower_word.find(lower_c) != std::string::npos);
    if (d <= limit || contains)
      scored.emplace_back(contains ? std::min(d, limit) : d, c);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (size_t i = 0; i < scored.size() && i < max; ++i)
    out.push_back(scored[i].second);
  return out;
}

//----------------------------------------------------------------------------------------------
NodeFactory::NodeFactory() : enums_(std::make_shared<ScriptingEnums>()), clock_(std::make_shared<SteadyClock>())
{
  registerBuiltinNodes(*this);
  // The SubTree manifest: its ports are the remappings written on each <SubTree> element.
  NodeManifest subtree;
  subtree.type = NodeType::SUBTREE;
  subtree.registration_id = "SubTree";
  subtree.description = "instantiates a <BehaviorTree> with its own blackboard scope";
  subtree.builtin = true;
  subtree.ports.push_back(InputPort<bool>("_autoremap", false, "look up unmapped keys in the parent blackboard"));
  registry_["SubTree"] = { std::make_shared<const NodeManifest>(subtree), nullptr };
  for (auto& kv : registry_)
    const_cast<NodeManifest&>(*kv.second.manifest).builtin = true;
  for (const char* status : { "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED" })
    registerScriptingEnum(status, int(convertFromString<NodeStatus>(status)));
}

NodeFactory::~NodeFactory() = default;

void NodeFactory::registerBuilder(const NodeManifest& manifest, NodeBuilder builder)
{
  if (manifest.registration_id.empty())
    throw LogicError("registerBuilder(): the node ID is empty");
  if (manifest.type == NodeType::UNDEFINED)
    throw LogicError("registerBuilder(" + manifest.registration_id +
                     "): the node type is undefined; derive from an action, condition, control or decorator base");
  if (!builder)
    throw LogicError("registerBuilder(" + manifest.registration_id + "): no builder function");
  if (registry_.count(manifest.registration_id))
    throw LogicError("a node with ID '" + manifest.registration_id + "' is already registered");
  if (element_models_.count(manifest.registration_id))
    throw LogicError("'" + manifest.registration_id + "' is an element read by an expander (registerElementModel())");
  registry_[manifest.registration_id] = { std::make_shared<const NodeManifest>(manifest), std::move(builder) };
}

void NodeFactory::unregisterBuilder(const std::string& id)
{
  registry_.erase(id);
}

void NodeFactory::registerSimpleAction(const std::string& id, SimpleTickFunctor tick, PortsList ports)
{
  NodeManifest m = makeManifest<SimpleActionNode>(id);
  m.ports = std::move(ports);
  registerBuilder(m, [tick](const std::string& name, const NodeConfig& cfg)
                  { return std::make_unique<SimpleActionNode>(name, cfg, tick); });
}

void NodeFactory::registerSimpleCondition(const std::string& id, SimpleTickFunctor tick, PortsList ports)
{
  NodeManifest m = makeManifest<SimpleConditionNode>(id);
  m.ports = std::move(ports);
  registerBuilder(m, [tick](const std::string& name, const NodeConfig& cfg)
                  { return std::make_unique<SimpleConditionNode>(name, cfg, tick); });
}

bool NodeFactory::isRegistered(StringView id) const
{
  return registry_.count(std::string(id)) != 0;
}

const NodeFactory::Registration* NodeFactory::registration(StringView id) const
{
  auto it = registry_.find(std::string(id));
  return it == registry_.end() ? nullptr : &it->second;
}

const NodeManifest* NodeFactory::manifest(StringView id) const
{
  const Registration* r = registration(id);
  return r ? r->manifest.get() : nullptr;
}

std::vector<std::string> NodeFactory::registeredIDs() const
{
  std::vector<std::string> ids;
  for (const auto& kv : registry_)
    ids.push_back(kv.first);
  std::sort(ids.begin(), ids.end());
  return ids;
}

void NodeFactory::registerScriptingEnum(const std::string& name, int value)
{
  auto it = enums_->find(name);
  if (it != enums_->end() && it->second != value)
    throw LogicError("scripting enum '" + name + "' is already registered with the value " +
                     std::to_string(it->second));
  (*enums_)[name] = value;
}

void NodeFactory::registerExpander(const std::string& tag, XmlExpander expander)
{
  if (expanders_.count(tag))
    throw LogicError("an expander for <" + tag + "> is already registered");
  expanders_[tag] = std::move(expander);
}

bool NodeFactory::hasExpander(StringView tag) const
{
  return expanders_.count(std::string(tag)) != 0;
}

void NodeFactory::setPackageResolver(std::function<std::string(const std::string&)> resolver)
{
  package_resolver_ = std::move(resolver);
}

//------------------------------------------------------------------------------------ loading
namespace
{
/// The canonical path of a file, for comparing includes (the path as given if it has none).
std::string canonicalKey(const fs::path& path)
{
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.string() : canonical.string();
}

struct LoadState
{
  /// The top document's file; made canonical only when it includes a file (that costs
  /// system calls, and most documents include nothing).
  std::string top_file;
  std::vector<std::string> include_stack;
  std::vector<std::string> new_trees;
};

const std::set<std::string>& knownSpecialAttributes()
{
  static const std::set<std::string> names = { "_skipIf",      "_successIf", "_failureIf", "_while",
                                               "_onSuccess",   "_onFailure", "_onHalted",  "_post",
                                               "_description", "_uid",       "_fullpath" };
  return names;
}
}  // namespace

/// Loads documents, validates trees and instantiates them (friend of NodeFactory and Tree).
class TreeBuilder : public ExpansionContext
{
public:
  TreeBuilder(const NodeFactory& factory, NodeFactory::Library& library) : f_(factory), lib_(library) {}

  const NodeFactory& factory() const override { return f_; }

  void onLoadFailed(std::function<void()> undo) override { undos_.push_back(std::move(undo)); }

  /// The load failed: take back what the expanders made visible outside the document.
  void undoExpansions() noexcept
  {
    for (auto it = undos_.rbegin(); it != undos_.rend(); ++it)
    {
      try
      {
        (*it)();
      }
      catch (...)
      {
        // The load's own error is the one reported; an undo that fails cannot do better.
      }
    }
    undos_.clear();
  }

  void addTrees(const std::string& xml, const std::string& file_name) override
  {
    XmlElement root = parseXml(xml, file_name);
    if (root.tag != "root")
      throw LoadError(file_name, root.line,
                      "the document root is <" + root.tag + ">; expected <root BTCPP_format=\"4\">");
    for (XmlElement& child : root.children)
    {
      if (child.tag == "TreeNodesModel")
      {
        readModels(child);
        continue;
      }
      if (child.tag != "BehaviorTree")
        throw LoadError(file_name, child.line,
                        "unexpected element <" + child.tag + "> in an added document; expected <BehaviorTree>");
      const std::string* id = child.attribute("ID");
      if (id)
      {
        auto existing = lib_.trees.find(*id);
        if (existing != lib_.trees.end())
        {
          auto raw = added_raw_.find(*id);
          if (raw != added_raw_.end() && raw->second == writeXml(child))
            continue;  // the same subtree, added again (e.g. two tasks sharing a strategy)
          throw LoadError(file_name, child.line,
                          "<BehaviorTree ID=\"" + *id + "\"> is defined twice (first at " +
                              existing->second->fileName() + ":" + std::to_string(existing->second->line) + ")");
        }
        added_raw_[*id] = writeXml(child);
      }
      std::vector<std::string> ids;
      addTree(std::move(child), ids);
      pending_trees_.insert(pending_trees_.end(), ids.begin(), ids.end());
    }
  }

  void loadText(const std::string& xml, const std::string& file_name, LoadState& state, bool is_top)
  {
    XmlElement root = parseXml(xml, file_name);
    if (root.tag != "root")
      throw LoadError(file_name, root.line,
                      "the document root is <" + root.tag + ">; expected <root BTCPP_format=\"4\">");
    if (const std::string* format = root.attribute("BTCPP_format"))
    {
      if (*format != "4")
        throw LoadError(file_name, root.line,
                        "BTCPP_format=\"" + *format + "\" is not supported; this engine reads BTCPP_format=\"4\"");
    }
    for (const auto& [name, value] : root.attributes)
    {
      if (name != "BTCPP_format" && name != "main_tree_to_execute")
        throw LoadError(file_name, root.line,
                        "unknown attribute '" + name + "' on <root>; expected BTCPP_format or main_tree_to_execute");
    }
    std::vector<std::string> doc_trees;
    for (XmlElement& child : root.children)
    {
      if (child.tag == "include")
        loadInclude(child, file_name, state);
      else if (child.tag == "BehaviorTree")
        addTree(std::move(child), doc_trees);
      else if (child.tag == "TreeNodesModel")
        readModels(child);
      else
        throw LoadError(file_name, child.line,
                        "unexpected element <" + child.tag +
                            "> under <root>; expected <BehaviorTree>, <include> or <TreeNodesModel>");
    }
    state.new_trees.insert(state.new_trees.end(), doc_trees.begin(), doc_trees.end());
    if (is_top)
    {
      if (const std::string* main = root.attribute("main_tree_to_execute"))
      {
        if (!lib_.trees.count(*main))
          throw LoadError(
              file_name, root.line,
              "main_tree_to_execute=\"" + *main + "\" names no <BehaviorTree>; defined trees: " + joinNames(treeIDs()));
        lib_.main_tree = *main;
      }
      else if (doc_trees.size() == 1)
      {
        lib_.main_tree = doc_trees.front();
      }
      else if (lib_.trees.size() == 1)
      {
        lib_.main_tree = lib_.trees.begin()->first;
      }
    }
  }

  void expandAndValidate(const std::vector<std::string>& document_trees)
  {
    // Expanders may add trees (addTrees); those are expanded and validated too.
    std::vector<std::string> tree_ids = document_trees;
    for (size_t i = 0; i < tree_ids.size(); ++i)
    {
      const std::string id = tree_ids[i];
      const XmlElement& tree = *lib_.trees.at(id);
      // Copied only when a macro element is to be rewritten: most trees have none, and the
      // copy of a large tree costs as much as parsing it.
      if (hasMacroElement(tree))
      {
        XmlElement expanded = tree;
        expand(expanded, 0);
        lib_.trees[id] = std::make_shared<const XmlElement>(std::move(expanded));
      }
      tree_ids.insert(tree_ids.end(), pending_trees_.begin(), pending_trees_.end());
      pending_trees_.clear();
    }
    for (const auto& id : tree_ids)
      validateTree(*lib_.trees.at(id));
    for (const auto& id : tree_ids)
    {
      std::vector<std::string> stack;
      checkRecursion(id, stack, nullptr);
    }
  }

  Tree instantiate(const std::string& tree_id, Blackboard::Ptr blackboard)
  {
    auto it = lib_.trees.find(tree_id);
    if (it == lib_.trees.end())
      throw LoadError("no <BehaviorTree ID=\"" + tree_id + "\"> is defined; defined trees: " + joinNames(treeIDs()));
    Tree tree;
    tree.clock_ = f_.clock_;
    tree.context_ = std::make_unique<TreeContext>(tree.clock_.get());
    tree.keep_alive_ = f_.keep_alive_;
    tree.root_blackboard_ = blackboard ? std::move(blackboard) : Blackboard::create();
    tree.blackboards_.push_back(tree.root_blackboard_);
    tree.main_tree_id_ = tree_id;
    tree_ = &tree;
    tree.root_ = build(it->second->children.front(), tree.root_blackboard_, tree_id + "/");
    tree_ = nullptr;
    return tree;
  }

  std::vector<std::string> treeIDs() const
  {
    std::vector<std::string> ids;
    for (const auto& kv : lib_.trees)
      ids.push_back(kv.first);
    return ids;
  }

private:
  void loadInclude(const XmlElement& inc, const std::string& file_name, LoadState& state)
  {
    const std::string* path = inc.attribute("path");
    if (!path || path->empty())
      throw LoadError(file_name, inc.line, "<include> needs a path attribute");
    fs::path target(*path);
    if (const std::string* pkg = inc.attribute("ros_pkg"))
    {
      if (!f_.package_resolver_)
        throw LoadError(file_name, inc.line,
                        "<include ros_pkg=\"" + *pkg + "\"> needs a package resolver (ROS); none is set");
      target = fs::path(f_.package_resolver_(*pkg)) / target;
    }
    else if (target.is_relative())
    {
      const fs::path base = file_name.empty() ? fs::current_path() : fs::path(file_name).parent_path();
      target = base / target;
    }
    if (state.include_stack.empty() && !state.top_file.empty())
      state.include_stack.push_back(canonicalKey(state.top_file));
    const std::string key = canonicalKey(target);
    if (std::find(state.include_stack.begin(), state.include_stack.end(), key) != state.include_stack.end())
      throw LoadError(file_name, inc.line, "recursive <include> of " + key);
    if (state.include_stack.size() > 64)
      throw LoadError(file_name, inc.line, "<include> nested more than 64 levels deep");
    if (!fs::exists(target))
      throw LoadError(file_name, inc.line,
                      "<include path=\"" + *path + "\">: the file " + target.string() + " does not exist");
    state.include_stack.push_back(key);
    loadText(readFile(target.string()), target.string(), state, false);
    state.include_stack.pop_back();
  }

  void addTree(XmlElement&& tree, std::vector<std::string>& doc_trees)
  {
    const std::string* id = tree.attribute("ID");
    if (!id || id->empty())
      throw LoadError(tree.fileName(), tree.line, "<BehaviorTree> needs an ID attribute");
    auto existing = lib_.trees.find(*id);
    if (existing != lib_.trees.end())
      throw LoadError(tree.fileName(), tree.line,
                      "<BehaviorTree ID=\"" + *id + "\"> is defined twice (first at " + existing->second->fileName() +
                          ":" + std::to_string(existing->second->line) + ")");
    if (tree.children.size() != 1)
      throw LoadError(tree.fileName(), tree.line,
                      "<BehaviorTree ID=\"" + *id + "\"> must have exactly one child node, found " +
                          std::to_string(tree.children.size()));
    doc_trees.push_back(*id);
    const std::string key = *id;
    lib_.trees[key] = std::make_shared<const XmlElement>(std::move(tree));
  }

  void readModels(const XmlElement& models)
  {
    for (const XmlElement& model : models.children)
    {
      if (model.tag != "SubTree")
        continue;  // models of C++ nodes come from their registration
      const std::string* id = model.attribute("ID");
      if (!id)
        throw LoadError(model.fileName(), model.line, "<SubTree> in <TreeNodesModel> needs an ID attribute");
      PortsList ports;
      for (const XmlElement& p : model.children)
      {
        PortDirection dir;
        if (p.tag == "input_port")
          dir = PortDirection::INPUT;
        else if (p.tag == "output_port")
          dir = PortDirection::OUTPUT;
        else if (p.tag == "inout_port")
          dir = PortDirection::INOUT;
        else
          throw LoadError(p.fileName(), p.line,
                          "unexpected <" + p.tag + "> in a model; expected input_port, output_port or inout_port");
        const std::string* name = p.attribute("name");
        if (!name)
          throw LoadError(p.fileName(), p.line, "<" + p.tag + "> needs a name attribute");
        PortInfo info(dir);
        if (const std::string* def = p.attribute("default"))
          info.setDefaultValue(*def);
        info.setDescription(p.text);
        ports.emplace_back(*name, std::move(info));
      }
      lib_.subtree_models[*id] = std::move(ports);
    }
  }

  bool hasMacroElement(const XmlElement& e) const
  {
    if (f_.expanders_.empty())
      return false;
    if (f_.expanders_.count(e.tag))
      return true;
    for (const XmlElement& c : e.children)
      if (hasMacroElement(c))
        return true;
    return false;
  }

  void expand(XmlElement& e, int depth)
  {
    if (depth > 64)
      throw LoadError(e.fileName(), e.line, "macro elements expand into each other more than 64 times");
    auto it = f_.expanders_.find(e.tag);
    if (it != f_.expanders_.end())
    {
      XmlElement replacement;
      try
      {
        replacement = it->second(e, *this);
      }
      catch (const LoadError&)
      {
        throw;
      }
      catch (const std::exception& ex)
      {
        throw LoadError(e.fileName(), e.line, "<" + e.tag + ">: " + ex.what());
      }
      e = std::move(replacement);
      expand(e, depth + 1);
      return;
    }
    for (XmlElement& c : e.children)
      expand(c, depth);
  }

  void validateTree(const XmlElement& tree) { validateNode(tree.children.front()); }

  void validateNode(const XmlElement& e)
  {
    const std::string& file = e.fileName();
    if (e.tag == kSubTreeTag)
    {
      const std::string* id = e.attribute("ID");
      if (!id)
        throw LoadError(file, e.line, "<SubTree> needs an ID attribute naming a <BehaviorTree>");
      if (!lib_.trees.count(*id))
      {
        std::string msg = "<SubTree ID=\"" + *id + "\">: no <BehaviorTree> with that ID";
        const auto close = closeMatches(*id, treeIDs());
        msg += close.empty() ? "; defined trees: " + joinNames(treeIDs()) : "; did you mean: " + joinNames(close) + "?";
        throw LoadError(file, e.line, msg);
      }
      if (!e.children.empty())
        throw LoadError(
            file, e.line,
            "<SubTree ID=\"" + *id + "\"> must not have children, found " + std::to_string(e.children.size()));
      for (const auto& [name, value] : e.attributes)
      {
        if (name == "ID" || name == "name")
          continue;
        if (name.front() != '_')
        {
          // A port remapping: the name must be usable as a blackboard key.
          if (!std::isalpha(static_cast<unsigned char>(name.front())))
            throw LoadError(
                file, e.line,
                "<SubTree ID=\"" + *id + "\">: '" + name + "' is not a valid port name (it must start with a letter)");
          continue;
        }
        if (name == "_autoremap")
        {
          try
          {
            convertFromString<bool>(value);
          }
          catch (const std::exception& ex)
          {
            throw LoadError(file, e.line, "_autoremap=\"" + value + "\": " + ex.what());
          }
          continue;
        }
        checkSpecialAttribute(e, name, value);
      }
      return;
    }

    const std::string* id_ptr = &e.tag;
    if (isWrapperTag(e.tag))
    {
      id_ptr = e.attribute("ID");
      if (!id_ptr)
        throw LoadError(file, e.line, "<" + e.tag + "> needs an ID attribute naming a registered node");
    }
    const std::string& id = *id_ptr;
    const NodeFactory::Registration* reg = f_.registration(id);
    if (!reg || reg->manifest->type == NodeType::SUBTREE)
    {
      std::string msg = "unknown node ID '" + id + "'";
      const auto close = closeMatches(id, f_.registeredIDs());
      if (!close.empty())
        msg += "; did you mean: " + joinNames(close) + "?";
      if (f_.expanders_.empty() || !f_.hasExpander(id))
        msg += " (register it in the factory, or load the node library that provides it with --plugins)";
      throw LoadError(file, e.line, msg);
    }
    const NodeManifest& m = *reg->manifest;
    const int n = int(e.children.size());
    if (n < m.min_children || (m.max_children >= 0 && n > m.max_children))
    {
      std::string expected;
      if (m.max_children == m.min_children)
        expected = "exactly " + std::to_string(m.min_children);
      else if (m.max_children < 0)
        expected = "at least " + std::to_string(m.min_children);
      else
        expected = std::to_string(m.min_children) + " to " + std::to_string(m.max_children);
      throw LoadError(file, e.line,
                      std::string(toStr(m.type)) + " node '" + id + "' must have " + expected + " child" +
                          (m.max_children == 1 && m.min_children == 1 ? "" : "ren") + ", found " + std::to_string(n));
    }
    for (const auto& [name, value] : e.attributes)
    {
      if (name == kNameAttribute || (name == kIdAttribute && isWrapperTag(e.tag)))
        continue;
      if (!name.empty() && name.front() == '_')
      {
        checkSpecialAttribute(e, name, value);
        continue;
      }
      const PortInfo* port = findPort(m.ports, name);
      if (!port)
      {
        std::vector<std::string> names;
        for (const auto& p : m.ports)
          names.push_back(p.first);
        std::string msg = "node '" + id + "' has no port named '" + name + "'";
        msg += names.empty() ? "; it declares no ports" : "; its ports are: " + joinNames(names);
        throw LoadError(file, e.line, msg);
      }
      if (port->direction() != PortDirection::INPUT && !value.empty() && !isBlackboardPointer(value) &&
          port->direction() == PortDirection::OUTPUT)
        throw LoadError(file, e.line,
                        "output port '" + name + "' of node '" + id +
                            "' must name a blackboard entry such as {key}; found '" + value + "'");
      if (port->isLiteralCheckable() && !isBlackboardPointer(value) && value != "=" &&
          port->direction() != PortDirection::OUTPUT)
      {
        try
        {
          port->parseString(value);
        }
        catch (const std::exception& ex)
        {
          // An enum name registered for scripts is a valid integer literal.
          if (!f_.enums_->count(std::string(trim(value))))
            throw LoadError(file, e.line, "port '" + name + "' of node '" + id + "': " + ex.what());
        }
      }
    }
    for (const XmlElement& c : e.children)
      validateNode(c);
  }

  void checkSpecialAttribute(const XmlElement& e, const std::string& name, const std::string& value)
  {
    if (!knownSpecialAttributes().count(name))
      throw LoadError(e.fileName(), e.line,
                      "unknown attribute '" + name +
                          "'; attributes starting with '_' are reserved: _skipIf, _successIf, _failureIf, _while, "
                          "_onSuccess, _onFailure, _onHalted, _post");
    if (preConditionIndex(name) >= 0 || postConditionIndex(name) >= 0)
    {
      const std::string err = validateScript(value);
      if (!err.empty())
        throw LoadError(e.fileName(), e.line, "attribute " + name + "=\"" + value + "\": " + err);
    }
  }

  void checkRecursion(const std::string& id, std::vector<std::string>& stack, const XmlElement* at)
  {
    if (std::find(stack.begin(), stack.end(), id) != stack.end())
    {
      std::string chain;
      for (const auto& s : stack)
        chain += s + " -> ";
      throw LoadError(at ? at->fileName() : std::string(), at ? at->line : 0,
                      "recursive SubTree: " + chain + id + " (a tree may not contain itself)");
    }
    stack.push_back(id);
    collectSubtrees(lib_.trees.at(id)->children.front(), stack);
    stack.pop_back();
  }

  void collectSubtrees(const XmlElement& e, std::vector<std::string>& stack)
  {
    if (e.tag == kSubTreeTag)
    {
      checkRecursion(*e.attribute("ID"), stack, &e);
      return;
    }
    for (const XmlElement& c : e.children)
      collectSubtrees(c, stack);
  }

  //------------------------------------------------------------------------------ instantiate
  NodeConfig baseConfig(const XmlElement& e, const Blackboard::Ptr& bb, const NodeManifest* manifest,
                        const std::string& prefix, const std::string& name)
  {
    NodeConfig cfg;
    cfg.blackboard = bb;
    cfg.enums = f_.enums_.get();
    cfg.manifest = manifest;
    cfg.context = tree_->context_.get();
    cfg.uid = next_uid_++;
    cfg.path = prefix + name;
    cfg.file = e.file;
    cfg.line = e.line;
    for (const auto& [attr, value] : e.attributes)
    {
      if (attr.empty() || attr.front() != '_')
        continue;
      const int pre = preConditionIndex(attr);
      if (pre >= 0)
        cfg.pre_conditions[size_t(pre)] = value;
      const int post = postConditionIndex(attr);
      if (post >= 0)
        cfg.post_conditions[size_t(post)] = value;
    }
    return cfg;
  }

  void declareEntry(const XmlElement& e, const Blackboard::Ptr& bb, StringView port_name, const std::string& value,
                    const PortInfo& info)
  {
    const auto key = TreeNode::getRemappedKey(port_name, value);
    if (!key)
      return;
    Blackboard::Entry* prev = bb->getEntry(*key);
    if (prev)
    {
      const bool mismatch = prev->info.isStronglyTyped() && info.isStronglyTyped() && prev->info.type() != info.type();
      // An entry declared as string may be read as any type (it is parsed on read).
      if (mismatch && prev->info.type() != typeid(std::string))
        throw LoadError(e.fileName(), e.line,
                        "blackboard entry [" + std::string(*key) + "] was first declared with type [" +
                            prev->info.typeName() + "] and port '" + std::string(port_name) + "' uses it as [" +
                            info.typeName() + "]");
    }
    else
    {
      bb->createEntry(*key, info);
    }
  }

  TreeNode* adopt(std::unique_ptr<TreeNode> node)
  {
    TreeNode* raw = node.get();
    tree_->nodes_.push_back(std::move(node));
    return raw;
  }

  TreeNode* build(const XmlElement& e, const Blackboard::Ptr& bb, const std::string& prefix)
  {
    if (e.tag == kSubTreeTag)
      return buildSubtree(e, bb, prefix);

    const std::string& id = isWrapperTag(e.tag) ? *e.attribute("ID") : e.tag;
    const NodeFactory::Registration& reg = *f_.registration(id);
    const NodeManifest& m = *reg.manifest;
    rememberManifest(reg.manifest);
    const std::string* name_attr = e.attribute("name");
    const std::string& name = name_attr ? *name_attr : id;

    NodeConfig cfg = baseConfig(e, bb, &m, prefix, name);
    for (const auto& [attr, value] : e.attributes)
    {
      if (attr == kNameAttribute || attr == kIdAttribute || (!attr.empty() && attr.front() == '_'))
        continue;
      const PortInfo* port = findPort(m.ports, attr);
      if (!port)
        continue;  // validated before
      try
      {
        declareEntry(e, bb, attr, value, *port);
      }
      catch (const LoadError&)
      {
        throw;
      }
      catch (const std::exception& ex)
      {
        throw LoadError(e.fileName(), e.line, ex.what());
      }
      if (port->direction() != PortDirection::OUTPUT)
        cfg.input_ports.emplace_back(attr, value);
      if (port->direction() != PortDirection::INPUT)
        cfg.output_ports.emplace_back(attr, value);
    }
    for (const auto& [port_name, info] : m.ports)
    {
      if (!info.defaultValue())
        continue;
      const std::string& def = *info.defaultValue();
      if (info.direction() != PortDirection::OUTPUT && !findRemap(cfg.input_ports, port_name))
        cfg.input_ports.emplace_back(port_name, def);
      if (info.direction() != PortDirection::INPUT && !findRemap(cfg.output_ports, port_name) &&
          isBlackboardPointer(def))
        cfg.output_ports.emplace_back(port_name, def);
    }

    std::unique_ptr<TreeNode> node;
    try
    {
      node = reg.builder(name, cfg);
    }
    catch (const std::exception& ex)
    {
      throw LoadError(e.fileName(), e.line, "cannot create node '" + name + "' (" + id + "): " + ex.what());
    }
    if (!node)
      throw LoadError(e.fileName(), e.line, "the builder of '" + id + "' returned no node");
    TreeNode* raw = adopt(std::move(node));

    if (m.type == NodeType::CONTROL)
    {
      auto* control = dynamic_cast<ControlNode*>(raw);
      if (!control)
        throw LoadError(e.fileName(), e.line,
                        "'" + id + "' is registered as a Control node but does not derive from ControlNode");
      control->reserveChildren(e.children.size());
      for (const XmlElement& c : e.children)
        control->addChild(build(c, bb, prefix));
    }
    else if (m.type == NodeType::DECORATOR)
    {
      auto* decorator = dynamic_cast<DecoratorNode*>(raw);
      if (!decorator)
        throw LoadError(e.fileName(), e.line,
                        "'" + id + "' is registered as a Decorator node but does not derive from DecoratorNode");
      decorator->setChild(build(e.children.front(), bb, prefix));
    }
    return raw;
  }

  TreeNode* buildSubtree(const XmlElement& e, const Blackboard::Ptr& bb, const std::string& prefix)
  {
    const std::string& id = *e.attribute("ID");
    const std::string* name_attr = e.attribute("name");
    const std::string& name = name_attr ? *name_attr : id;
    const NodeFactory::Registration& reg = *f_.registration("SubTree");
    rememberManifest(reg.manifest);

    Blackboard::Ptr child_bb = Blackboard::create(bb);
    tree_->blackboards_.push_back(child_bb);
    bool autoremap = false;
    PortsRemapping remapping;
    for (const auto& [attr, value] : e.attributes)
    {
      if (attr == "ID" || attr == "name")
        continue;
      if (attr == "_autoremap")
      {
        autoremap = convertFromString<bool>(value);
        continue;
      }
      if (!attr.empty() && attr.front() == '_')
        continue;
      remapping.emplace_back(attr, value == "{=}" ? "{" + attr + "}" : value);
    }
    auto model = lib_.subtree_models.find(id);
    if (model != lib_.subtree_models.end())
    {
      for (const auto& [port, info] : model->second)
        if (!findRemap(remapping, port) && info.defaultValue())
          remapping.emplace_back(port, *info.defaultValue());
    }
    for (const auto& [attr, value] : remapping)
    {
      StringView key;
      if (isBlackboardPointer(value, &key))
      {
        child_bb->addSubtreeRemapping(attr, key);
      }
      else
      {
        // A literal is written into the subtree's own scope, never forwarded to the parent.
        child_bb->enableAutoRemapping(false);
        child_bb->set(attr, value);
      }
    }
    child_bb->enableAutoRemapping(autoremap);

    NodeConfig cfg = baseConfig(e, bb, reg.manifest.get(), prefix, name);
    std::unique_ptr<SubTreeNode> node;
    try
    {
      node = std::make_unique<SubTreeNode>(name, cfg, id);
    }
    catch (const std::exception& ex)
    {
      throw LoadError(e.fileName(), e.line, "cannot create SubTree '" + name + "': " + ex.what());
    }
    node->remapping = remapping;
    node->setSubtreeBlackboard(child_bb);
    SubTreeNode* raw = node.get();
    adopt(std::move(node));
    raw->setChild(build(lib_.trees.at(id)->children.front(), child_bb, prefix + name + "/"));
    return raw;
  }

  void rememberManifest(const std::shared_ptr<const NodeManifest>& m)
  {
    if (seen_manifests_.insert(m.get()).second)
      tree_->manifests_.push_back(m);
  }

  const NodeFactory& f_;
  NodeFactory::Library& lib_;
  Tree* tree_ = nullptr;
  uint16_t next_uid_ = 1;
  std::set<const NodeManifest*> seen_manifests_;
  std::vector<std::string> pending_trees_;
  std::map<std::string, std::string> added_raw_;
  std::vector<std::function<void()>> undos_;
};

NodeFactory::Library NodeFactory::loadDocument(const std::string& xml, const std::string& file_name) const
{
  Library lib;
  lib.trees = registered_trees_.trees;
  lib.subtree_models = registered_trees_.subtree_models;
  TreeBuilder builder(*this, lib);
  LoadState state;
  state.top_file = file_name;
  try
  {
    builder.loadText(xml, file_name, state, true);
    builder.expandAndValidate(state.new_trees);
  }
  catch (...)
  {
    builder.undoExpansions();
    throw;
  }
  return lib;
}

Tree NodeFactory::instantiate(const Library& library, const std::string& tree_id, Blackboard::Ptr blackboard) const
{
  Library& lib = const_cast<Library&>(library);
  TreeBuilder builder(*this, lib);
  return builder.instantiate(tree_id, std::move(blackboard));
}

void NodeFactory::registerBehaviorTreeFromText(const std::string& xml, const std::string& file_name)
{
  Library lib = loadDocument(xml, file_name);
  registered_trees_.trees = std::move(lib.trees);
  registered_trees_.subtree_models = std::move(lib.subtree_models);
  if (!lib.main_tree.empty())
    registered_trees_.main_tree = lib.main_tree;
}

void NodeFactory::registerBehaviorTreeFromFile(const std::string& path)
{
  registerBehaviorTreeFromText(readFile(path), path);
}

std::vector<std::string> NodeFactory::registeredBehaviorTrees() const
{
  std::vector<std::string> ids;
  for (const auto& kv : registered_trees_.trees)
    ids.push_back(kv.first);
  return ids;
}

void NodeFactory::clearRegisteredBehaviorTrees()
{
  registered_trees_ = Library();
}

Tree NodeFactory::createTreeFromText(const std::string& xml, Blackboard::Ptr blackboard,
                                     const std::string& file_name) const
{
  Library lib = loadDocument(xml, file_name);
  if (lib.main_tree.empty())
  {
    std::vector<std::string> ids;
    for (const auto& kv : lib.trees)
      ids.push_back(kv.first);
    throw LoadError(file_name, 1,
                    "the document defines several trees (" + joinNames(ids) +
                        ") and no main_tree_to_execute on <root>; say which one to run");
  }
  return instantiate(lib, lib.main_tree, std::move(blackboard));
}

Tree NodeFactory::createTreeFromFile(const std::string& path, Blackboard::Ptr blackboard) const
{
  return createTreeFromText(readFile(path), std::move(blackboard), path);
}

Tree NodeFactory::createTree(const std::string& tree_id, Blackboard::Ptr blackboard) const
{
  return instantiate(registered_trees_, tree_id, std::move(blackboard));
}

std::string NodeFactory::expandToXml(const std::string& xml, const std::string& file_name) const
{
  Library lib = loadDocument(xml, file_name);
  XmlElement root;
  root.tag = "root";
  root.attributes.emplace_back("BTCPP_format", "4");
  if (!lib.main_tree.empty())
    root.attributes.emplace_back("main_tree_to_execute", lib.main_tree);
  for (const auto& kv : lib.trees)
    root.children.push_back(*kv.second);
  return writeXml(root);
}

void NodeFactory::registerElementModel(NodeManifest model)
{
  if (model.registration_id.empty() || model.type == NodeType::UNDEFINED)
    throw LogicError("registerElementModel(): the model needs an ID and a node kind");
  if (registry_.count(model.registration_id))
    throw LogicError("registerElementModel(): '" + model.registration_id + "' is a registered node type");
  const std::string id = model.registration_id;
  element_models_[id] = std::move(model);
}

const NodeManifest* NodeFactory::elementModel(StringView id) const
{
  auto it = element_models_.find(std::string(id));
  return it == element_models_.end() ? nullptr : &it->second;
}

namespace
{
XmlElement modelElement(const NodeManifest& m)
{
  XmlElement model;
  model.tag = toStr(m.type);
  model.attributes.emplace_back("ID", m.registration_id);
  for (const auto& [name, info] : m.ports)
  {
    XmlElement port;
    port.tag = info.direction() == PortDirection::INPUT    ? "input_port"
               : info.direction() == PortDirection::OUTPUT ? "output_port"
                                                           : "inout_port";
    port.attributes.emplace_back("name", name);
    port.attributes.emplace_back("type", info.typeName());
    if (info.defaultValue())
      port.attributes.emplace_back("default", *info.defaultValue());
    port.text = info.description();
    model.children.push_back(std::move(port));
  }
  if (!m.description.empty() && model.children.empty())
    model.text = m.description;
  return model;
}
}  // namespace

XmlElement NodeFactory::nodeModel(StringView id) const
{
  const std::string key(id);
  auto reg = registry_.find(key);
  if (reg != registry_.end())
    return modelElement(*reg->second.manifest);
  auto element = element_models_.find(key);
  if (element != element_models_.end())
    return modelElement(element->second);
  throw LogicError("nodeModel(): '" + key + "' is neither a registered node type nor an element model");
}

std::string NodeFactory::treeNodesModelXml(bool include_builtin) const
{
  XmlElement root;
  root.tag = "root";
  root.attributes.emplace_back("BTCPP_format", "4");
  XmlElement models;
  models.tag = "TreeNodesModel";
  std::vector<std::string> ids;
  for (const auto& id : registeredIDs())
  {
    const NodeManifest& m = *registry_.at(id).manifest;
    if ((m.builtin && !include_builtin) || m.type == NodeType::SUBTREE)
      continue;
    ids.push_back(id);
  }
  for (const auto& kv : element_models_)
    ids.push_back(kv.first);
  std::sort(ids.begin(), ids.end());
  for (const auto& id : ids)
    models.children.push_back(nodeModel(id));
  root.children.push_back(std::move(models));
  return writeXml(root);
}

}  // namespace adaptive_bt
