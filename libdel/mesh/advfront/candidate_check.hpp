#pragma once
// The validity check of a candidate tetrahedron on a front face (front.hpp): positive (exact
// orientation), no front edge crossing its new faces and none of its new edges crossing a
// front face (exact, shared vertices understood), no front node inside it, and a new point
// clear of the front faces and nodes near it. Cheap separating-plane filters before the exact
// tests; the faces at the tet's own vertices first (most refusals are there).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "libdel/mesh/advfront/front_state.hpp"

namespace del::advfront {

/// Why a candidate was refused (tallied for the failure report).
enum class Reject {
  not_positive,        ///< the tet is not positively oriented
  face_behind,         ///< a front face on a side of the tet points away from it
  point_near_face,     ///< the new point is within the clearance of a front face
  edge_crosses_front,  ///< a new edge of the tet crosses a front face
  front_crosses_face,  ///< a front edge crosses a new face of the tet
  point_near_node,     ///< the new point is within the clearance of a front node
  node_inside,         ///< a front node lies in the tet
};
inline constexpr int kRejectReasons = 7;
/// The words of the failure report ("not positive", "face behind", ...).
const char* reject_name(Reject why);

class CandidateCheck {
 public:
  explicit CandidateCheck(const FrontState& front) : front_(front) {}

  /// Is tetrahedron t = (a, b, c, d) on front face `fid` = (a, b, c) acceptable? When
  /// `new_point`, d is a staged point (FrontState::stage_point) that must stay `clearance`
  /// local sizes `h` away from the front faces and nodes. The reason when not (also tallied).
  std::optional<Reject> check(int fid, const Tet& t, bool new_point, double h, double clearance);
  bool accepts(int fid, const Tet& t, bool new_point, double h, double clearance) {
    return !check(fid, t, new_point, h, clearance);
  }

  /// Refusals by reason since the last reset.
  [[nodiscard]] const std::array<long, kRejectReasons>& tally() const { return tally_; }
  void reset_tally() { tally_.fill(0); }
  /// While on, each crossing of a front edge and a new face is described in explanations().
  void set_explain(bool on) { explain_ = on; }
  [[nodiscard]] const std::vector<std::string>& explanations() const { return explanations_; }

 private:
  // The outward face planes of a tet (computed once per candidate, used for every front face
  // near it).
  struct TetPlanes {
    Vec3 a[4], n[4];
    int v[4][3];
  };
  [[nodiscard]] TetPlanes planes_of(const Tet& t) const;
  [[nodiscard]] bool separated(const TetPlanes& p, const Tri& g, double eps) const;
  [[nodiscard]] bool plane_separates(const Tet& t, const Tri& g) const;
  std::optional<Reject> refuse(Reject why) {
    ++tally_[static_cast<int>(why)];
    return why;
  }

  const FrontState& front_;
  std::vector<int> near_;
  std::vector<long> node_stamp_, face_stamp_;  // nodes / faces seen in this call have stamp_
  long stamp_ = 0;
  std::array<long, kRejectReasons> tally_{};
  bool explain_ = false;
  std::vector<std::string> explanations_;
};

}  // namespace del::advfront
