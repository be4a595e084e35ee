#pragma once
// The fill of the pockets the front leaves (front.hpp): the faces still on the front once the
// queue is empty (parked ones) bound closed pockets. Each pocket (faces joined by shared edges)
// gets a view point p (star_fill.hpp); the tetrahedron behind every pocket face that does not
// see p strictly is removed (the pocket grows just where it must), until p sees the whole
// pocket, which is then filled by the cones (face, p). A pocket face that does not see p and
// is an input triangle cannot be removed: a new p is chosen from the grown pocket. A pocket
// still not star-shaped after kMaxPocketRounds rounds is handed back to the caller.
#include <optional>
#include <vector>

#include "libdel/mesh/advfront/front_state.hpp"

namespace del::advfront {

/// Rounds of growing a pocket (view point, then the tets behind the faces that see it badly)
/// before it is handed back.
inline constexpr int kMaxPocketRounds = 30;

struct PocketStats {
  long filled = 0;  ///< pockets filled from a view point
  long tets = 0;    ///< tetrahedra made by those fills
};

/// A pocket that did not become star-shaped: its live faces as the rounds grew it, and the
/// triangles of the last round's pocket.
struct StuckPocket {
  std::vector<int> faces;
  std::vector<Tri> tris;
};

class PocketFill {
 public:
  explicit PocketFill(FrontState& front) : front_(front) {}

  /// Fills every pocket on the front and empties the queue; or stops at the first pocket that
  /// does not become star-shaped and returns it (the other pockets stay on the front).
  std::optional<StuckPocket> run();

  /// A front node other than v's inside the cone (v, p) (a piece of front not joined to the
  /// pocket by edges, inside it), or -1: the fill would overlap it.
  int cone_holds_node(const Tri& v, const Vec3& p);
  /// The first front face (other than f) that the cone (front face f, p) crosses, or -1.
  int cone_crosses_front(int f, const Vec3& p);

  [[nodiscard]] const PocketStats& stats() const { return stats_; }

 private:
  FrontState& front_;
  std::vector<int> near_;
  PocketStats stats_;
};

}  // namespace del::advfront
