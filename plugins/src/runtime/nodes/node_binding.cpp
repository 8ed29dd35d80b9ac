#include "node_binding.h"

#include <chrono>

namespace adaptive_bt::runtime
{
double secondsOf(const TreeNode& node)
{
  const Clock* c = node.clock();
  return c ? std::chrono::duration<double>(c->now()).count() : 0.0;
}

std::string literalPort(const NodeConfig& config, const std::string& node_id, const std::string& port)
{
  const std::string* text = findRemap(config.input_ports, port);
  if (!text || text->empty())
    throw RuntimeError(node_id + " '" + config.path + "': port '" + port + "' is required");
  if (TreeNode::getRemappedKey(port, *text))
    throw RuntimeError(node_id + " '" + config.path + "': port '" + port +
                       "' must be written literally (the node is bound to it when the tree is built), found '" +
                       *text + "'");
  return *text;
}

}  // namespace adaptive_bt::runtime
