#include "mesh/TriangleMesh.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace dem {

namespace {

/// Relative slack of the normal-cone test, and the distance (relative to the reach) below which
/// two nearest points are one: the second is ten times the first, so that whatever the slack
/// lets through twice is merged.
constexpr double kConeSlack = 1e-10;
constexpr double kSamePoint = 1e-9;
// Faces of a concave fold shallower than this (between their normals) are one smooth surface
// faceted, as a mill shell's or a curved liner's are: a particle touching both gets one
// contact, the deeper one. (Each face as its own contact doubled the force for ~0.3 mm of
// travel as a ball slid across a 3.75 deg fold of a mill shell.) Deeper folds, such as a
// lifter's foot or a box's inside corner, give a contact per face, as they should.
const double kShallowFoldCos = std::cos(20.0 * 3.14159265358979323846 / 180.0);

/// Nearest point of triangle (a, b, c) to q, with the feature it lies on: kind 0 the face
/// interior, 1 edge k (from vertex k to k + 1), 2 vertex k. Regions by the signs of the
/// barycentric coordinates of q's projection (the Voronoi regions of the triangle's features).
struct TriangleNearest {
    Vec3 p;
    int kind, k;
};

TriangleNearest nearestOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, aq = q - a;
    const double d1 = ab.dot(aq), d2 = ac.dot(aq);
    if (d1 <= 0.0 && d2 <= 0.0) return {a, 2, 0};
    const Vec3 bq = q - b;
    const double d3 = ab.dot(bq), d4 = ac.dot(bq);
    if (d3 >= 0.0 && d4 <= d3) return {b, 2, 1};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + d1 / (d1 - d3) * ab, 1, 0};
    const Vec3 cq = q - c;
    const double d5 = ab.dot(cq), d6 = ac.dot(cq);
    if (d6 >= 0.0 && d5 <= d6) return {c, 2, 2};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + d2 / (d2 - d6) * ac, 1, 2};
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
        return {b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), 1, 1};
    const double s = 1.0 / (va + vb + vc);
    return {a + vb * s * ab + vc * s * ac, 0, 0};
}

} // namespace

TriangleMesh::TriangleMesh(const std::vector<Triangle>& soup) {
    if (soup.empty()) throw CaseError("a triangle mesh needs at least one triangle");
    // weld: STL repeats each vertex once per triangle, with identical coordinates
    std::map<std::tuple<double, double, double>, std::int32_t> index;
    tri_.reserve(soup.size());
    for (const Triangle& t : soup) {
        std::array<std::int32_t, 3> ids{};
        for (int k = 0; k < 3; ++k) {
            const auto key = std::make_tuple(t[k].x(), t[k].y(), t[k].z());
            const auto [it, added] = index.emplace(key, static_cast<std::int32_t>(vertex_.size()));
            if (added) vertex_.push_back(t[k]);
            ids[k] = it->second;
        }
        tri_.push_back(ids);
    }
    lo_ = hi_ = vertex_[0];
    for (const Vec3& v : vertex_)
        lo_ = lo_.cwiseMin(v), hi_ = hi_.cwiseMax(v);
    const double diag = (hi_ - lo_).norm();
    // an area below this (relative to the mesh's size) is a sliver no contact can use
    degenerateArea_ = 1e-14 * diag * diag;

    normal_.resize(tri_.size());
    area_.resize(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t) {
        const Vec3 n = (vertex_[tri_[t][1]] - vertex_[tri_[t][0]])
                           .cross(vertex_[tri_[t][2]] - vertex_[tri_[t][0]]);
        area_[t] = 0.5 * n.norm();
        normal_[t] = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::UnitZ();
    }

    // edges: each unordered vertex pair once, with the triangles that use it
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> edgeOf;
    std::vector<std::vector<std::int32_t>> trisOfEdge;
    triEdge_.resize(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            std::int32_t a = tri_[t][k], b = tri_[t][(k + 1) % 3];
            if (a > b) std::swap(a, b);
            const auto [it, added] =
                edgeOf.emplace(std::make_pair(a, b), static_cast<std::int32_t>(edge_.size()));
            if (added) {
                edge_.push_back({a, b, 0, 0});
                trisOfEdge.emplace_back();
            }
            triEdge_[t][k] = it->second;
            trisOfEdge[static_cast<std::size_t>(it->second)].push_back(
                static_cast<std::int32_t>(t));
        }
    for (std::size_t e = 0; e < edge_.size(); ++e) {
        edge_[e].firstTri = static_cast<std::uint32_t>(edgeTri_.size());
        edge_[e].nTri = static_cast<std::uint32_t>(trisOfEdge[e].size());
        edgeTri_.insert(edgeTri_.end(), trisOfEdge[e].begin(), trisOfEdge[e].end());
    }
    // vertex neighbours (CSR), from the edges
    vertexNbStart_.assign(vertex_.size() + 1, 0);
    for (const Edge& e : edge_)
        ++vertexNbStart_[static_cast<std::size_t>(e.v0) + 1],
            ++vertexNbStart_[static_cast<std::size_t>(e.v1) + 1];
    for (std::size_t v = 0; v < vertex_.size(); ++v)
        vertexNbStart_[v + 1] += vertexNbStart_[v];
    vertexNb_.resize(vertexNbStart_.back());
    std::vector<std::uint32_t> fill(vertexNbStart_.begin(), vertexNbStart_.end() - 1);
    for (const Edge& e : edge_) {
        vertexNb_[fill[static_cast<std::size_t>(e.v0)]++] = e.v1;
        vertexNb_[fill[static_cast<std::size_t>(e.v1)]++] = e.v0;
    }
    // inward directions of the triangles' edges, and the flat edges and vertices
    inward_.resize(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec3 along = vertex_[tri_[t][(k + 1) % 3]] - vertex_[tri_[t][k]];
            const Vec3 w = normal_[t].cross(along);
            inward_[t][k] =
                isDegenerate(t) || !(w.norm() > 0.0) ? Vec3::Zero() : Vec3(w.normalized());
        }
    flatEdge_.assign(edge_.size(), 0);
    for (std::size_t e = 0; e < edge_.size(); ++e) {
        // exactly two usable triangles whose inward directions are opposite to within the angle
        Vec3 w[2];
        int n = 0;
        for (std::uint32_t k = 0; k < edge_[e].nTri; ++k) {
            const auto t = static_cast<std::size_t>(edgeTri_[edge_[e].firstTri + k]);
            if (isDegenerate(t)) continue;
            if (n == 2) {
                n = 3;
                break;
            }
            for (int m = 0; m < 3; ++m)
                if (triEdge_[t][m] == static_cast<std::int32_t>(e)) w[n] = inward_[t][m];
            ++n;
        }
        flatEdge_[e] = n == 2 && w[0].dot(w[1]) < 0.0 && w[0].cross(w[1]).norm() <= kFlatAngle;
    }
    flatVertex_.assign(vertex_.size(), 1);
    std::vector<char> hasEdge(vertex_.size(), 0);
    for (std::size_t e = 0; e < edge_.size(); ++e)
        for (const std::int32_t v : {edge_[e].v0, edge_[e].v1}) {
            hasEdge[static_cast<std::size_t>(v)] = 1;
            if (!flatEdge_[e]) flatVertex_[static_cast<std::size_t>(v)] = 0;
        }
    for (std::size_t v = 0; v < vertex_.size(); ++v)
        flatVertex_[v] = flatVertex_[v] && hasEdge[v];
    buildGrid();
}

void TriangleMesh::buildGrid() {
    // Cells about as wide as a typical triangle is *narrow* (twice its area over its longest
    // edge): a tessellated shell or cap is made of long thin triangles, and binning them by
    // their bounding boxes into cells as long as they are put hundreds of triangles into each
    // cell. Each triangle goes into the cells it passes near (centre within half a cell
    // diagonal of it), not into every cell of its box. At most ~2 million cells.
    std::vector<double> width;
    width.reserve(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t) {
        if (isDegenerate(t)) continue;
        double longest = 0.0;
        for (int k = 0; k < 3; ++k)
            longest =
                std::max(longest, (vertex_[tri_[t][(k + 1) % 3]] - vertex_[tri_[t][k]]).norm());
        width.push_back(2.0 * area_[t] / longest);
    }
    const Vec3 size = hi_ - lo_;
    double typical = size.maxCoeff();
    if (!width.empty()) {
        auto mid = width.begin() + static_cast<std::ptrdiff_t>(width.size() / 2);
        std::nth_element(width.begin(), mid, width.end());
        typical = *mid;
    }
    cell_ = std::max({typical, size.maxCoeff() / 128.0, 1e-12});
    // Each triangle is tested against every cell of its box: a few large triangles slanted
    // across all three axes (a mesh of slivers and sheets) would test millions of cells each
    // (found by the fuzzer: two triangles, 13 s). Coarser cells, then, until the tests number
    // at most 4096 a triangle (or 200,000 in all); the long thin triangles of a tessellated
    // shell take some hundreds each.
    for (;;) {
        double tests = 0.0;
        for (std::size_t t = 0; t < tri_.size(); ++t) {
            const Vec3 &va = vertex_[tri_[t][0]], &vb = vertex_[tri_[t][1]],
                       &vc = vertex_[tri_[t][2]];
            const Vec3 box = va.cwiseMax(vb).cwiseMax(vc) - va.cwiseMin(vb).cwiseMin(vc);
            tests += (std::floor(box.x() / cell_) + 2) * (std::floor(box.y() / cell_) + 2) *
                     (std::floor(box.z() / cell_) + 2);
        }
        if (tests <= std::max(2e5, 4096.0 * static_cast<double>(tri_.size())) ||
            cell_ >= size.maxCoeff())
            break;
        cell_ *= 2.0;
    }
    for (int a = 0; a < 3; ++a)
        dims_[a] = std::max(1, static_cast<int>(std::ceil(size[a] / cell_)));
    const std::size_t nCells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
    const double halfDiagonal2 = 0.75 * cell_ * cell_ * (1.0 + 1e-9);
    auto cellRange = [&](const Vec3& a, const Vec3& b, std::array<int, 3>& i0,
                         std::array<int, 3>& i1) {
        for (int k = 0; k < 3; ++k) {
            i0[k] =
                std::clamp(static_cast<int>(std::floor((a[k] - lo_[k]) / cell_)), 0, dims_[k] - 1);
            i1[k] =
                std::clamp(static_cast<int>(std::floor((b[k] - lo_[k]) / cell_)), 0, dims_[k] - 1);
        }
    };
    auto cellIndex = [&](int x, int y, int z) {
        return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
    };
    // each triangle tested once against the cells of its box (the test is the cost: a
    // nearest point per cell), the hits kept as (cell, triangle), then sorted into the cells by
    // counting, in triangle order within a cell
    std::vector<std::pair<std::uint32_t, std::int32_t>> hits;
    hits.reserve(2 * tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t) {
        if (isDegenerate(t)) continue;
        const Vec3 &va = vertex_[tri_[t][0]], &vb = vertex_[tri_[t][1]], &vc = vertex_[tri_[t][2]];
        const Vec3 a = va.cwiseMin(vb).cwiseMin(vc), b = va.cwiseMax(vb).cwiseMax(vc);
        std::array<int, 3> i0, i1;
        cellRange(a, b, i0, i1);
        const bool one = i0 == i1;
        for (int z = i0[2]; z <= i1[2]; ++z)
            for (int y = i0[1]; y <= i1[1]; ++y)
                for (int x = i0[0]; x <= i1[0]; ++x) {
                    if (!one) {
                        // conservative: every point of the cell is within half a diagonal of
                        // its centre, so a triangle meeting the cell passes this test
                        const Vec3 mid = lo_ + cell_ * Vec3(x + 0.5, y + 0.5, z + 0.5);
                        if ((nearestOnTriangle(mid, va, vb, vc).p - mid).squaredNorm() >
                            halfDiagonal2)
                            continue;
                    }
                    hits.emplace_back(static_cast<std::uint32_t>(cellIndex(x, y, z)),
                                      static_cast<std::int32_t>(t));
                }
    }
    cellStart_.assign(nCells + 1, 0);
    for (const auto& h : hits)
        ++cellStart_[h.first + 1];
    for (std::size_t c = 0; c < nCells; ++c)
        cellStart_[c + 1] += cellStart_[c];
    cellTri_.resize(hits.size());
    std::vector<std::uint32_t> cursor(cellStart_.begin(), cellStart_.end() - 1);
    for (const auto& h : hits)
        cellTri_[cursor[h.first]++] = h.second;
}

std::vector<Triangle> TriangleMesh::soup() const {
    std::vector<Triangle> out(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t)
        for (int k = 0; k < 3; ++k)
            out[t][k] = vertex_[tri_[t][k]];
    return out;
}

std::vector<std::int64_t> TriangleMesh::vertexIndices() const {
    std::vector<std::int64_t> out(3 * tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t)
        for (std::size_t k = 0; k < 3; ++k)
            out[3 * t + k] = tri_[t][k];
    return out;
}

MeshReport TriangleMesh::check() const {
    MeshReport r;
    for (std::size_t t = 0; t < tri_.size(); ++t) {
        const auto ti = static_cast<std::int32_t>(t);
        if (isDegenerate(t)) r.degenerate.push_back(ti);
        bool open = false, many = false;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t n = edge_[static_cast<std::size_t>(triEdge_[t][k])].nTri;
            open |= n == 1;
            many |= n > 2;
        }
        if (open) r.openEdges.push_back(ti);
        if (many) r.nonManifold.push_back(ti);
    }
    return r;
}

std::vector<std::string> MeshReport::warnings(const std::string& meshName) const {
    std::vector<std::string> out;
    auto list = [&](const std::vector<std::int32_t>& v, const std::string& what) {
        if (v.empty()) return;
        std::string s = meshName + ": " + std::to_string(v.size()) + " triangle" +
                        (v.size() > 1 ? "s " : " ") + what + " (triangle";
        s += v.size() > 1 ? "s " : " ";
        for (std::size_t k = 0; k < v.size() && k < 10; ++k)
            s += (k ? ", " : "") + std::to_string(v[k]);
        s += v.size() > 10 ? ", ...)" : ")";
        out.push_back(s);
    };
    list(degenerate, "with (near) zero area, ignored in contacts");
    list(openEdges, "with an open edge (the surface has a boundary or a gap there)");
    list(nonManifold, "with an edge shared by three or more triangles");
    return out;
}

bool TriangleMesh::inNormalCone(std::int32_t feature, const Vec3& p, const Vec3& c) const {
    const auto nT = static_cast<std::int32_t>(tri_.size());
    const auto nE = static_cast<std::int32_t>(edge_.size());
    const Vec3 toC = c - p;
    if (feature < nT) return true; // the face interior: the foot of the perpendicular
    // Round-off: a centre right over an edge must not fail the test for both faces. Accepting
    // a feature up to this angle off its cone can also accept a face's neighbour feature, but
    // then both points lie within kConeSlack |toC| of each other and nearestPoints merges them.
    const double slack = kConeSlack * toC.norm();
    if (feature < nT + nE) {
        // an edge point is a minimum unless c lies over one of the faces that share the edge
        const Edge& e = edge_[static_cast<std::size_t>(feature - nT)];
        const Vec3 v0 = vertex_[e.v0];
        const Vec3 u = (vertex_[e.v1] - v0).normalized();
        for (std::uint32_t k = 0; k < e.nTri; ++k) {
            const auto t = static_cast<std::size_t>(edgeTri_[e.firstTri + k]);
            if (isDegenerate(t)) continue;
            std::int32_t o = tri_[t][0];
            for (int m = 0; m < 3; ++m)
                if (tri_[t][m] != e.v0 && tri_[t][m] != e.v1) o = tri_[t][m];
            Vec3 w = vertex_[o] - v0;
            w -= w.dot(u) * u; // into the face, square to the edge
            if (toC.dot(w) > slack * w.norm()) return false;
        }
        return true;
    }
    // a vertex is a minimum unless some edge from it leads closer
    const auto v = static_cast<std::size_t>(feature - nT - nE);
    for (std::uint32_t k = vertexNbStart_[v]; k < vertexNbStart_[v + 1]; ++k)
        if (toC.dot(vertex_[vertexNb_[k]] - vertex_[v]) >
            slack * (vertex_[vertexNb_[k]] - vertex_[v]).norm())
            return false;
    return true;
}

void TriangleMesh::gather(const Vec3& c, double reach, std::vector<std::int32_t>& cand) const {
    cand.clear();
    for (int k = 0; k < 3; ++k)
        if (c[k] + reach < lo_[k] || c[k] - reach > hi_[k]) return;
    std::array<int, 3> i0, i1;
    // clamped before the conversion: a far or huge query is outside int's range
    auto index = [&](double at, int k) {
        return static_cast<int>(
            std::clamp(std::floor((at - lo_[k]) / cell_), 0.0, static_cast<double>(dims_[k] - 1)));
    };
    for (int k = 0; k < 3; ++k) {
        i0[k] = index(c[k] - reach, k);
        i1[k] = index(c[k] + reach, k);
    }
    // a triangle spanning several cells is met more than once, so each query stamps what it has
    // seen (per thread; the stamp is unique per query, so one array serves every mesh)
    thread_local std::vector<std::uint64_t> seen;
    thread_local std::uint64_t query = 0;
    if (seen.size() < tri_.size()) seen.resize(tri_.size(), 0);
    ++query;
    for (int z = i0[2]; z <= i1[2]; ++z)
        for (int y = i0[1]; y <= i1[1]; ++y)
            for (int x = i0[0]; x <= i1[0]; ++x) {
                const std::size_t cell =
                    (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
                for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
                    const std::int32_t t = cellTri_[k];
                    if (seen[static_cast<std::size_t>(t)] == query) continue;
                    seen[static_cast<std::size_t>(t)] = query;
                    cand.push_back(t);
                }
            }
    // in triangle order: what a query finds (which triangle reports a shared edge or vertex
    // first) must not depend on the grid's cells, nor on the box the query covered
    std::sort(cand.begin(), cand.end());
}

void TriangleMesh::trianglesNear(const Vec3& c, double reach,
                                 std::vector<std::int32_t>& out) const {
    thread_local std::vector<std::int32_t> cand;
    gather(c, reach, cand);
    trianglesNearAmong(c, reach, cand.data(), cand.size(), out);
}

void TriangleMesh::trianglesNearAmong(const Vec3& c, double reach, const std::int32_t* among,
                                      std::size_t nAmong, std::vector<std::int32_t>& out) const {
    out.clear();
    const double reach2 = reach * reach;
    for (std::size_t k = 0; k < nAmong; ++k) {
        const auto& v = tri_[static_cast<std::size_t>(among[k])];
        const TriangleNearest q = nearestOnTriangle(c, vertex_[v[0]], vertex_[v[1]], vertex_[v[2]]);
        if ((c - q.p).squaredNorm() < reach2) out.push_back(among[k]);
    }
}

double TriangleMesh::distanceTo(std::int32_t t, const Vec3& c) const {
    const auto& v = tri_[static_cast<std::size_t>(t)];
    return (c - nearestOnTriangle(c, vertex_[v[0]], vertex_[v[1]], vertex_[v[2]]).p).norm();
}

bool TriangleMesh::shallowFold(std::int32_t a, std::int32_t b, const Vec3& c) const {
    const auto& ta = tri_[static_cast<std::size_t>(a)];
    const auto& tb = tri_[static_cast<std::size_t>(b)];
    bool shared = false;
    for (const std::int32_t va : ta)
        for (const std::int32_t vb : tb)
            shared |= va == vb;
    if (!shared) return false;
    // both normals turned towards c (the side the particle is on)
    Vec3 na = normal_[static_cast<std::size_t>(a)], nb = normal_[static_cast<std::size_t>(b)];
    if ((c - vertex_[ta[0]]).dot(na) < 0.0) na = -na;
    if ((c - vertex_[tb[0]]).dot(nb) < 0.0) nb = -nb;
    return na.dot(nb) >= kShallowFoldCos;
}

double TriangleMesh::signedDistance(const Vec3& c, double reach) const {
    thread_local std::vector<std::int32_t> cand;
    gather(c, reach, cand);
    double best = reach * reach;
    std::int32_t bestT = -1;
    TriangleNearest q{};
    for (const std::int32_t t : cand) {
        if (isDegenerate(static_cast<std::size_t>(t))) continue;
        const auto& v = tri_[static_cast<std::size_t>(t)];
        const TriangleNearest n = nearestOnTriangle(c, vertex_[v[0]], vertex_[v[1]], vertex_[v[2]]);
        const double d2 = (c - n.p).squaredNorm();
        if (d2 < best) best = d2, bestT = t, q = n;
    }
    if (bestT < 0) return reach;
    const auto t = static_cast<std::size_t>(bestT);
    // the pseudo-normal of the feature the nearest point is on: a face's own normal; an edge's
    // triangles' normals summed; a vertex's triangles' normals weighted by their angle at it
    // (every triangle at that vertex is as near as the vertex, so among the candidates)
    Vec3 n = normal_[t];
    if (q.kind == 1) {
        n = Vec3::Zero();
        for (const std::int32_t e : edgeTriangles(static_cast<std::size_t>(triEdge_[t][q.k])))
            n += normal_[static_cast<std::size_t>(e)];
    } else if (q.kind == 2) {
        const std::int32_t vertex = tri_[t][q.k];
        n = Vec3::Zero();
        for (const std::int32_t o : cand) {
            const auto& v = tri_[static_cast<std::size_t>(o)];
            if (isDegenerate(static_cast<std::size_t>(o))) continue;
            for (int k = 0; k < 3; ++k)
                if (v[k] == vertex) {
                    const Vec3 a = vertex_[v[(k + 1) % 3]] - vertex_[vertex];
                    const Vec3 b = vertex_[v[(k + 2) % 3]] - vertex_[vertex];
                    const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
                    n += angle * normal_[static_cast<std::size_t>(o)];
                }
        }
    }
    const double d = std::sqrt(best);
    return (c - q.p).dot(n) >= 0.0 ? d : -d;
}

int TriangleMesh::nearestPoints(const Vec3& c, double reach, MeshPoint* out, int maxOut) const {
    thread_local std::vector<std::int32_t> cand;
    gather(c, reach, cand);
    return nearestPointsAmong(c, reach, cand.data(), cand.size(), out, maxOut);
}

int TriangleMesh::nearestPointsAmong(const Vec3& c, double reach, const std::int32_t* among,
                                     std::size_t nAmong, MeshPoint* out, int maxOut) const {
    thread_local std::vector<MeshPoint> found;
    found.clear();
    const auto nT = static_cast<std::int32_t>(tri_.size());
    const auto nE = static_cast<std::int32_t>(edge_.size());
    const double reach2 = reach * reach;
    for (std::size_t m = 0; m < nAmong; ++m) {
        const std::int32_t t = among[m];
        const auto& v = tri_[static_cast<std::size_t>(t)];
        const TriangleNearest q = nearestOnTriangle(c, vertex_[v[0]], vertex_[v[1]], vertex_[v[2]]);
        const double d2 = (c - q.p).squaredNorm();
        if (d2 >= reach2) continue;
        const std::int32_t feature = q.kind == 0   ? t
                                     : q.kind == 1 ? nT + triEdge_[static_cast<std::size_t>(t)][q.k]
                                                   : nT + nE + v[q.k];
        if (std::any_of(found.begin(), found.end(),
                        [&](const MeshPoint& f) { return f.feature == feature; }))
            continue;
        if (!inNormalCone(feature, q.p, c)) continue;
        found.push_back({q.p, std::sqrt(d2), feature, t, normal_[static_cast<std::size_t>(t)]});
    }
    std::sort(found.begin(), found.end(), [](const MeshPoint& a, const MeshPoint& b) {
        return std::tie(a.distance, a.feature) < std::tie(b.distance, b.feature);
    });
    // two features can meet at one point only on a boundary of their regions (a centre right
    // over an edge, in round-off): one contact there, the nearer feature's. And two faces of a
    // shallow concave fold (they share a vertex, normals towards c within 20 deg) are one
    // faceted surface: the nearer face's contact only.
    int n = 0;
    for (const MeshPoint& f : found) {
        bool same = false;
        for (int k = 0; k < n && !same; ++k) {
            same = (out[k].point - f.point).squaredNorm() <= kSamePoint * kSamePoint * reach2;
            if (!same && f.feature < nT && out[k].feature < nT)
                same = shallowFold(out[k].feature, f.feature, c);
        }
        if (same) continue;
        if (n == maxOut) break;
        out[n++] = f;
    }
    return n;
}

} // namespace dem
