#include "adaptive_bt/plugin_loader.h"

#include <pluginlib/class_loader.hpp>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/strategy.h"
#include "adaptive_bt/strategy_selector.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt
{
struct PluginLoader::Impl
{
  // Created on first use: constructing a class loader crawls ROS_PACKAGE_PATH.
  std::shared_ptr<pluginlib::ClassLoader<NodeLibrary>> node_libraries;
  std::vector<std::shared_ptr<NodeLibrary>> loaded;
  std::shared_ptr<pluginlib::ClassLoader<Strategy>> strategies;
  std::shared_ptr<pluginlib::ClassLoader<Condition>> conditions;
  std::shared_ptr<pluginlib::ClassLoader<StrategySelector>> selectors;
  std::shared_ptr<pluginlib::ClassLoader<TaskStateEstimator>> estimators;

  template <typename T>
  pluginlib::ClassLoader<T>& loader(std::shared_ptr<pluginlib::ClassLoader<T>>& slot, const std::string& base)
  {
    if (!slot)
      slot = std::make_shared<pluginlib::ClassLoader<T>>("adaptive_bt", base);
    return *slot;
  }

  /// An instance of `name` that keeps its class loader (and so its shared library) alive: the
  /// instance is destroyed first, then the loader it came from, however long it outlives the
  /// PluginLoader.
  template <typename T>
  static std::shared_ptr<void> create(std::shared_ptr<pluginlib::ClassLoader<T>>& slot, const std::string& base,
                                      const std::string& name, Impl& impl)
  {
    impl.loader(slot, base);
    using Holder = std::pair<std::shared_ptr<pluginlib::ClassLoader<T>>, std::shared_ptr<T>>;
    auto holder = std::make_shared<Holder>(slot, nullptr);
    holder->second = slot->createSharedInstance(name);
    if (!holder->second)
      return nullptr;
    // Aliasing: points at the instance, owns the pair (the pair destroys .second before .first).
    return std::shared_ptr<T>(holder, holder->second.get());
  }

  pluginlib::ClassLoader<NodeLibrary>& nodeLoader()
  {
    if (!node_libraries)
      node_libraries = std::make_shared<pluginlib::ClassLoader<NodeLibrary>>("adaptive_bt", "adaptive_bt::NodeLibrary");
    return *node_libraries;
  }
};

PluginLoader::PluginLoader() : impl_(std::make_shared<Impl>()) {}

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

void PluginLoader::installInto(PluginCatalog& catalog)
{
  // The catalog may outlive this loader (a runtime keeps it): it shares the loaders.
  std::shared_ptr<Impl> impl = impl_;
  catalog.setFallback(
      [impl](const std::string& base, const std::string& name) -> std::shared_ptr<void>
      {
        if (base == "adaptive_bt::Strategy")
          return Impl::create(impl->strategies, base, name, *impl);
        if (base == "adaptive_bt::Condition")
          return Impl::create(impl->conditions, base, name, *impl);
        if (base == "adaptive_bt::StrategySelector")
          return Impl::create(impl->selectors, base, name, *impl);
        if (base == "adaptive_bt::TaskStateEstimator")
          return Impl::create(impl->estimators, base, name, *impl);
        return nullptr;
      },
      [impl](const std::string& base) -> std::vector<std::string>
      {
        try
        {
          if (base == "adaptive_bt::Strategy")
            return impl->loader(impl->strategies, base).getDeclaredClasses();
          if (base == "adaptive_bt::Condition")
            return impl->loader(impl->conditions, base).getDeclaredClasses();
          if (base == "adaptive_bt::StrategySelector")
            return impl->loader(impl->selectors, base).getDeclaredClasses();
          if (base == "adaptive_bt::TaskStateEstimator")
            return impl->loader(impl->estimators, base).getDeclaredClasses();
        }
        catch (const std::exception&)
        {
        }
        return {};
      });
}

void PluginLoader::loadNodeLibrary(const std::string& lookup_name, NodeFactory& factory)
{
  static const ResourceRegistry kNoResources;
  loadNodeLibrary(lookup_name, factory, kNoResources);
}

void PluginLoader::loadNodeLibrary(const std::string& lookup_name, NodeFactory& factory,
                                   const ResourceRegistry& resources)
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
  try
  {
    library->registerNodes(factory, lookup_name, resources);
  }
  catch (const std::exception& ex)
  {
    throw RuntimeError("node library '" + lookup_name + "' failed to register its nodes: " + ex.what());
  }
  impl_->loaded.push_back(library);
  // Trees built from the factory run code of this library: keep the instance and the class
  // loader (which holds the shared library open) alive as long as they are.
  factory.addKeepAlive(library);
  factory.addKeepAlive(impl_->node_libraries);
}

}  // namespace adaptive_bt
