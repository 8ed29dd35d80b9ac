// libFuzzer target: the XML loader (parse, validate, instantiate, tick, halt).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  abt_fuzz::xmlLoaderInput(data, size);
  return 0;
}
