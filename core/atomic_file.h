// diffloc: writing result files so that an interrupted run never leaves a half-written one.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace diffloc {

// Writes `content` to `path` through a temporary file in the same folder that is renamed over
// `path` only once it is complete. Throws InputError when the folder cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Same contract, for writers that produce the file themselves (e.g. assimp's exporter): `write`
// receives the temporary path and must create the whole file there or throw.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace diffloc
