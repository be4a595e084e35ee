#pragma once
// Every product's schema name and version, in one place (the file contract: docs/architecture.md,
// "File contract"). A writer stamps its file with the schema; a reader opens it with the same
// constant and refuses a file of another kind or of a newer version. Each product's page in docs/
// describes the datasets of that version.
#include <string>

namespace del::io {

/// A product kind: `name` as stored in the file's `schema` attribute ("del.mesh/1"), `version` the
/// newest this build writes and reads.
struct Schema {
  const char* name;
  int version;
};

namespace schema {
inline constexpr Schema wing{"del.wing", 1};            ///< wingmesh: plate, wing surface, coupling (docs/wing.md)
inline constexpr Schema modes{"del.modes", 1};          ///< modes: natural modes of the plate (docs/modes.md)
inline constexpr Schema mesh{"del.mesh", 1};            ///< advfront: tunnel tetrahedra (docs/mesh.md)
inline constexpr Schema partition{"del.partition", 1};  ///< partition: spanwise slabs (docs/partition.md)
inline constexpr Schema flow{"del.flow", 1};            ///< delrun: a flow state (docs/run-folder.md)
inline constexpr Schema history{"del.history", 1};      ///< delrun: time series of a run (docs/history.md)
inline constexpr Schema checkpoint{"del.checkpoint",
                                   1};                ///< delrun: a coupled run's restart state (docs/coupled-run.md)
inline constexpr Schema modal_ke{"del.modal-ke", 1};  ///< modal-ke: kinetic energy per mode (docs/modal-ke.md)
inline constexpr Schema verdict{"del.verdict", 1};    ///< classify: the verdict, JSON (docs/verdict.md)

/// The `schema` value a file carries, "<name>/<version>" (the JSON verdict's "schema" key).
inline std::string stamp(const Schema& s) { return std::string(s.name) + "/" + std::to_string(s.version); }
}  // namespace schema

}  // namespace del::io
