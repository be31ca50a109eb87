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
  // When given, asked about ten times a second: true ends the reading (another stream ended).
  std::function<bool()> stop;
};

// Reads `source` (given as `option` on the command line, which errors name) until SIGINT or SIGTERM
// (caught while any stream is read; the previous handlers come back after the last), the end of
// standard input, `idle_s` seconds without a byte (0: no such limit) or events.stop. Several
// streams may be read at once, each on its own thread; one signal ends them all. Connections and
// drops are noted on `notes`. Throws InputError for a file that cannot be opened or an address that
// cannot be listened on.
void ReadByteStream(const std::string& option, const std::string& source, double idle_s,
                    const ByteStreamEvents& events, std::ostream& notes);

}  // namespace diffloc
