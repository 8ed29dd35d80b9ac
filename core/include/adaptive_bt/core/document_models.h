#pragma once

#include <string>

#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/xml_document.h"

namespace adaptive_bt
{
/// The <TreeNodesModel> a BT.CPP v4 document needs to open and edit in Groot2 (docs/engine.md,
/// "Groot2"): the model of every node type and element (NodeFactory::registerElementModel())
/// its <BehaviorTree>s use, as `factory` has them (nodeModel()), but built-in nodes, which
/// Groot2 knows; and a <SubTree ID="..."> model per subtree used, whose ports are those of the
/// document's own model for it (kept as written: their descriptions and defaults are the
/// author's) plus one per remapped attribute not declared yet (input_port for a literal,
/// inout_port for a {key}). A node of one of the document's strategies (`<name>.<Local>` for a
/// <Strategy name="name">, registered only when its task is instantiated) gets an Action model
/// with the ports of its use, the same way. Entries: the factory's node types sorted by ID, then
/// the strategies' nodes sorted by ID, then the subtrees. Throws LoadError (file, line) for an
/// element that is none of these, i.e. a node library that was not loaded.
XmlElement documentNodesModel(const NodeFactory& factory, const XmlElement& document);

/// `text` with its <TreeNodesModel> element replaced by `model` (or, when it has none,
/// `model` inserted before </root>), everything else as it was, comments included.
std::string withTreeNodesModel(const std::string& text, const XmlElement& model, const std::string& file_name);

}  // namespace adaptive_bt
