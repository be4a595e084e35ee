#include "libdel/parallel/local_mesh.hpp"

#include <algorithm>
#include <array>

#include "libdel/core/error.hpp"

namespace del::par {

LocalMesh build_local_mesh(const Points3& nodes, const Tets& tets, const Tris& faces, const std::vector<int>& face_tag,
                           const RankPart& part, LocalCells keep) {
  const auto n = static_cast<Index>(nodes.rows());
  DEL_REQUIRE(static_cast<std::size_t>(faces.rows()) == face_tag.size(),
              "local mesh: " << faces.rows() << " boundary faces but " << face_tag.size() << " tags");
  DEL_REQUIRE(part.tets.size() == 4 * part.tet_global.size(), "local mesh: the part lists "
                                                                  << part.tets.size() << " tet entries for "
                                                                  << part.tet_global.size() << " tets");
  // Global -> local over the whole mesh: one int per global node, the simplest exact lookup;
  // a rank already holds the global mesh while building its piece.
  std::vector<Index> local(static_cast<std::size_t>(n), -1);
  for (Index l = 0; l < part.n_local(); ++l) {
    const Index g = part.local_to_global[static_cast<std::size_t>(l)];
    DEL_REQUIRE(g >= 0 && g < n, "local mesh: the part names global node " << g << ", the mesh has " << n
                                                                           << " (partition of another mesh?)");
    local[static_cast<std::size_t>(g)] = l;
  }
  LocalMesh m;
  m.n_owned = part.n_owned();
  m.local_to_global = part.local_to_global;
  m.x.resize(part.n_local(), 3);
  for (Index l = 0; l < part.n_local(); ++l) m.x.row(l) = nodes.row(part.local_to_global[static_cast<std::size_t>(l)]);

  auto wanted = [&](const Index* loc, int k) {
    if (keep == LocalCells::all_local) return true;
    for (int a = 0; a < k; ++a)
      if (loc[a] < m.n_owned) return true;
    return false;
  };
  // Tets: those of the part (its tets are complete on the rank), checked against the mesh.
  std::vector<Index> kept;
  for (std::size_t t = 0; t < part.tet_global.size(); ++t) {
    const Index g = part.tet_global[t];
    DEL_REQUIRE(g >= 0 && g < tets.rows(), "local mesh: the part names tet " << g << ", the mesh has " << tets.rows());
    const Index* loc = part.tets.data() + 4 * t;
    for (int a = 0; a < 4; ++a)
      DEL_REQUIRE(loc[a] >= 0 && loc[a] < part.n_local() &&
                      part.local_to_global[static_cast<std::size_t>(loc[a])] == tets(g, a),
                  "local mesh: tet " << g << " of the part does not match the mesh (partition of another mesh?)");
    if (wanted(loc, 4)) kept.push_back(static_cast<Index>(t));
  }
  // The part's tets come in ascending global order (partition_slabs); keep that order explicit
  // so the local cell order follows the global one whatever made the part.
  std::stable_sort(kept.begin(), kept.end(), [&](Index a, Index b) {
    return part.tet_global[static_cast<std::size_t>(a)] < part.tet_global[static_cast<std::size_t>(b)];
  });
  m.tets.resize(static_cast<Eigen::Index>(kept.size()), 4);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const auto t = static_cast<std::size_t>(kept[k]);
    for (int a = 0; a < 4; ++a)
      m.tets(static_cast<Eigen::Index>(k), a) = part.tets[4 * t + static_cast<std::size_t>(a)];
    m.tet_global.push_back(part.tet_global[t]);
  }
  // Every tet touching an owned node must be there, or the owned stencil is cut.
  Index touching = 0;
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    bool owned = false;
    for (int a = 0; a < 4; ++a) {
      const Index l = local[static_cast<std::size_t>(tets(t, a))];
      owned = owned || (l >= 0 && l < m.n_owned);
    }
    touching += owned ? 1 : 0;
  }
  const Index kept_touching = static_cast<Index>(std::count_if(kept.begin(), kept.end(), [&](Index t) {
    const Index* loc = part.tets.data() + 4 * static_cast<std::size_t>(t);
    return std::any_of(loc, loc + 4, [&](Index l) { return l < m.n_owned; });
  }));
  DEL_REQUIRE(kept_touching == touching, "local mesh: " << touching << " tets touch the owned nodes but the part holds "
                                                        << kept_touching << " of them (partition of another mesh?)");

  // Boundary faces: all three nodes local, a face of a kept tet (with all_local a face may have
  // its nodes on the rank but its tet not), and (touching_owned) one of its nodes owned.
  std::vector<std::array<Index, 3>> tet_faces;
  tet_faces.reserve(4 * static_cast<std::size_t>(m.tets.rows()));
  for (Eigen::Index t = 0; t < m.tets.rows(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<Index, 3> v{};
      int k = 0;
      for (int a = 0; a < 4; ++a)
        if (a != skip) v[static_cast<std::size_t>(k++)] = m.tets(t, a);
      std::sort(v.begin(), v.end());
      tet_faces.push_back(v);
    }
  std::sort(tet_faces.begin(), tet_faces.end());
  std::vector<std::array<Index, 3>> tri;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    Index loc[3];
    bool complete = true;
    for (int a = 0; a < 3; ++a) {
      const Index g = faces(f, a);
      DEL_REQUIRE(g >= 0 && g < n, "local mesh: boundary face " << f << " names node " << g << ", the mesh has " << n);
      loc[a] = local[static_cast<std::size_t>(g)];
      complete = complete && loc[a] >= 0;
    }
    if (!complete || !wanted(loc, 3)) continue;
    std::array<Index, 3> key{loc[0], loc[1], loc[2]};
    std::sort(key.begin(), key.end());
    if (!std::binary_search(tet_faces.begin(), tet_faces.end(), key)) continue;
    tri.push_back({loc[0], loc[1], loc[2]});
    m.face_tag.push_back(face_tag[static_cast<std::size_t>(f)]);
    m.face_global.push_back(static_cast<Index>(f));
  }
  m.faces.resize(static_cast<Eigen::Index>(tri.size()), 3);
  for (std::size_t f = 0; f < tri.size(); ++f)
    for (int a = 0; a < 3; ++a) m.faces(static_cast<Eigen::Index>(f), a) = tri[f][static_cast<std::size_t>(a)];
  return m;
}

}  // namespace del::par
