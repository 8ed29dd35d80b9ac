#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/core/node_manifest.h"
#include "adaptive_bt/core/tree.h"
#include "adaptive_bt/core/xml_document.h"

namespace adaptive_bt
{
class NodeFactory;

/// Rewrites one macro element (registered by tag) into plain elements before validation.
/// Used for the adaptive task: <AdaptiveTask ...> expands into the attempt loop, the strategy
/// selection and the condition monitor. `factory` lets the expander check what is registered.
/// What an expander may do besides rewriting its element: read the factory and add
/// <BehaviorTree>s to the document being loaded (e.g. the subtrees of an adaptive task's
/// strategies). Valid only during the expander call.
class ExpansionContext
{
public:
  virtual ~ExpansionContext() = default;
  virtual const NodeFactory& factory() const = 0;
  /// Adds the <BehaviorTree>s of a BT.CPP v4 document to the document being loaded; they are
  /// expanded and validated like the document's own. A tree whose ID the document already
  /// has is skipped when its content is identical and an error otherwise.
  virtual void addTrees(const std::string& xml, const std::string& file_name) = 0;
  /// Registers `undo` to run if the document's load fails after this expander returned (a
  /// later element or tree of the same document is rejected): what the expander made visible
  /// outside the document (e.g. an adaptive task's definition and its plugin instances) is
  /// taken back, so a corrected reload starts from where the failed one began. Undos run in
  /// reverse order of registration, before the LoadError propagates; one that throws is
  /// ignored (the load's own error is the one reported).
  virtual void onLoadFailed(std::function<void()> undo) = 0;
};

/// Rewrites a macro element (e.g. <AdaptiveTask>) into engine nodes. Throw LoadError (or any
/// exception, which becomes a LoadError at the element's line) to reject it.
using XmlExpander = std::function<XmlElement(const XmlElement& element, ExpansionContext& context)>;

/// Registry of node types and of <BehaviorTree> definitions; loads XML into trees.
///
/// Loading follows BehaviorTree.CPP 4 (`<root BTCPP_format="4" main_tree_to_execute="...">`,
/// several <BehaviorTree>, <include path>, <TreeNodesModel>, SubTree remapping and
/// `_autoremap`) and rejects, with file, line and what was expected: malformed XML, unknown
/// node IDs (listing close matches), attributes that are not declared ports, wrong numbers of
/// children, unknown or recursive SubTrees, scripts that do not parse, literals that do not
/// convert to their port's type, and blackboard entries used with two different types.
class NodeFactory
{
public:
  /// Registers the built-in nodes (see builtin_nodes.h).
  NodeFactory();
  ~NodeFactory();
  NodeFactory(const NodeFactory&) = delete;
  NodeFactory& operator=(const NodeFactory&) = delete;

  /// Registers node class T under `id`. T derives from one of the node bases, has a
  /// constructor (name, config) or (name), and optionally a static providedPorts().
  template <typename T>
  void registerNodeType(const std::string& id, std::string description = {})
  {
    registerNodeType<T>(makeManifest<T>(id, std::move(description)));
  }
  template <typename T>
  void registerNodeType(const NodeManifest& manifest)
  {
    static_assert(std::is_base_of_v<TreeNode, T>, "T must derive from adaptive_bt::TreeNode");
    registerBuilder(manifest,
                    [](const std::string& name, const NodeConfig& config) -> std::unique_ptr<TreeNode>
                    {
                      if constexpr (std::is_constructible_v<T, const std::string&, const NodeConfig&>)
                        return std::make_unique<T>(name, config);
                      else
                        return std::make_unique<T>(name);
                    });
  }

  /// Registers a builder; throws LogicError if the ID is taken or the manifest is incomplete.
  void registerBuilder(const NodeManifest& manifest, NodeBuilder builder);
  void unregisterBuilder(const std::string& id);

  using SimpleTickFunctor = std::function<NodeStatus(TreeNode&)>;
  /// A synchronous action from a function (SUCCESS or FAILURE).
  void registerSimpleAction(const std::string& id, SimpleTickFunctor tick, PortsList ports = {});
  /// A condition from a function.
  void registerSimpleCondition(const std::string& id, SimpleTickFunctor tick, PortsList ports = {});

  bool isRegistered(StringView id) const;
  const NodeManifest* manifest(StringView id) const;
  /// Registered IDs, sorted.
  std::vector<std::string> registeredIDs() const;

  /// Makes `name` usable in scripts and enum-typed ports with the given value.
  void registerScriptingEnum(const std::string& name, int value);
  const ScriptingEnums& scriptingEnums() const { return *enums_; }

  void registerExpander(const std::string& tag, XmlExpander expander);
  bool hasExpander(StringView tag) const;

  /// Declares, for Groot2, the model (kind, ports, description) of an element that is no node
  /// type: a macro element (<AdaptiveTask>) or an element only its expander reads (its
  /// <Strategy>...). treeNodesModelXml() and nodeModel() give it like a node type's; loading
  /// does not use it. Replaces an earlier model of the same ID; an ID of a node type is a
  /// LogicError.
  void registerElementModel(NodeManifest model);
  const NodeManifest* elementModel(StringView id) const;

  /// Resolves `<include ros_pkg="P" path="..."/>`: returns the folder of package P.
  /// Without a resolver such includes are a load error.
  void setPackageResolver(std::function<std::string(const std::string& package)> resolver);

  /// Adds the <BehaviorTree> definitions of a document to the factory, for createTree().
  void registerBehaviorTreeFromText(const std::string& xml, const std::string& file_name = {});
  void registerBehaviorTreeFromFile(const std::string& path);
  std::vector<std::string> registeredBehaviorTrees() const;
  void clearRegisteredBehaviorTrees();

  /// Loads a document and instantiates its main tree (main_tree_to_execute, or its only
  /// tree). The document's trees are not kept in the factory.
  Tree createTreeFromText(const std::string& xml, Blackboard::Ptr blackboard = nullptr,
                          const std::string& file_name = {}) const;
  Tree createTreeFromFile(const std::string& path, Blackboard::Ptr blackboard = nullptr) const;
  /// Instantiates a tree registered with registerBehaviorTreeFrom*().
  Tree createTree(const std::string& tree_id, Blackboard::Ptr blackboard = nullptr) const;

  /// Loads and validates a document and returns it as XML with every macro element expanded.
  std::string expandToXml(const std::string& xml, const std::string& file_name = {}) const;

  /// The <TreeNodesModel> of the registered nodes and element models (Groot2 reads it).
  std::string treeNodesModelXml(bool include_builtin = true) const;
  /// The model entry of one registered node type or element model (`<Action ID="...">` with
  /// its ports), as treeNodesModelXml() writes it; throws LogicError for an unknown ID.
  XmlElement nodeModel(StringView id) const;

  /// The clock trees run on (default: the steady clock).
  void setClock(std::shared_ptr<const Clock> clock) { clock_ = std::move(clock); }
  const std::shared_ptr<const Clock>& clock() const { return clock_; }

  /// Keeps `object` alive as long as the factory and every tree created from it (used for
  /// plugin libraries whose code the registered builders run).
  void addKeepAlive(std::shared_ptr<void> object) { keep_alive_.push_back(std::move(object)); }

  struct Registration
  {
    std::shared_ptr<const NodeManifest> manifest;
    NodeBuilder builder;
  };
  const Registration* registration(StringView id) const;

  /// One loaded document: its trees, subtree port models and main tree.
  struct Library
  {
    std::map<std::string, std::shared_ptr<const XmlElement>> trees;
    std::map<std::string, PortsList> subtree_models;
    std::string main_tree;
  };

private:
  friend class TreeBuilder;
  Library loadDocument(const std::string& xml, const std::string& file_name) const;
  Tree instantiate(const Library& library, const std::string& tree_id, Blackboard::Ptr blackboard) const;

  // Declared first so it is destroyed last: the builders below may live in plugin libraries.
  std::vector<std::shared_ptr<void>> keep_alive_;
  std::unordered_map<std::string, Registration> registry_;
  std::unordered_map<std::string, XmlExpander> expanders_;
  std::map<std::string, NodeManifest> element_models_;
  std::shared_ptr<ScriptingEnums> enums_;
  std::function<std::string(const std::string&)> package_resolver_;
  Library registered_trees_;
  std::shared_ptr<const Clock> clock_;
};

/// Edit distance, for "did you mean" suggestions.
size_t editDistance(StringView a, StringView b);
/// Up to `max` candidates close to `word` (small edit distance or sharing a prefix).
std::vector<std::string> closeMatches(StringView word, const std::vector<std::string>& candidates, size_t max = 5);

}  // namespace adaptive_bt
