#pragma once

#include <vector>

#include "adaptive_bt/core/node_manifest.h"
#include "adaptive_bt/plugin_catalog.h"

namespace adaptive_bt
{
/// The Groot2 models of <AdaptiveTask> and of the elements inside it, so that a tree with
/// adaptive tasks opens and edits in Groot2 (docs/engine.md, "Groot2"):
/// - `AdaptiveTask`: a Control node; its attributes (but `name`, every node's instance name)
///   are input ports, with the parser's defaults;
/// - `Selector`, `Estimator`, `Strategy`: Action nodes; `TaskCondition`, `StrategyCondition`:
///   Condition nodes. Their ports are `type` (the lookup name) and the parameters: those every
///   plugin of that base reads (Strategy::commonParameters(), Condition::commonParameters())
///   and the union of what each class of that base known to `catalog` declares
///   (PluginCatalog::declaredParameters()). A port declared by several classes says which,
///   with each one's meaning. Defaults are in the descriptions, not `default` attributes:
///   Groot2 writes a port's default into a new node, and a parameter of one class in an
///   element of another is a load error;
/// - `Setup`, `Exit`, `Recovery`: Decorator nodes (exactly one child, as the parser wants).
/// AdaptiveRuntime::install() registers them (NodeFactory::registerElementModel()).
std::vector<NodeManifest> adaptiveTaskElementModels(const PluginCatalog& catalog);

}  // namespace adaptive_bt
