#pragma once
// A scratch directory for one test binary's run, removed at the end:
// $TMPDIR/traj_TAG_PID, with helpers to name and write files in it.
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace traj::test {

struct ScratchDir {
  std::filesystem::path dir;
  explicit ScratchDir(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() / ("traj_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~ScratchDir() { std::filesystem::remove_all(dir); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  // The path of `name` in it.
  std::string file(const std::string& name) const { return (dir / name).string(); }
  // Writes `text` to `name` (its directories created); returns the path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
};

}  // namespace traj::test
