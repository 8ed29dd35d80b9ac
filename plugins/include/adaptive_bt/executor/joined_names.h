#pragma once

#include <string>
#include <vector>

namespace adaptive_bt
{
/// "a, b, c" for a message that lists what there is (the trees a document defines, the
/// declared plugins); "(none)" for an empty list, so the message never ends in a bare colon.
inline std::string joinedNames(const std::vector<std::string>& names)
{
  std::string out;
  for (const std::string& name : names)
    out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? std::string("(none)") : out;
}

}  // namespace adaptive_bt
