#pragma once
// The file contract of docs/architecture.md: every product is one HDF5 file, written atomically
// (temporary name in the same folder, renamed on commit), whose root carries
//   schema        "del.<kind>/<version>"     e.g. "del.wing/1"
//   uuid          new for every file
//   producer      "<program> <version> (git <rev>)"
//   command_line  the command that made it
//   created       UTC, ISO 8601
//   config        the fully resolved configuration (TOML text: every option, defaults included)
//   input.<role>.uuid / input.<role>.path   the lineage: the files it was made from
// A consumer opens a product with the schema it understands and checks lineage between files.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libdel/io/h5.hpp"
#include "libdel/io/schemas.hpp"

namespace del::io {

/// What a program states about the file it writes.
struct Provenance {
  std::string program;       ///< e.g. "wingmesh"
  std::string command_line;  ///< the full command, quoted as typed
  std::string config;        ///< resolved options as TOML text
};

class InputFile;

/// A product being written. Nothing appears under `path` until commit(); if the OutputFile is
/// destroyed without commit (an exception, an error), the temporary file is removed.
class OutputFile {
 public:
  OutputFile(std::string path, const std::string& schema_name, int schema_version, const Provenance& prov);
  OutputFile(std::string path, const Schema& schema, const Provenance& prov)
      : OutputFile(std::move(path), schema.name, schema.version, prov) {}
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  [[nodiscard]] const h5::Group& root() const { return file_->root(); }
  [[nodiscard]] const std::string& uuid() const { return uuid_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  /// Records that this product was made from `input` (role e.g. "wing", "mesh").
  void add_input(const std::string& role, const InputFile& input) const;
  void flush() const { file_->flush(); }
  /// Closes the temporary file and renames it to the final path.
  void commit();

 private:
  std::string path_, tmp_path_, uuid_;
  std::optional<h5::File> file_;
  bool committed_ = false;
};

/// A product being read: the schema name must match and its version must be one this build reads.
class InputFile {
 public:
  InputFile(std::string path, const std::string& schema_name, int max_version);
  InputFile(std::string path, const Schema& schema) : InputFile(std::move(path), schema.name, schema.version) {}

  [[nodiscard]] const h5::Group& root() const { return file_.root(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& uuid() const { return uuid_; }
  [[nodiscard]] int version() const { return version_; }
  /// The uuid of the input recorded under `role`, or "" when none was recorded.
  [[nodiscard]] std::string input_uuid(const std::string& role) const;
  /// Fails (Exit::bad_input) unless this file was made from `parent` under `role`; the message
  /// names both files.
  void require_made_from(const std::string& role, const InputFile& parent) const;

 private:
  std::string path_, uuid_;
  int version_ = 0;
  h5::File file_;
};

/// Writes the contract's root attributes (schema, uuid, producer, command line, created, config)
/// on `root`. OutputFile does it for products; live files (histories, written in place while a
/// run goes on so they can be watched) call it directly.
void write_contract(const h5::Group& root, const std::string& schema_name, int schema_version, const std::string& uuid,
                    const Provenance& prov);

/// Writes a small text product (a JSON verdict, a status file) atomically: a temporary name in
/// the same folder, then rename, so a reader never sees half a file.
void write_text_atomically(const std::string& path, const std::string& text);

/// A random (version 4) UUID.
std::string new_uuid();
/// Current UTC time as ISO 8601 ("2026-12-13T08:00:00Z").
std::string utc_now();

}  // namespace del::io
