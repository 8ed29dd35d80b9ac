#include "adaptive_bt/plugin_loader.h"

#include <pluginlib/class_loader.hpp>

namespace adaptive_bt
{
struct PluginLoader::Impl
{
  // Created on first use: constructing a class loader crawls ROS_PACKAGE_PATH.
  std::shared_ptr<pluginlib::ClassLoader<NodeLibrary>> node_libraries;
  std::vector<std::shared_ptr<NodeLibrary>> loaded;

  pluginlib::ClassLoader<NodeLibrary>& nodeLoader()
  {
    if (!node_libraries)
      node_libraries = std::make_shared<pluginlib::ClassLoader<NodeLibrary>>("adaptive_bt", "adaptive_bt::NodeLibrary");
    return *node_libraries;
  }
};

PluginLoader::PluginLoader() : impl_(std::make_unique<Impl>()) {}

PluginLoader::~PluginLoader() = default;

std::vector<std::string> PluginLoader::declaredNodeLibraries() const
{
  try
  {
    return impl_->nodeLoader().getDeclaredClasses();
  }
  catch (const std::exception&)
  {
    return {};
  }
}

void PluginLoader::loadNodeLibrary(const std::string& lookup_name, NodeFactory& factory)
{
  std::shared_ptr<NodeLibrary> library;
  try
  {
    library = impl_->nodeLoader().createSharedInstance(lookup_name);
  }
  catch (const std::exception& ex)
  {
    std::string declared;
    for (const auto& name : declaredNodeLibraries())
      declared += (declared.empty() ? "" : ", ") + name;
    throw RuntimeError("cannot load node library '" + lookup_name + "': " + ex.what() +
                       (declared.empty() ? std::string("; no node libraries are declared (is the plugin package on "
                                                       "ROS_PACKAGE_PATH and its devel space on CMAKE_PREFIX_PATH?)")
                                         : "; declared node libraries: " + declared));
  }
  library->registerNodes(factory, lookup_name);
  impl_->loaded.push_back(library);
  // Trees built from the factory run code of this library: keep the instance and the class
  // loader (which holds the shared library open) alive as long as they are.
  factory.addKeepAlive(library);
  factory.addKeepAlive(impl_->node_libraries);
}

}  // namespace adaptive_bt
