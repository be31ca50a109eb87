#include "core/atomic_file.h"

#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "core/error.h"

namespace diffloc {
namespace {

std::filesystem::path TemporarySibling(const std::filesystem::path& path) {
  // The suffix only has to avoid collisions between concurrent writers; it never affects results.
  std::random_device device;
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(device() % 1000000u);
  return tmp;
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write) {
  const std::filesystem::path tmp = TemporarySibling(path);
  try {
    write(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw InputError(path.string() + ": cannot write file: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  WriteFileAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) throw InputError(path.string() + ": write failed");
  });
}

}  // namespace diffloc
