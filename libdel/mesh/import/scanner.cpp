#include "libdel/mesh/import/scanner.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace del::meshimport {

Scanner::Scanner(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  DEL_REQUIRE(in, "cannot open mesh file '" << path << "'");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0, std::ios::beg);
  data_.resize(size);
  in.read(data_.data(), static_cast<std::streamsize>(size));
  DEL_REQUIRE(in.gcount() == static_cast<std::streamsize>(size), "cannot read mesh file '" << path << "'");
  DEL_REQUIRE(!data_.empty(), path << ": the file is empty");
}

long Scanner::line() const {
  return 1 + static_cast<long>(
                 std::count(data_.begin(), data_.begin() + static_cast<long>(std::min(pos_, data_.size())), '\n'));
}

std::string Scanner::where(bool binary) const {
  std::ostringstream os;
  if (binary)
    os << path_ << " byte " << pos_;
  else
    os << path_ << " line " << line();
  return os.str();
}

void Scanner::skip_space(char comment) {
  const std::size_t n = data_.size();
  while (pos_ < n) {
    const char c = data_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++pos_;
    } else if (comment != '\0' && c == comment) {
      while (pos_ < n && data_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

std::string_view Scanner::token(char comment) {
  skip_space(comment);
  const std::size_t start = pos_, n = data_.size();
  while (pos_ < n) {
    const char c = data_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') break;
    ++pos_;
  }
  return std::string_view(data_).substr(start, pos_ - start);
}

std::string_view Scanner::need(const char* what, char comment) {
  const auto t = token(comment);
  DEL_REQUIRE(!t.empty(), path_ << ": file ends where " << what << " was expected (truncated?)");
  return t;
}

long long Scanner::integer(const char* what, char comment) {
  const auto t = need(what, comment);
  long long v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  DEL_REQUIRE(ec == std::errc() && p == t.data() + t.size(),
              where() << ": '" << t << "' is not an integer (" << what << ")");
  return v;
}

double Scanner::number(const char* what, char comment) {
  const auto t = need(what, comment);
  double v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  DEL_REQUIRE(ec == std::errc() && p == t.data() + t.size(), where()
                                                                 << ": '" << t << "' is not a number (" << what << ")");
  return v;
}

std::string_view Scanner::rest_of_line() {
  const std::size_t start = pos_, n = data_.size();
  while (pos_ < n && data_[pos_] != '\n') ++pos_;
  std::string_view s = std::string_view(data_).substr(start, pos_ - start);
  if (pos_ < n) ++pos_;
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

void Scanner::skip_newline() {
  while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\r')) ++pos_;
  if (pos_ < data_.size() && data_[pos_] == '\n') ++pos_;
}

bool Scanner::skip_past(std::string_view marker) {
  const auto at = data_.find(marker, pos_);
  if (at == std::string::npos) return false;
  pos_ = at + marker.size();
  return true;
}

}  // namespace del::meshimport
