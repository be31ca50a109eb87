// Helpers shared by the tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenarios/scenario.h"

namespace diffloc::testing {

// A fresh empty folder under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    std::random_device device;
    path_ = std::filesystem::temp_directory_path() /
            ("diffloc-test-" + std::to_string(device()) + std::to_string(device()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A scenario's YAML: a static source at `source` ("x, y, z") in the paper's room, heard by the
// robot at (3.5, 1.4, 0.6) for `duration_s`, then `extra` (more top-level keys, e.g. a frontend).
inline std::string PaperRoomScene(const std::string& name, int duration_s,
                                  const std::string& source, const std::string& extra = "") {
  return "name: " + name + "\nduration_s: " + std::to_string(duration_s) +
         "\nroom:\n  builtin: paper\nsource:\n  position: [" + source +
         "]\nrobot:\n  position: [3.5, 1.4, 0.6]\n" + extra;
}

// The message of the InputError that `f()` throws; a test failure, and "", when it throws none.
template <class F>
std::string InputErrorMessage(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// Options{} passes IsValid, and Options{} changed by `spoil` fails it with exactly `message`
// (which names the key and the value).
template <class Options, class Spoil>
void ExpectValidDefaultsAndMessage(Spoil spoil, const std::string& message) {
  std::string why;
  EXPECT_TRUE(Options{}.IsValid(&why)) << why;
  Options spoiled;
  spoil(spoiled);
  EXPECT_FALSE(spoiled.IsValid(&why));
  EXPECT_EQ(why, message);
}

// The built-in scenario `name`, cut to its first `duration_s` seconds (a test's short run).
inline Scenario ShortBuiltin(const std::string& name, double duration_s) {
  Scenario s = LoadScenario(name);
  s.duration_s = duration_s;
  return s;
}

// The shared real meshes (../shared/data), or an empty path when that folder is absent.
inline std::filesystem::path SharedData() {
  const std::filesystem::path p = DIFFLOC_SHARED_DATA;
  return std::filesystem::is_directory(p) ? p : std::filesystem::path();
}

}  // namespace diffloc::testing
