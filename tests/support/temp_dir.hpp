#pragma once
// A scratch folder for one test, made unique by mkdtemp and removed with everything in it when
// the test is done, and the whole-file read the tests use on what programs wrote there.
#include <filesystem>
#include <string>

namespace del::test {

class TempDir {
 public:
  /// Makes <system temp>/del-<tag>-XXXXXX.
  explicit TempDir(const std::string& tag = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// The path of `name` inside the folder, as a string for command lines.
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The whole content of a file; empty when it cannot be read.
std::string read_text(const std::filesystem::path& file);

}  // namespace del::test
