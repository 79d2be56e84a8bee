// Quadric edge-collapse simplification through meshoptimizer.
#include "settle/simplify.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "settle/error.h"

namespace settle {
namespace {

// Relative errors tried in turn: the smallest that reaches the target keeps the most detail. meshopt_simplify stops
// at whichever of the target count or the error bound comes first.
constexpr float kErrors[] = {0.01f, 0.05f, 0.1f, 0.3f};
// Targets tried, as fractions of the one asked for.
constexpr double kTargetSteps[] = {1.0, 0.97, 0.94, 0.91};
// Rounds of locking the vertices round a pinch, per target, before giving up on a closed result.
constexpr int kLockRounds = 6;

/// Drops pairs of faces over the same three vertices in opposite orders. Edge collapses leave such zero-volume fins
/// where a thin part closes up; both faces of a pair go, which keeps the rest of the surface manifold.
void cancelBackToBack(std::vector<unsigned int>& idx) {
  struct Key {
    std::array<unsigned int, 3> sorted;
    size_t face;
    bool even;  // the face's order is an even permutation of the sorted one
  };
  const size_t nf = idx.size() / 3;
  std::vector<Key> keys(nf);
  for (size_t f = 0; f < nf; ++f) {
    std::array<unsigned int, 3> t{idx[3 * f], idx[3 * f + 1], idx[3 * f + 2]};
    // rotate the smallest first; then the order of the other two gives the orientation
    while (t[0] > t[1] || t[0] > t[2]) std::rotate(t.begin(), t.begin() + 1, t.end());
    const bool even = t[1] < t[2];
    if (!even) std::swap(t[1], t[2]);
    keys[f] = {t, f, even};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.sorted < b.sorted; });
  std::vector<uint8_t> drop(nf, 0);
  for (size_t i = 0; i < nf;) {
    size_t end = i;
    while (end < nf && keys[end].sorted == keys[i].sorted) ++end;
    std::vector<size_t> even, odd;
    for (size_t k = i; k < end; ++k) (keys[k].even ? even : odd).push_back(keys[k].face);
    for (size_t k = 0; k < std::min(even.size(), odd.size()); ++k) drop[even[k]] = drop[odd[k]] = 1;
    i = end;
  }
  size_t out = 0;
  for (size_t f = 0; f < nf; ++f)
    if (!drop[f]) {
      for (int k = 0; k < 3; ++k) idx[3 * out + k] = idx[3 * f + k];
      ++out;
    }
  idx.resize(3 * out);
}

/// The vertices of edges that do not have exactly two faces.
std::vector<uint32_t> defectVertices(const std::vector<unsigned int>& idx) {
  std::unordered_map<uint64_t, int> count;
  count.reserve(idx.size());
  auto key = [](uint64_t a, uint64_t b) { return a < b ? (a << 32 | b) : (b << 32 | a); };
  for (size_t i = 0; i < idx.size(); i += 3)
    for (int k = 0; k < 3; ++k) ++count[key(idx[i + k], idx[i + (k + 1) % 3])];
  std::vector<uint32_t> out;
  for (const auto& [e, n] : count)
    if (n != 2) {
      out.push_back(static_cast<uint32_t>(e >> 32));
      out.push_back(static_cast<uint32_t>(e & 0xffffffffu));
    }
  return out;
}

/// meshoptimizer's input: positions centred and in float; each corner of a locked vertex gets its own copy, nudged
/// apart, so that its edges look open and meshopt_SimplifyLockBorder keeps it and its ring in place.
struct SimplifyInput {
  std::vector<float> positions;
  std::vector<unsigned int> indices;
  std::vector<uint32_t> original;  // meshopt vertex -> mesh vertex
};

SimplifyInput makeInput(const Mesh& mesh, const std::vector<uint8_t>& locked) {
  SimplifyInput in;
  const Vec3 centre = mesh.bounds.isEmpty() ? Vec3(Vec3::Zero()) : Vec3(mesh.bounds.center());
  const double nudge = 1e-7 * mesh.diagonal();
  in.positions.reserve(mesh.vertices.size() * 3);
  for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
    for (int k = 0; k < 3; ++k) in.positions.push_back(static_cast<float>(mesh.vertices[v][k] - centre[k]));
    in.original.push_back(v);
  }
  in.indices.reserve(mesh.triangles.size() * 3);
  std::vector<uint16_t> copies(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t) {
      if (!locked[v]) {
        in.indices.push_back(v);
        continue;
      }
      in.indices.push_back(static_cast<unsigned int>(in.original.size()));
      in.original.push_back(v);
      const double shift = ++copies[v] * nudge;
      for (int k = 0; k < 3; ++k)
        in.positions.push_back(static_cast<float>(mesh.vertices[v][k] - centre[k] + (k == 0 ? shift : 0.0)));
    }
  return in;
}

/// One simplification to target_indices: the index buffer in mesh vertices. closed: back-to-back fins are artefacts
/// to remove; otherwise finalizeMesh keeps one face of each pair (a flattened wire stays as a ribbon).
std::vector<unsigned int> simplifyOnce(const SimplifyInput& in, size_t target_indices, bool closed) {
  std::vector<unsigned int> out(in.indices.size());
  const size_t nv = in.original.size();
  size_t count = in.indices.size();
  for (float error : kErrors) {
    count = meshopt_simplify(out.data(), in.indices.data(), in.indices.size(), in.positions.data(), nv,
                             sizeof(float) * 3, target_indices, error, closed ? meshopt_SimplifyLockBorder : 0,
                             nullptr);
    if (count <= target_indices) break;
  }
  if (count > target_indices) {
    // topology blocked the collapses: give up topology rather than the triangle budget
    // (its grid search can land well short of the target, so aim higher while the result still fits)
    std::vector<unsigned int> trial(in.indices.size());
    count = 0;
    size_t aim = target_indices;
    for (int i = 0; i < 6 && aim < in.indices.size(); ++i) {
      const size_t n = meshopt_simplifySloppy(trial.data(), in.indices.data(), in.indices.size(), in.positions.data(),
                                              nv, sizeof(float) * 3, aim, 1.0f, nullptr);
      if (n <= target_indices && n > count) {
        count = n;
        std::copy(trial.begin(), trial.begin() + static_cast<std::ptrdiff_t>(n), out.begin());
      }
      if (n > target_indices || 10 * n >= 9 * target_indices) break;
      aim = n == 0 ? 2 * aim : aim + (target_indices - n) * aim / std::max<size_t>(n, 1) / 2 + 3;
    }
  }
  out.resize(count);
  for (unsigned int& i : out) i = in.original[i];
  if (closed) cancelBackToBack(out);
  return out;
}

/// The finalized mesh over idx, or nothing when every face turned out degenerate.
std::optional<Mesh> toMesh(const Mesh& mesh, const std::vector<unsigned int>& idx) {
  if (idx.empty()) return std::nullopt;
  Mesh result;
  result.name = mesh.name;
  result.from_file = mesh.from_file;
  result.vertices = mesh.vertices;  // finalizeMesh drops the ones no longer used
  result.triangles.resize(idx.size() / 3);
  for (size_t f = 0; f < result.triangles.size(); ++f)
    result.triangles[f] = {idx[3 * f], idx[3 * f + 1], idx[3 * f + 2]};
  try {
    finalizeMesh(result);
  } catch (const Error&) {
    return std::nullopt;
  }
  return result;
}

size_t defects(const Mesh& m) { return m.stats.open_edges + m.stats.nonmanifold_edges + m.stats.inconsistent_edges; }

}  // namespace

Mesh simplifyMesh(const Mesh& mesh, size_t target_triangles) {
  if (target_triangles == 0 || mesh.triangles.size() <= target_triangles) return mesh;
  const std::vector<uint8_t> none(mesh.vertices.size(), 0);
  auto plain = [&] {
    // no closed shape to keep (or none could be kept): borders may move, fins stay as one face
    std::optional<Mesh> result = toMesh(mesh, simplifyOnce(makeInput(mesh, none), 3 * target_triangles, false));
    return result ? std::move(*result) : mesh;
  };
  if (!mesh.stats.watertight) return plain();
  // meshoptimizer 0.18 can pinch thin parts (two sheets through one edge); lock the vertices round a pinch and
  // simplify again from the start, so that closed inputs stay closed
  auto worse = [&](const Mesh& a, const Mesh& b) {
    const auto rank = [&](const Mesh& m) {
      const size_t lost = mesh.stats.components - std::min(mesh.stats.components, m.stats.components);
      return std::make_tuple(defects(m), lost, SIZE_MAX - m.triangles.size());
    };
    return rank(a) > rank(b);
  };
  Mesh best;
  bool have_best = false;
  for (double step : kTargetSteps) {
    const size_t target_indices = 3 * std::max<size_t>(4, static_cast<size_t>(step * target_triangles));
    std::vector<uint8_t> locked = none;
    for (int round = 0; round < kLockRounds; ++round) {
      const std::vector<unsigned int> idx = simplifyOnce(makeInput(mesh, locked), target_indices, true);
      std::optional<Mesh> result = toMesh(mesh, idx);
      if (!result) break;  // every part collapsed into fins
      if (result->stats.watertight && result->stats.components == mesh.stats.components) return std::move(*result);
      if (!have_best || worse(best, *result)) {
        best = std::move(*result);
        have_best = true;
      }
      const std::vector<uint32_t> pinch = defectVertices(idx);
      if (pinch.empty()) break;  // closed, but parts went missing: locking will not bring them back
      for (uint32_t v : pinch) locked[v] = 1;
    }
  }
  return have_best ? best : plain();
}

}  // namespace settle
