#include "contact/ShapeTriangleContact.hpp"

#include "shapes/SupportFunction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dem {

namespace {

/// Relative slack of a vertex's normal-cone test (as the sphere search's) and of an edge's ends.
constexpr double kConeSlack = 1e-10;
constexpr double kEndSlack = 1e-10;

/// The body's support along the unit mesh-frame direction dir: h, the support point (mesh frame,
/// from the centre) and the Hessian (body frame for a superquadric).
SupportValue supportOf(const ContactBody& b, const Vec3& dir) {
    if (!b.shape) return sphereSupport(b.radius, dir);
    SupportValue s = superquadricSupport(*b.shape, b.rotation.transpose() * dir);
    s.point = b.rotation * s.point;
    return s;
}

/// t.H t for the Hessian of supportOf and a mesh-frame vector t.
double curvatureAlong(const ContactBody& b, const SupportValue& s, const Vec3& t) {
    const Vec3 bt = b.shape ? Vec3(b.rotation.transpose() * t) : t;
    return bt.dot(s.hessian * bt);
}

bool inside(const ContactBody& b, const Vec3& y) {
    const Vec3 r = y - b.x;
    if (!b.shape) return r.squaredNorm() < b.radius * b.radius;
    return b.shape->insideFunction(b.rotation.transpose() * r) < 1.0;
}

/// Newton steps on the depth of the point v in the body, g(n) = h(-n) + (v - x).n over unit n
/// (from v into the body), from ShapeContact's answer: that one stops once g is exact to its
/// tolerance, where the direction is still off by about the square root of it (g itself is then
/// flat to round-off, so each step must instead shrink the gradient). Gives the depth, the
/// direction and the middle of the overlap.
void polishPointDepth(const ContactBody& b, const Vec3& v, Vec3& n, double& depth, Vec3& mid) {
    const Vec3 rel = v - b.x;
    SupportValue sv = supportOf(b, -n);
    const auto tangential = [&](const Vec3& dir, const SupportValue& s) {
        const Vec3 grad = rel - s.point; // of g in R^3
        return Vec3(grad - grad.dot(dir) * dir);
    };
    Vec3 r = tangential(n, sv);
    for (int it = 0; it < 4 && r.norm() > 0.0; ++it) {
        const double g = sv.h + rel.dot(n);
        const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 t1 = (a - a.dot(n) * n).normalized(), t2 = n.cross(t1);
        const double g1 = r.dot(t1), g2 = r.dot(t2);
        const Vec3 b1 = b.shape ? Vec3(b.rotation.transpose() * t1) : t1;
        const Vec3 b2 = b.shape ? Vec3(b.rotation.transpose() * t2) : t2;
        const double h11 = b1.dot(sv.hessian * b1) - g, h22 = b2.dot(sv.hessian * b2) - g;
        const double h12 = b1.dot(sv.hessian * b2), det = h11 * h22 - h12 * h12;
        if (!(h11 > 0.0 && h22 > 0.0 && det > 0.0)) break;
        const double x1 = -(h22 * g1 - h12 * g2) / det, x2 = -(h11 * g2 - h12 * g1) / det;
        if (!(std::abs(x1) + std::abs(x2) < 1e-2)) break; // only from close by
        const Vec3 next = (n + x1 * t1 + x2 * t2).normalized();
        const SupportValue sn = supportOf(b, -next);
        const Vec3 rn = tangential(next, sn);
        if (!(rn.norm() < r.norm())) break;
        n = next, sv = sn, r = rn;
    }
    depth = sv.h + rel.dot(n);
    mid = 0.5 * (b.x + sv.point + v);
}

/// A triangle within reach, as a face.
struct Face {
    Vec3 n;          ///< unit normal, turned towards the body's centre
    double distance; ///< of the centre from the plane
    int root;        ///< union-find over flat edges; then its plane piece (the least member)
    Vec3 deep;       ///< the body's support point along -n (absolute; evaluated for roots)
};

/// An edge's overlap along u(th) = cos th t1 + sin th t2 (t1 from the edge's line to the centre,
/// t2 = e x t1): f = h(-u) + (a - x).u, with f' and f'' in th.
struct ArcPoint {
    double th = 0.0, f = 0.0, df = 0.0, d2f = 0.0;
    Vec3 u, support; ///< the direction; the support point along -u, from the centre
};

class Arc {
  public:
    Arc(const ContactBody& b, const Vec3& aRel, const Vec3& t1, const Vec3& t2)
        : b_(b), aRel_(aRel), t1_(t1), t2_(t2) {}

    ArcPoint at(double th) const {
        ArcPoint p;
        p.th = th;
        const double c = std::cos(th), s = std::sin(th);
        p.u = c * t1_ + s * t2_;
        const Vec3 up = -s * t1_ + c * t2_;
        const SupportValue sv = supportOf(b_, -p.u);
        p.support = sv.point;
        p.f = sv.h + aRel_.dot(p.u);
        p.df = (aRel_ - sv.point).dot(up);
        p.d2f = curvatureAlong(b_, sv, up) - p.f;
        return p;
    }

  private:
    const ContactBody& b_;
    Vec3 aRel_, t1_, t2_;
};

/// The least of f over [lo.th, hi.th]: an end where f rises into the arc from it, else the root
/// of f' between them by Newton steps kept inside the bracket (bisection where a step would leave
/// it or gains too little: near the flat faces of blocky shapes f' is steep and curved).
ArcPoint minimise(const Arc& arc, const ArcPoint& lo, const ArcPoint& hi) {
    if (!(lo.df < 0.0) && !(hi.df > 0.0)) return lo.f <= hi.f ? lo : hi;
    if (!(lo.df < 0.0)) return lo;
    if (!(hi.df > 0.0)) return hi;
    double xl = lo.th, xh = hi.th;
    // start from the centre's direction if inside, else the secant
    double x = 0.0;
    if (!(x > xl && x < xh)) x = xl - lo.df * (xh - xl) / (hi.df - lo.df);
    ArcPoint p = arc.at(x);
    double dxOld = xh - xl, dx = dxOld;
    for (int it = 0; it < 100 && p.df != 0.0; ++it) {
        if (p.df < 0.0)
            xl = p.th;
        else
            xh = p.th;
        double xn = p.th - p.df / p.d2f;
        const bool newton =
            p.d2f > 0.0 && xn > xl && xn < xh && std::abs(2.0 * p.df) <= std::abs(dxOld * p.d2f);
        dxOld = dx;
        if (!newton) xn = 0.5 * (xl + xh);
        dx = xn - p.th;
        if (xn == p.th) break;
        p = arc.at(xn);
        if (std::abs(dx) < 1e-14 || xh - xl < 1e-14) break;
    }
    return p;
}

} // namespace

int shapeMeshContacts(const TriangleMesh& mesh, const ContactBody& body, MeshShapeTouch* out,
                      int maxOut, const std::int32_t* among, std::size_t nAmong) {
    const double R = body.radius;
    const Vec3& c = body.x;
    // per-thread scratch; the stamps mark what this query has seen (unique per query, so one
    // array serves every mesh)
    thread_local std::vector<std::int32_t> cand, edges, vertices, edgesTouched, localOf;
    thread_local std::vector<std::uint64_t> triStamp, edgeStamp, vertexStamp;
    thread_local std::uint64_t query = 0;
    thread_local std::vector<Face> faces;
    thread_local std::vector<int> best;
    thread_local std::vector<double> bestScore;
    thread_local std::vector<char> owned, near;
    thread_local std::vector<MeshShapeTouch> found;
    if (among)
        mesh.trianglesNearAmong(c, R, among, nAmong, cand);
    else
        mesh.trianglesNear(c, R, cand);
    if (cand.empty()) return 0;
    const std::size_t nc = cand.size();
    const auto nT = static_cast<std::int32_t>(mesh.nTriangles());
    const auto nE = static_cast<std::int32_t>(mesh.nEdges());
    if (triStamp.size() < mesh.nTriangles())
        triStamp.resize(mesh.nTriangles(), 0), localOf.resize(mesh.nTriangles(), -1);
    if (edgeStamp.size() < mesh.nEdges()) edgeStamp.resize(mesh.nEdges(), 0);
    if (vertexStamp.size() < mesh.nVertices()) vertexStamp.resize(mesh.nVertices(), 0);
    ++query;
    const auto tri = [&](std::size_t k) { return static_cast<std::size_t>(cand[k]); };
    for (std::size_t k = 0; k < nc; ++k)
        triStamp[tri(k)] = query, localOf[tri(k)] = static_cast<std::int32_t>(k);
    // the local index of triangle t, or -1
    const auto local = [&](std::int32_t t) {
        const auto ts = static_cast<std::size_t>(t);
        return triStamp[ts] == query ? static_cast<int>(localOf[ts]) : -1;
    };
    const auto slotOf = [&](std::size_t t, std::int32_t e) {
        int m = 0;
        while (m < 2 && mesh.triangleEdge(t, m) != e)
            ++m;
        return m;
    };
    found.clear();
    edgesTouched.clear();

    // ---- faces: plane pieces joined across flat edges, each deciding with one support point
    faces.resize(nc);
    for (std::size_t k = 0; k < nc; ++k) {
        const Vec3& nt = mesh.normal(tri(k));
        const double dc =
            (c - mesh.vertex(static_cast<std::size_t>(mesh.triangle(tri(k))[0]))).dot(nt);
        faces[k] = {dc >= 0.0 ? nt : Vec3(-nt), std::abs(dc), static_cast<int>(k), c};
    }
    const auto find = [&](int k) {
        while (faces[static_cast<std::size_t>(k)].root != k) {
            int& up = faces[static_cast<std::size_t>(k)].root;
            up = faces[static_cast<std::size_t>(up)].root;
            k = up;
        }
        return k;
    };
    for (std::size_t k = 0; k < nc; ++k)
        for (int m = 0; m < 3; ++m) {
            const std::int32_t e = mesh.triangleEdge(tri(k), m);
            if (!mesh.flatEdge(static_cast<std::size_t>(e))) continue;
            for (const std::int32_t t2 : mesh.edgeTriangles(static_cast<std::size_t>(e))) {
                const int j = t2 == cand[k] ? -1 : local(t2);
                if (j < 0) continue;
                const int ra = find(static_cast<int>(k)), rb = find(j);
                // the member of least number is the root: the piece's reference, whose support
                // point decides for all of them
                if (ra == rb) continue;
                const bool aFirst =
                    cand[static_cast<std::size_t>(ra)] < cand[static_cast<std::size_t>(rb)];
                faces[static_cast<std::size_t>(aFirst ? rb : ra)].root = aFirst ? ra : rb;
            }
        }
    // a piece whose planes all lie beyond the bounding sphere touches nothing, nor do its edges
    // (they lie in those planes, out of reach): its support point is never asked for
    near.assign(nc, 0);
    for (std::size_t k = 0; k < nc; ++k) {
        faces[k].root = find(static_cast<int>(k));
        if (faces[k].distance < R) near[static_cast<std::size_t>(faces[k].root)] = 1;
    }
    for (std::size_t r = 0; r < nc; ++r)
        if (near[r]) faces[r].deep = c + supportOf(body, -faces[r].n).point;
    const auto piecePoint = [&](std::size_t k) -> const Vec3& {
        return faces[static_cast<std::size_t>(faces[k].root)].deep;
    };
    // the signed distance of the piece's support point into triangle k across its edge m: the one
    // number that gives the touch to the face (>= 0) or to the edge (< 0)
    const auto into = [&](std::size_t k, int m) {
        const Vec3 a = mesh.vertex(static_cast<std::size_t>(mesh.triangle(tri(k))[m]));
        return (piecePoint(k) - a).dot(mesh.inwardNormal(tri(k), m));
    };

    // a face owns the touch if its piece's support point lies over it: one face per piece (two
    // can share it only across a flat edge, where the test has slack so that none misses it);
    // its overlap and deepest point are then its own plane's
    best.assign(nc, -1);
    bestScore.assign(nc, -std::numeric_limits<double>::infinity());
    owned.assign(nc, 0);
    for (std::size_t k = 0; k < nc; ++k) {
        const auto r = static_cast<std::size_t>(faces[k].root);
        if (!near[r]) continue;
        double score = std::numeric_limits<double>::infinity();
        bool in = true;
        for (int m = 0; m < 3 && in; ++m) {
            const double s = into(k, m);
            double slack = 0.0;
            if (mesh.flatEdge(static_cast<std::size_t>(mesh.triangleEdge(tri(k), m)))) {
                const Vec3 a = mesh.vertex(static_cast<std::size_t>(mesh.triangle(tri(k))[m]));
                slack = 1e-9 * R + TriangleMesh::kFlatAngle * (piecePoint(k) - a).norm();
            }
            in = s >= -slack;
            score = std::min(score, s);
        }
        if (in && score > bestScore[r]) best[r] = static_cast<int>(k), bestScore[r] = score;
    }
    for (std::size_t r = 0; r < nc; ++r) {
        if (best[r] < 0) continue;
        const auto k = static_cast<std::size_t>(best[r]);
        const Face& f = faces[k];
        const SupportValue sv = supportOf(body, -f.n);
        const double overlap = sv.h - f.distance;
        if (!(overlap > 0.0)) continue;
        owned[r] = 1;
        found.push_back({f.n, overlap, Vec3(c + sv.point + 0.5 * overlap * f.n), cand[k], cand[k]});
    }

    // ---- edges: the least overlap over the wedge between the faces' normals
    edges.clear();
    for (std::size_t k = 0; k < nc; ++k)
        for (int m = 0; m < 3; ++m) {
            const auto e = static_cast<std::size_t>(mesh.triangleEdge(tri(k), m));
            if (edgeStamp[e] == query || mesh.flatEdge(e)) continue;
            edgeStamp[e] = query;
            edges.push_back(static_cast<std::int32_t>(e));
        }
    for (const std::int32_t e : edges) {
        const auto es = static_cast<std::size_t>(e);
        const Vec3 a = mesh.vertex(static_cast<std::size_t>(mesh.edgeVertex(es, 0)));
        const Vec3 ab = mesh.vertex(static_cast<std::size_t>(mesh.edgeVertex(es, 1))) - a;
        const double len = ab.norm();
        if (!(len > 0.0)) continue;
        const Vec3 ed = ab / len;
        const double along = (c - a).dot(ed);
        if ((c - a - std::clamp(along, 0.0, len) * ed).squaredNorm() >= R * R) continue;
        Vec3 t1 = c - a - along * ed;
        const double dl = t1.norm();
        if (!(dl > 1e-12 * R)) continue; // the centre on the edge's line: no direction to it
        t1 /= dl;
        const Vec3 t2 = ed.cross(t1);
        // the arc: directions square to the edge, towards the centre's side, along which no face
        // of the edge leads outwards (u.w <= 0 for each face's inward direction w)
        constexpr double kHalfPi = 0.5 * kPi;
        double lo = -kHalfPi, hi = kHalfPi;
        bool ok = true, any = false;
        int facing = -1;
        for (const std::int32_t t : mesh.edgeTriangles(es)) {
            if (mesh.degenerate(static_cast<std::size_t>(t))) continue;
            const int j = local(t);
            if (j < 0) { // a triangle of an edge within reach is within reach; round-off aside
                ok = false;
                break;
            }
            const auto jk = static_cast<std::size_t>(j);
            const int m = slotOf(static_cast<std::size_t>(t), e);
            // owned by a face, or beside a plane piece that has its touch
            if (!(into(jk, m) < 0.0) || owned[static_cast<std::size_t>(faces[jk].root)]) {
                ok = false;
                break;
            }
            any = true;
            const Vec3& w = mesh.inwardNormal(static_cast<std::size_t>(t), m);
            const double psi = std::atan2(-w.dot(t2), -w.dot(t1));
            if (psi >= 0.0)
                lo = std::max(lo, psi - kHalfPi);
            else
                hi = std::min(hi, psi + kHalfPi);
            if (facing < 0 ||
                faces[jk].n.dot(t1) > faces[static_cast<std::size_t>(facing)].n.dot(t1))
                facing = j;
        }
        if (!ok || !any || !(hi > lo)) continue;
        const Arc arc(body, a - c, t1, t2);
        const ArcPoint pl = arc.at(lo);
        if (!(pl.f > 0.0)) continue; // the least is below it: no overlap
        const ArcPoint ph = arc.at(hi);
        if (!(ph.f > 0.0)) continue;
        const ArcPoint p = minimise(arc, pl, ph);
        if (!(p.f > 0.0)) continue;
        // between the ends, else a vertex's
        const double s = (c + p.support - a).dot(ed) / len;
        if (s < -kEndSlack || s > 1.0 + kEndSlack) continue;
        found.push_back({p.u, p.f, Vec3(c + p.support + 0.5 * p.f * p.u), nT + e,
                         cand[static_cast<std::size_t>(facing)]});
        edgesTouched.push_back(e);
    }

    // ---- vertices: the depth of the point in the body
    vertices.clear();
    for (std::size_t k = 0; k < nc; ++k)
        for (int m = 0; m < 3; ++m) {
            const auto v = static_cast<std::size_t>(mesh.triangle(tri(k))[m]);
            if (vertexStamp[v] == query || mesh.flatVertex(v)) continue;
            vertexStamp[v] = query;
            vertices.push_back(static_cast<std::int32_t>(v));
        }
    for (const std::int32_t v : vertices) {
        const auto vs = static_cast<std::size_t>(v);
        const Vec3& pv = mesh.vertex(vs);
        if ((pv - c).squaredNorm() >= R * R || !inside(body, pv)) continue;
        // not beside a plane piece or an edge that has its touch
        bool ok = true;
        for (std::size_t k = 0; k < nc && ok; ++k) {
            const auto& tv = mesh.triangle(tri(k));
            if ((tv[0] == v || tv[1] == v || tv[2] == v) &&
                owned[static_cast<std::size_t>(faces[k].root)])
                ok = false;
        }
        for (const std::int32_t e : edgesTouched)
            if (mesh.edgeVertex(static_cast<std::size_t>(e), 0) == v ||
                mesh.edgeVertex(static_cast<std::size_t>(e), 1) == v)
                ok = false;
        if (!ok) continue;
        ContactBody point;
        point.x = pv;
        const ShapeContact sc = shapeContact(body, point, Vec3::Zero());
        if (!sc.touching || !(sc.overlap > 0.0)) continue;
        double depth = sc.overlap;
        Vec3 n = sc.normal, mid = sc.point; // from the vertex into the body; the midpoint
        polishPointDepth(body, pv, n, depth, mid);
        // a local maximum of the depth over the surface: no edge from v leads deeper
        for (const std::int32_t w : mesh.vertexNeighbours(vs)) {
            const Vec3 d = mesh.vertex(static_cast<std::size_t>(w)) - pv;
            if (n.dot(d) > kConeSlack * d.norm()) ok = false;
        }
        if (!ok) continue;
        int facing = -1;
        for (std::size_t k = 0; k < nc; ++k) {
            const auto& tv = mesh.triangle(tri(k));
            if ((tv[0] == v || tv[1] == v || tv[2] == v) &&
                (facing < 0 ||
                 faces[k].n.dot(n) > faces[static_cast<std::size_t>(facing)].n.dot(n)))
                facing = static_cast<int>(k);
        }
        found.push_back({n, depth, mid, nT + nE + v, cand[static_cast<std::size_t>(facing)]});
    }

    // two features can report one touch only where their regions meet (two edges in line at
    // their common vertex, in round-off): one contact there
    int n = 0;
    std::sort(found.begin(), found.end(), [](const MeshShapeTouch& x, const MeshShapeTouch& y) {
        return x.overlap > y.overlap || (x.overlap == y.overlap && x.feature < y.feature);
    });
    for (const MeshShapeTouch& f : found) {
        bool same = false;
        for (int k = 0; k < n && !same; ++k)
            same = (out[k].point - f.point).squaredNorm() <= 1e-12 * R * R &&
                   out[k].normal.dot(f.normal) > 1.0 - 1e-9;
        if (same) continue;
        if (n == maxOut) break;
        out[n++] = f;
    }
    return n;
}

} // namespace dem
