#pragma once
// A whole file in memory, read as ASCII tokens or as raw binary values, with the position
// (line, byte offset) for messages. Every read that runs past the end of the file fails with
// Exit::bad_input naming what was expected, which is how a truncated file is refused.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "libdel/core/error.hpp"

namespace del::meshimport {

class Scanner {
 public:
  explicit Scanner(const std::string& path);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool at_end() {
    skip_space();
    return pos_ >= data_.size();
  }
  [[nodiscard]] std::size_t offset() const { return pos_; }
  [[nodiscard]] const std::string& bytes() const { return data_; }
  /// 1-based line of the current position (counted on demand; used only in messages).
  [[nodiscard]] long line() const;
  /// "file.msh line 12" (ASCII) or "file.msh byte 4096" (binary parts).
  [[nodiscard]] std::string where(bool binary = false) const;

  /// Next whitespace-separated token; "" at the end of the file. `comment` starts a comment
  /// running to the end of the line ('\0': none).
  std::string_view token(char comment = '\0');
  /// Next token; fails naming `what` at the end of the file.
  std::string_view need(const char* what, char comment = '\0');
  long long integer(const char* what, char comment = '\0');
  double number(const char* what, char comment = '\0');
  /// The rest of the current line (without the newline), the position moves to the next line.
  std::string_view rest_of_line();
  /// Skips exactly one newline (after a binary block's header line).
  void skip_newline();

  /// Raw little-endian value as the writing machine stored it (Gmsh binary files are native).
  template <class T>
  T binary(const char* what) {
    DEL_REQUIRE(pos_ + sizeof(T) <= data_.size(),
                path_ << ": file ends at byte " << data_.size() << " where " << what << " was expected (truncated?)");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  /// Moves the position to just after the next occurrence of `marker`; false when absent.
  bool skip_past(std::string_view marker);

 private:
  void skip_space(char comment = '\0');
  std::string path_;
  std::string data_;
  std::size_t pos_ = 0;
};

}  // namespace del::meshimport
