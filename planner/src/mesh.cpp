// Mesh cleaning: welding, degenerate and duplicate removal, orientation, edges and stats.
#include "settle/mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "settle/error.h"

namespace settle {
namespace {

// Twice a triangle's area below this fraction of diagonal^2 counts as zero area.
constexpr double kAreaTolerance = 1e-12;
// Two faces whose normals' dot product exceeds this are coplanar (angle below about 4.5e-5 rad).
constexpr double kFlatDot = 1.0 - 1e-9;

constexpr uint32_t kNone = 0xffffffffu;

uint64_t mix64(uint64_t x) {
  // splitmix64 finaliser: spreads grid cells over the table
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

uint64_t cellHash(int64_t x, int64_t y, int64_t z) {
  return mix64(static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^ static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL ^
               static_cast<uint64_t>(z) * 0x165667B19E3779F9ULL);
}

/// Maps every vertex to a representative within tol of it (the first one seen), through a spatial hash of cell
/// 2*tol, so that each query looks at 8 cells. Buckets keep no keys: cells that share one only cost a distance test.
std::vector<uint32_t> weldVertices(const std::vector<Vec3>& v, const Vec3& origin, double tol) {
  const size_t n = v.size();
  size_t buckets = 16;
  while (buckets < n) buckets <<= 1;
  const uint64_t mask = buckets - 1;
  std::vector<uint32_t> head(buckets, kNone), next(n, kNone), rep(n);
  const double inv_cell = 1.0 / (2.0 * tol);
  const double tol2 = tol * tol;
  for (uint32_t i = 0; i < n; ++i) {
    const Vec3 g = (v[i] - origin) * inv_cell;
    int64_t base[3], side[3];
    for (int k = 0; k < 3; ++k) {
      const double f = std::floor(g[k]);
      base[k] = static_cast<int64_t>(f);
      side[k] = (g[k] - f < 0.5) ? -1 : 1;  // the other cell that a ball of radius tol can reach
    }
    uint32_t found = kNone;
    for (int c = 0; c < 8 && found == kNone; ++c) {
      const uint64_t h = cellHash(base[0] + ((c & 1) ? side[0] : 0), base[1] + ((c & 2) ? side[1] : 0),
                                  base[2] + ((c & 4) ? side[2] : 0)) & mask;
      for (uint32_t j = head[h]; j != kNone; j = next[j])
        if ((v[j] - v[i]).squaredNorm() <= tol2) {
          found = j;
          break;
        }
    }
    if (found != kNone) {
      rep[i] = found;
      continue;
    }
    rep[i] = i;
    const uint64_t h = cellHash(base[0], base[1], base[2]) & mask;
    next[i] = head[h];
    head[h] = i;
  }
  return rep;
}

/// One face's use of an undirected edge: forward when the face runs it from v[0] to v[1].
struct EdgeUse {
  uint32_t other;  // the larger vertex index
  uint32_t face;
  uint8_t corner;  // the edge runs from corner to corner + 1
  bool forward;
};

/// Unique undirected edges, found by bucketing face edges on their smaller vertex (linear time).
struct EdgeTable {
  std::vector<MeshEdge> edges;
  std::vector<uint32_t> first;              // edge e's uses are uses[first[e] .. first[e + 1])
  std::vector<EdgeUse> uses;
  std::vector<std::array<uint32_t, 3>> face_edges;  // face_edges[f][k]: the edge from corner k
  std::vector<uint32_t> duplicates;         // faces over the same three vertices as an earlier face

  uint32_t count(uint32_t e) const { return first[e + 1] - first[e]; }
};

EdgeTable buildEdges(const std::vector<std::array<uint32_t, 3>>& tris, size_t nv) {
  EdgeTable t;
  std::vector<uint32_t> start(nv + 1, 0);
  for (const auto& f : tris)
    for (int k = 0; k < 3; ++k) ++start[std::min(f[k], f[(k + 1) % 3]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  t.uses.resize(tris.size() * 3);
  for (uint32_t f = 0; f < tris.size(); ++f)
    for (uint8_t k = 0; k < 3; ++k) {
      const uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      t.uses[start[std::min(a, b)]++] = EdgeUse{std::max(a, b), f, k, a < b};
    }
  // start[a] now ends bucket a
  t.edges.reserve(tris.size() * 3 / 2 + 8);
  t.first.reserve(tris.size() * 3 / 2 + 9);
  t.face_edges.resize(tris.size());
  uint32_t lo = 0;
  for (uint32_t a = 0; a < nv; ++a) {
    const uint32_t hi = start[a];
    // insertion sort by (other, face): buckets hold a handful of uses
    for (uint32_t i = lo + 1; i < hi; ++i) {
      const EdgeUse u = t.uses[i];
      auto after = [&u](const EdgeUse& x) { return x.other > u.other || (x.other == u.other && x.face > u.face); };
      uint32_t j = i;
      for (; j > lo && after(t.uses[j - 1]); --j) t.uses[j] = t.uses[j - 1];
      t.uses[j] = u;
    }
    for (uint32_t i = lo; i < hi;) {
      uint32_t end = i;
      while (end < hi && t.uses[end].other == t.uses[i].other) ++end;
      const auto e = static_cast<uint32_t>(t.edges.size());
      MeshEdge edge;
      edge.v = {a, t.uses[i].other};
      edge.face = {static_cast<int32_t>(t.uses[i].face), end - i > 1 ? static_cast<int32_t>(t.uses[i + 1].face) : -1};
      t.edges.push_back(edge);
      t.first.push_back(i);
      for (uint32_t k = i; k < end; ++k) {
        t.face_edges[t.uses[k].face][t.uses[k].corner] = e;
        // two faces on this edge with the same third vertex are the same triangle
        const uint32_t third = tris[t.uses[k].face][(t.uses[k].corner + 2) % 3];
        for (uint32_t m = i; m < k; ++m)
          if (tris[t.uses[m].face][(t.uses[m].corner + 2) % 3] == third) {
            t.duplicates.push_back(t.uses[k].face);
            break;
          }
      }
      i = end;
    }
    lo = hi;
  }
  t.first.push_back(static_cast<uint32_t>(t.uses.size()));
  return t;
}

/// Chooses per face whether to flip it so that neighbours across manifold edges run their shared edge in opposite
/// directions; closed patches end up with positive volume, open ones keep the majority of their faces as they were.
std::vector<uint8_t> orientFaces(const std::vector<Vec3>& verts, const std::vector<std::array<uint32_t, 3>>& tris,
                                 const EdgeTable& et) {
  const size_t nf = tris.size();
  std::vector<uint8_t> flip(nf, 0), seen(nf, 0);
  std::vector<uint32_t> patch;
  patch.reserve(nf);
  for (uint32_t start = 0; start < nf; ++start) {
    if (seen[start]) continue;
    patch.clear();
    patch.push_back(start);
    seen[start] = 1;
    bool closed = true;
    for (size_t head = 0; head < patch.size(); ++head) {
      const uint32_t f = patch[head];
      for (int k = 0; k < 3; ++k) {
        const uint32_t e = et.face_edges[f][k];
        if (et.count(e) != 2) {
          closed = false;  // open or non-manifold: orientation does not propagate across it
          continue;
        }
        const EdgeUse& u0 = et.uses[et.first[e]];
        const EdgeUse& u1 = et.uses[et.first[e] + 1];
        const EdgeUse& mine = (u0.face == f) ? u0 : u1;
        const EdgeUse& theirs = (u0.face == f) ? u1 : u0;
        if (mine.face == theirs.face) continue;
        // same direction means one of the two must turn
        const uint8_t want = flip[f] ^ static_cast<uint8_t>(mine.forward == theirs.forward);
        if (!seen[theirs.face]) {
          seen[theirs.face] = 1;
          flip[theirs.face] = want;
          patch.push_back(theirs.face);
        }
      }
    }
    bool invert = false;
    if (closed) {
      const Vec3& r = verts[tris[patch[0]][0]];
      double volume = 0.0;
      for (uint32_t f : patch) {
        const Vec3 a = verts[tris[f][0]] - r, b = verts[tris[f][1]] - r, c = verts[tris[f][2]] - r;
        const double v = a.dot(b.cross(c));
        volume += flip[f] ? -v : v;
      }
      invert = volume < 0.0;
    } else {
      size_t flipped = 0;
      for (uint32_t f : patch) flipped += flip[f];
      invert = 2 * flipped > patch.size();
    }
    if (invert)
      for (uint32_t f : patch) flip[f] ^= 1;
  }
  return flip;
}

size_t countComponents(size_t nf, const EdgeTable& et) {
  std::vector<uint32_t> parent(nf);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t e = 0; e < et.edges.size(); ++e)
    for (uint32_t i = et.first[e] + 1; i < et.first[e + 1]; ++i) {
      const uint32_t a = find(et.uses[et.first[e]].face), b = find(et.uses[i].face);
      if (a != b) parent[a] = b;
    }
  size_t count = 0;
  for (uint32_t f = 0; f < nf; ++f) count += (find(f) == f);
  return count;
}

}  // namespace

void finalizeMesh(Mesh& mesh, double weld_tolerance) {
  const std::string& name = mesh.name.empty() ? std::string("mesh") : mesh.name;
  MeshStats stats;
  stats.input_vertices = mesh.vertices.size();
  stats.input_triangles = mesh.triangles.size();
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw Error(name + ": empty mesh (no triangles)");
  const size_t nv_in = mesh.vertices.size();
  for (size_t i = 0; i < nv_in; ++i)
    if (!mesh.vertices[i].allFinite())
      throw Error(name + ": non-finite coordinate (NaN or infinity) at vertex " + std::to_string(i));
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (uint32_t idx : mesh.triangles[f])
      if (idx >= nv_in)
        throw Error(name + ": triangle " + std::to_string(f) + " uses vertex " + std::to_string(idx) + " of " +
                    std::to_string(nv_in));

  // the scale comes from the vertices that triangles use
  Eigen::AlignedBox3d box;
  for (const auto& t : mesh.triangles)
    for (uint32_t idx : t) box.extend(mesh.vertices[idx]);
  const double diag = box.diagonal().norm();
  const double tol = weld_tolerance * diag;

  // weld
  std::vector<uint32_t> rep;
  if (tol > 0.0) {
    rep = weldVertices(mesh.vertices, box.min(), tol);
  } else {
    rep.resize(nv_in);
    std::iota(rep.begin(), rep.end(), 0u);
  }

  // drop repeated-index and zero-area triangles
  std::vector<std::array<uint32_t, 3>> tris;
  tris.reserve(mesh.triangles.size());
  const double area_tol = kAreaTolerance * diag * diag;
  for (const auto& t0 : mesh.triangles) {
    const std::array<uint32_t, 3> t{rep[t0[0]], rep[t0[1]], rep[t0[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++stats.degenerate_removed;
      continue;
    }
    const Vec3& a = mesh.vertices[t[0]];
    const double twice_area = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
    if (!(twice_area > area_tol)) {
      ++stats.degenerate_removed;
      continue;
    }
    tris.push_back(t);
  }

  if (tris.empty()) throw Error(name + ": empty mesh (every triangle is degenerate)");

  // compact: keep used vertices in their original order (rep becomes the new index)
  size_t representatives = 0;
  for (uint32_t i = 0; i < nv_in; ++i) representatives += (rep[i] == i);
  stats.welded_vertices = nv_in - representatives;
  std::vector<uint32_t>& remap = rep;
  std::fill(remap.begin(), remap.end(), kNone);
  for (const auto& t : tris)
    for (uint32_t idx : t) remap[idx] = 0;
  std::vector<Vec3> verts;
  verts.reserve(representatives);
  for (uint32_t i = 0; i < nv_in; ++i)
    if (remap[i] == 0) {
      remap[i] = static_cast<uint32_t>(verts.size());
      verts.push_back(mesh.vertices[i]);
    }
  stats.unused_removed = representatives - verts.size();
  for (auto& t : tris)
    for (auto& idx : t) idx = remap[idx];

  EdgeTable et = buildEdges(tris, verts.size());
  if (!et.duplicates.empty()) {
    // faces over the same three vertices, whichever their order (back-to-back faces too): keep the first
    std::vector<uint8_t> drop(tris.size(), 0);
    for (uint32_t f : et.duplicates) drop[f] = 1;
    size_t out = 0;
    for (size_t f = 0; f < tris.size(); ++f)
      if (!drop[f]) tris[out++] = tris[f];
    stats.duplicate_faces_removed = tris.size() - out;
    tris.resize(out);  // the kept copies use the same vertices, so none falls unused
    et = buildEdges(tris, verts.size());
  }

  const std::vector<uint8_t> flip = orientFaces(verts, tris, et);
  for (size_t f = 0; f < tris.size(); ++f)
    if (flip[f]) {
      std::swap(tris[f][1], tris[f][2]);
      ++stats.flipped_faces;
    }

  std::vector<Vec3> normals(tris.size());
  for (size_t f = 0; f < tris.size(); ++f) {
    const Vec3& a = verts[tris[f][0]];
    normals[f] = (verts[tris[f][1]] - a).cross(verts[tris[f][2]] - a).normalized();
  }

  std::vector<uint32_t> concave;
  for (uint32_t e = 0; e < et.edges.size(); ++e) {
    MeshEdge& edge = et.edges[e];
    const uint32_t count = et.count(e);
    edge.feature = true;
    if (count == 1) {
      ++stats.open_edges;
      continue;
    }
    if (count > 2) {
      ++stats.nonmanifold_edges;
      continue;
    }
    const EdgeUse& u0 = et.uses[et.first[e]];
    const EdgeUse& u1 = et.uses[et.first[e] + 1];
    // a flip swaps corners 1 and 2, which reverses every edge of the face
    if ((u0.forward != static_cast<bool>(flip[u0.face])) == (u1.forward != static_cast<bool>(flip[u1.face]))) {
      ++stats.inconsistent_edges;
      continue;
    }
    const Vec3& n0 = normals[u0.face];
    if (n0.dot(normals[u1.face]) > kFlatDot) {
      edge.feature = false;
      continue;
    }
    // concave when the other face rises above this face's plane
    uint32_t opposite = tris[u1.face][0];
    for (uint32_t idx : tris[u1.face])
      if (idx != edge.v[0] && idx != edge.v[1]) opposite = idx;
    edge.feature = (verts[opposite] - verts[edge.v[0]]).dot(n0) <= 0.0;
    if (!edge.feature) concave.push_back(e);
  }
  stats.components = countComponents(tris.size(), et);
  stats.watertight = stats.open_edges == 0 && stats.nonmanifold_edges == 0 && stats.inconsistent_edges == 0;
  // An open sheet can be touched from its back, where a concave fold is convex: only a closed mesh may skip them.
  if (!stats.watertight)
    for (uint32_t e : concave) et.edges[e].feature = true;

  mesh.bounds.setEmpty();
  for (const Vec3& p : verts) mesh.bounds.extend(p);
  mesh.vertices = std::move(verts);
  mesh.triangles = std::move(tris);
  mesh.face_normals = std::move(normals);
  mesh.edges = std::move(et.edges);
  mesh.stats = stats;
}

Vec3 vertexCentroid(const Mesh& mesh) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : mesh.vertices) sum += p;
  return mesh.vertices.empty() ? sum : Vec3(sum / static_cast<double>(mesh.vertices.size()));
}

Mesh transformed(const Mesh& mesh, const Pose& pose) {
  Mesh out = mesh;
  out.from_file = pose.matrix() * mesh.from_file;
  const Mat3 r = pose.linear();
  for (Vec3& p : out.vertices) p = pose * p;
  for (Vec3& n : out.face_normals) n = (r * n).normalized();
  out.bounds.setEmpty();
  for (const Vec3& p : out.vertices) out.bounds.extend(p);
  return out;
}

}  // namespace settle
