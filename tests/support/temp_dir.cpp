#include "tests/support/temp_dir.hpp"

#include <stdlib.h>  // mkdtemp (POSIX)

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace del::test {

TempDir::TempDir(const std::string& tag) {
  const std::string pattern = (std::filesystem::temp_directory_path() / ("del-" + tag + "-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (::mkdtemp(name.data()) == nullptr)
    throw std::system_error(errno, std::generic_category(), "TempDir: mkdtemp " + pattern);
  path_ = name.data();
}

TempDir::~TempDir() {
  std::error_code ec;  // a destructor must not throw; a leftover folder in /tmp is harmless
  std::filesystem::remove_all(path_, ec);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace del::test
