// libFuzzer target: zermelo::fuzz::windCsv (see fuzz_entry.h); a broken invariant aborts.
#include "fuzz_entry.h"

#include "fuzz_main.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return zermelo::fuzz::report(zermelo::fuzz::windCsv(data, size));
}
