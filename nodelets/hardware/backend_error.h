#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace adaptive_bt::nodelets
{
/// An exception thrown by a Hardware backend, with the call that threw ("write()").
class BackendError : public std::runtime_error
{
public:
  BackendError(std::string call, const std::string& what) : std::runtime_error(what), call_(std::move(call)) {}
  const std::string& call() const { return call_; }

private:
  std::string call_;
};

/// Runs one call into the backend; whatever it throws comes back as a BackendError naming
/// `call`, so the nodelet can latch a fault that says where it happened.
template <class Call>
decltype(auto) callBackend(const char* call, Call&& f)
{
  try
  {
    return f();
  }
  catch (const std::exception& ex)
  {
    throw BackendError(call, ex.what());
  }
  catch (...)
  {
    throw BackendError(call, "an exception that is not a std::exception");
  }
}

}  // namespace adaptive_bt::nodelets
