#include "adaptive_bt/core/blackboard.h"

#include <algorithm>

namespace adaptive_bt
{
Blackboard* Blackboard::rootBlackboard()
{
  Blackboard* bb = this;
  while (bb->parent_)
    bb = bb->parent_.get();
  return bb;
}

Blackboard::Entry* Blackboard::getEntry(StringView key)
{
  if (!key.empty() && key.front() == '@')
    return rootBlackboard()->getEntry(key.substr(1));

  if (!storage_.empty())
  {
    auto it = storage_.find(std::string(key));
    if (it != storage_.end())
      return it->second.get();
  }
  if (parent_)
  {
    if (!internal_to_external_.empty())
    {
      auto remap = internal_to_external_.find(std::string(key));
      if (remap != internal_to_external_.end())
        return parent_->getEntry(remap->second);
    }
    if (autoremapping_ && !isPrivateKey(key))
      return parent_->getEntry(key);
  }
  return nullptr;
}

Blackboard::Entry* Blackboard::createEntry(StringView key, const TypeInfo& info)
{
  if (!key.empty() && key.front() == '@')
    return rootBlackboard()->createEntry(key.substr(1), info);

  const std::string k(key);
  auto it = storage_.find(k);
  if (it != storage_.end())
  {
    const TypeInfo& prev = it->second->info;
    if (prev.type() != info.type() && prev.isStronglyTyped() && info.isStronglyTyped())
      throw LogicError("blackboard entry [" + k + "]: once declared, the type of an entry shall not change. " +
                       "Previously declared type [" + prev.typeName() + "], current type [" + info.typeName() + "]");
    if (!prev.isStronglyTyped() && info.isStronglyTyped() && it->second->value.empty())
      it->second->info = info;
    return it->second.get();
  }
  auto remap = internal_to_external_.find(k);
  if (remap != internal_to_external_.end())
  {
    if (!parent_)
      throw RuntimeError("blackboard entry [" + k + "] is remapped but the blackboard has no parent");
    return parent_->createEntry(remap->second, info);
  }
  if (autoremapping_ && !isPrivateKey(key) && parent_)
    return parent_->createEntry(key, info);

  auto entry = std::make_unique<Entry>();
  entry->info = info;
  Entry* raw = entry.get();
  storage_.emplace(k, std::move(entry));
  return raw;
}

void Blackboard::setAny(StringView key, Any value, const TypeInfo& info_if_new)
{
  Entry* entry = getEntry(key);
  if (!entry)
  {
    entry = createEntry(key, info_if_new);
    entry->value = std::move(value);
    entry->sequence_id++;
    return;
  }
  const TypeInfo& info = entry->info;
  if (entry->value.empty() && !info.isStronglyTyped())
  {
    entry->value = std::move(value);
  }
  else if (info.isStronglyTyped() && value.isString() && info.type() != typeid(std::string))
  {
    entry->value = info.parseString(value.rawString());
  }
  else if (info.isStronglyTyped() && info.type() != value.type() && !value.empty())
  {
    if (value.isNumber() && (entry->value.isNumber() || info.converter()))
    {
      if (entry->value.empty())
        entry->value = info.parseString("0");
      value.copyInto(entry->value);
    }
    else
    {
      throw LogicError("Blackboard::set(" + std::string(key) +
                       "): once declared, the type of an entry shall not change. Declared type [" + info.typeName() +
                       "], type written [" + demangle(value.type()) + "]");
    }
  }
  else
  {
    entry->value = std::move(value);
  }
  entry->sequence_id++;
}

void Blackboard::unset(StringView key)
{
  storage_.erase(std::string(key));
}

void Blackboard::addSubtreeRemapping(StringView internal, StringView external)
{
  internal_to_external_[std::string(internal)] = std::string(external);
}

std::vector<std::string> Blackboard::localKeys() const
{
  std::vector<std::string> keys;
  keys.reserve(storage_.size());
  for (const auto& kv : storage_)
    keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::string Blackboard::debugString() const
{
  std::string out;
  for (const auto& key : localKeys())
  {
    const Entry& e = *storage_.at(key);
    out += key + " (" + e.info.typeName() + "): " + e.value.toString() + "\n";
  }
  return out;
}

}  // namespace adaptive_bt
