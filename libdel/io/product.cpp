#include "libdel/io/product.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>

#include "libdel/core/error.hpp"
#include "libdel/core/version.hpp"

namespace del::io {
namespace fs = std::filesystem;

std::string new_uuid() {
  std::random_device rd;
  std::mt19937_64 gen((static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^
                      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::uint64_t hi = gen(), lo = gen();
  hi = (hi & 0xffffffffffff0fffULL) | 0x0000000000004000ULL;  // version 4
  lo = (lo & 0x3fffffffffffffffULL) | 0x8000000000000000ULL;  // variant 10
  char buf[40];
  std::snprintf(buf, sizeof buf, "%08x-%04x-%04x-%04x-%012llx", static_cast<unsigned>(hi >> 32),
                static_cast<unsigned>((hi >> 16) & 0xffff), static_cast<unsigned>(hi & 0xffff),
                static_cast<unsigned>(lo >> 48), static_cast<unsigned long long>(lo & 0xffffffffffffULL));
  return buf;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::string tmp_name = ".";  // by append: GCC 12 warns falsely on "." + string (PR 105651)
  tmp_name.append(p.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  const fs::path tmp = dir / tmp_name;
  {
    std::ofstream f(tmp);
    DEL_REQUIRE(f.good(), path << ": cannot write (folder missing or not writable?)");
    f << text;
    DEL_CHECK(f.good(), path << ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) fs::remove(tmp, ec);
  DEL_CHECK(!ec, path << ": cannot rename the finished file into place");
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

OutputFile::OutputFile(std::string path, const std::string& schema_name, int schema_version, const Provenance& prov)
    : path_(std::move(path)), uuid_(new_uuid()) {
  const fs::path p(path_);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  DEL_REQUIRE(fs::is_directory(dir), path_ << ": output folder '" << dir.string() << "' does not exist");
  // Same folder, so the final rename is atomic; a dot name so globs and make ignore it.
  std::string tmp_name = ".";  // built by append: GCC 12 warns falsely on "." + string (PR 105651)
  tmp_name.append(p.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  tmp_path_ = (dir / tmp_name).string();
  file_.emplace(h5::File::create(tmp_path_));
  write_contract(file_->root(), schema_name, schema_version, uuid_, prov);
}

void write_contract(const h5::Group& r, const std::string& schema_name, int schema_version, const std::string& uuid,
                    const Provenance& prov) {
  r.set_attr("schema", schema_name + "/" + std::to_string(schema_version));
  r.set_attr("uuid", uuid);
  r.set_attr("producer", prov.program + " " + del::version + " (git " + del::git_revision + ")");
  r.set_attr("command_line", prov.command_line);
  r.set_attr("created", utc_now());
  r.set_attr("config", prov.config);
}

OutputFile::~OutputFile() {
  if (!committed_) {
    file_.reset();
    std::error_code ec;
    fs::remove(tmp_path_, ec);
  }
}

void OutputFile::add_input(const std::string& role, const InputFile& input) const {
  root().set_attr("input." + role + ".uuid", input.uuid());
  root().set_attr("input." + role + ".path", input.path());
}

void OutputFile::commit() {
  file_->close();
  file_.reset();
  std::error_code ec;
  fs::rename(tmp_path_, path_, ec);
  DEL_CHECK(!ec, path_ << ": cannot rename the finished file into place: " << ec.message());
  committed_ = true;
}

InputFile::InputFile(std::string path, const std::string& schema_name, int max_version)
    : path_(std::move(path)), file_(h5::File::open_read(path_)) {
  const auto& r = file_.root();
  DEL_REQUIRE(r.has_attr("schema"), path_ << ": no 'schema' attribute: not a product of this toolchain"
                                          << " (expected " << schema_name << ")");
  const std::string s = r.attr_string("schema");
  const auto slash = s.rfind('/');
  const std::string name = s.substr(0, slash);
  DEL_REQUIRE(slash != std::string::npos && name == schema_name,
              path_ << ": schema is '" << s << "', expected '" << schema_name << "/<version>'");
  try {
    version_ = std::stoi(s.substr(slash + 1));
  } catch (const std::exception&) {
    DEL_FAIL(bad_input, path_ << ": schema '" << s << "' has no version number");
  }
  DEL_REQUIRE(version_ >= 1 && version_ <= max_version, path_ << ": schema " << s << " is version " << version_
                                                              << ", this build reads " << schema_name
                                                              << " up to version " << max_version);
  DEL_REQUIRE(r.has_attr("uuid"), path_ << ": no 'uuid' attribute");
  uuid_ = r.attr_string("uuid");
}

std::string InputFile::input_uuid(const std::string& role) const {
  const std::string key = "input." + role + ".uuid";
  return root().has_attr(key) ? root().attr_string(key) : std::string{};
}

void InputFile::require_made_from(const std::string& role, const InputFile& parent) const {
  const std::string u = input_uuid(role);
  DEL_REQUIRE(u == parent.uuid(), path_ << " was made from " << role << " file "
                                        << (u.empty() ? std::string("(none recorded)") : u) << ", not from "
                                        << parent.path() << " (uuid " << parent.uuid() << "): remake it from "
                                        << parent.path());
}

}  // namespace del::io
