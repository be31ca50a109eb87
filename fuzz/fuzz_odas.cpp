// libFuzzer target: the ODAS SSL JSON readers — the whole-file one (core/odas_reader.h) and the
// stream one (core/odas_stream.h), fed the same bytes in two chunks split where the first byte
// says.
#include <string_view>

#include "core/error.h"
#include "core/odas_reader.h"
#include "core/odas_stream.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    diffloc::ParseOdasSsl(text, "fuzz", {});
  } catch (const diffloc::InputError&) {
  }
  diffloc::OdasStreamParser stream("fuzz", {}, [](const diffloc::OdasHop&) {},
                                   [](const std::string&) {});
  const std::size_t split = size == 0 ? 0 : data[0] % (size + 1);
  stream.Feed(std::string_view(text).substr(0, split));
  stream.Feed(std::string_view(text).substr(split));
  stream.End();
  return 0;
}
