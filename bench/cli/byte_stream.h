// diffloc: a byte stream named on the command line, read as it comes (`live --odas`, `doa
// --stream`): "-" (standard input, until it closes), a file (followed as it grows) or
// "tcp://HOST:PORT" (diffloc listens; one connection at a time, the next awaited when one drops).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace diffloc {

struct ByteStreamEvents {
  std::function<void(std::string_view)> bytes;  // the next bytes, as they arrive
  std::function<void()> ended;                  // standard input or a connection closed
};

// Reads `source` (given as `option` on the command line, which errors name) until SIGINT or SIGTERM
// (caught while it reads; the previous handlers come back), the end of standard input, or `idle_s`
// seconds without a byte (0: no such limit). Connections and drops are noted on `notes`. Throws
// InputError for a file that cannot be opened or an address that cannot be listened on.
void ReadByteStream(const std::string& option, const std::string& source, double idle_s,
                    const ByteStreamEvents& events, std::ostream& notes);

}  // namespace diffloc
