#include "contact/ShapeContact.hpp"

#include "contact/SupportLanes.hpp"
#include "shapes/SupportFunction.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

double square(double x) {
    return x * x;
}

/// Two unit vectors completing u to a right-handed orthonormal frame.
void tangentBasis(const Vec3& u, Vec3& t1, Vec3& t2) {
    const Vec3 a = std::abs(u.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    t1 = (a - a.dot(u) * u).normalized();
    t2 = u.cross(t1);
}

/// g at one direction, with what the steps need.
struct Trial {
    Vec3 u;
    double g;
    Vec3 pi, pj;          ///< support points relative to the centres
    Vec3 t1, t2;          ///< tangent basis at u
    double h11, h12, h22; ///< t_a . (H_i(u) + H_j(-u)) t_b
    double i11, i12, i22; ///< body i's part of them (j's is the rest)
};

/// Adds body b's support along the unit direction dir (world) to the trial: its value is
/// returned, its point stored in p, its curvature added in the tangent basis. The curvature is
/// formed in the body frame (the basis turned into it), which costs less than turning the
/// tensor into the world.
double addSupport(const ContactBody& b, const Vec3& dir, Vec3& p, Trial& t) {
    if (!b.shape) {
        p = b.radius * dir;
        t.h11 += b.radius, t.h22 += b.radius; // r (I - d d^T) on unit tangents
        return b.radius;
    }
    const Mat3& R = b.rotation;
    const Vec3 a1 = R.transpose() * t.t1, a2 = R.transpose() * t.t2;
    if (b.shape->n1 == b.shape->n2) {
        // Hessian k (diag(D) - p p^T) in the body frame (SupportForm): on the tangents,
        // a.H.b = k (sum D a b - (p.a)(p.b)), and p.a is the world point's along t
        const SupportForm f = oneExponentSupportForm(*b.shape, R.transpose() * dir);
        p = R * f.point;
        const Vec3 Da1 = f.diagonal.cwiseProduct(a1);
        const double p1 = p.dot(t.t1), p2 = p.dot(t.t2);
        t.h11 += f.k * (Da1.dot(a1) - p1 * p1);
        t.h12 += f.k * (Da1.dot(a2) - p1 * p2);
        t.h22 += f.k * (f.diagonal.cwiseProduct(a2).dot(a2) - p2 * p2);
        return f.h;
    }
    const SupportValue s = superquadricSupport(*b.shape, R.transpose() * dir);
    p = R * s.point;
    const Vec3 Ha1 = s.hessian * a1;
    t.h11 += a1.dot(Ha1), t.h12 += a2.dot(Ha1), t.h22 += a2.dot(s.hessian * a2);
    return s.h;
}

/// An upper bound of body b's support along the unit world direction dir, with no powers: the
/// least of its bounding box's and bounding sphere's (a superquadric lies inside both).
double outerSupport(const ContactBody& b, const Vec3& dir) {
    if (!b.shape) return b.radius;
    return std::min(boxSupport(*b.shape, b.rotation.transpose() * dir), b.radius);
}

class Search {
  public:
    Search(const ContactBody& i, const ContactBody& j, const ShapeContactSettings& s)
        : bi_(i), bj_(j), set_(s), d_(j.x - i.x), size_(i.radius + j.radius) {}

    /// g at u. The first evaluation of a pair comes from the lanes (SupportLanes.hpp, take());
    /// the later ones, which come one at a time, take the scalar support functions, which cost
    /// less alone than a padded vector of lanes.
    Trial eval(const Vec3& u) {
        ++evaluations;
        Trial t;
        t.u = u;
        t.h11 = t.h12 = t.h22 = 0.0;
        tangentBasis(u, t.t1, t.t2);
        const double hi = addSupport(bi_, u, t.pi, t);
        t.i11 = t.h11, t.i12 = t.h12, t.i22 = t.h22;
        t.g = hi + addSupport(bj_, -u, t.pj, t) - d_.dot(u);
        if (t.g < best.g) best = t;
        return t;
    }

    /// Lane k's evaluation as a trial.
    static Trial fromLane(const SupportLanes& L, std::size_t k) {
        Trial t;
        t.u = Vec3(L.u[0][k], L.u[1][k], L.u[2][k]);
        t.g = L.g[k];
        t.pi = Vec3(L.p[0][0][k], L.p[0][1][k], L.p[0][2][k]);
        t.pj = Vec3(L.p[1][0][k], L.p[1][1][k], L.p[1][2][k]);
        t.t1 = Vec3(L.t[0][0][k], L.t[0][1][k], L.t[0][2][k]);
        t.t2 = Vec3(L.t[1][0][k], L.t[1][1][k], L.t[1][2][k]);
        t.h11 = L.h[0][k], t.h12 = L.h[1][k], t.h22 = L.h[2][k];
        t.i11 = L.hi[0][k], t.i12 = L.hi[1][k], t.i22 = L.hi[2][k];
        return t;
    }

    /// A first evaluation done elsewhere (a batch's lane), counted as this search's.
    Trial take(const Trial& t) {
        ++evaluations;
        if (t.g < best.g) best = t;
        return t;
    }

    /// Newton (or scaled gradient) phase from u. Returns true when converged or separated.
    bool newton(const Vec3& u) { return newton(eval(u)); }

    /// The same from a first evaluation already made.
    bool newton(Trial cur) {
        for (int it = 0; it < set_.maxIterations; ++it) {
            if (cur.g < 0.0) return separated = true;
            const Vec3& t1 = cur.t1;
            const Vec3& t2 = cur.t2;
            const Vec3 r = cur.pi - cur.pj - d_; // gradient of g in R^3
            const double g1 = t1.dot(r), g2 = t2.dot(r);
            if (g1 * g1 + g2 * g2 <= square(set_.tolerance * size_)) return true;
            const double a = cur.h11 - cur.g, b = cur.h12, c = cur.h22 - cur.g;
            const double det = a * c - b * b;
            double x1, x2;
            if (a > 0.0 && c > 0.0 && det > 0.0) {
                x1 = -(c * g1 - b * g2) / det;
                x2 = -(a * g2 - b * g1) / det;
                // Newton decrement: what the step promises to gain. Small enough, g is exact
                // to the tolerance (near flat faces the direction is then still off by a tiny
                // angle that g, and so the force, does not feel).
                const double decrement = -(g1 * x1 + g2 * x2);
                if (decrement <= set_.tolerance * size_) return true;
                // Close enough for the quadratic model to be exact to far below the tolerance:
                // take the step on the model instead of evaluating its end (a persisting contact
                // of a bed usually ends here, at its first evaluation).
                if (decrement <= set_.modelTolerance * size_ && cur.g - 0.5 * decrement > 0.0 &&
                    modelStep(cur, x1, x2, decrement))
                    return true;
            } else {
                const double scale = std::max({0.5 * (a + c) + cur.g, cur.g, 1e-3 * size_});
                x1 = -g1 / scale, x2 = -g2 / scale;
            }
            if (!lineSearch(cur, x1 * t1 + x2 * t2)) return false;
            if (separated) return true;
        }
        return false;
    }

    /// Gradient descent with Barzilai-Borwein steps: slow but needs no curvature.
    bool gradientDescent(const Vec3& u) {
        Trial cur = eval(u);
        double step = 1.0 / size_;
        for (int it = 0; it < set_.maxFallbackIterations; ++it) {
            if (cur.g < 0.0) return separated = true;
            const Vec3 r = tangentialGradient(cur);
            if (r.norm() <= set_.tolerance * size_) return true;
            const Vec3 before = cur.u;
            const double gBefore = cur.g;
            if (!lineSearch(cur, -step * r)) return gBefore - cur.g <= set_.tolerance * size_;
            if (separated) return true;
            if (gBefore - cur.g <= 1e-3 * set_.tolerance * size_) return true;
            // BB step from the change of tangential gradient along the move
            const Vec3 s = cur.u - before;
            const Vec3 y = tangentialGradient(cur) - r;
            const double sy = s.dot(y);
            step = sy > 0.0 ? s.squaredNorm() / sy : 2.0 * step;
            step = std::min(step, 1.0 / (1e-6 * size_));
        }
        return false;
    }

    bool separated = false;
    int evaluations = 0;
    int modelSteps = 0;
    Trial best{Vec3::UnitZ(), HUGE_VAL, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
               0.0,           0.0,      0.0,          0.0,          0.0,          0.0};

  private:
    Vec3 tangentialGradient(const Trial& t) const { return t.pi - t.pj - t.g * t.u - d_; }

    /// Takes the tangent step x1 t1 + x2 t2 from t on the quadratic model, if it is fit for
    /// that: g falls by half the Newton decrement, and each support point slides by its body's
    /// curvature times the step (H u = 0, so the slide is tangential; body j is evaluated at -u,
    /// so its point moves the other way). Where the surface is smooth, g is then off by the
    /// cube of the step and the points by its square. Near the flat faces of blocky shapes the
    /// support point moves much faster than its linearisation says, so a slide longer than
    /// kModelSlide of the size is left to a real evaluation. Sets best; false if not taken.
    bool modelStep(const Trial& t, double x1, double x2, double decrement) {
        const double j11 = t.h11 - t.i11, j12 = t.h12 - t.i12, j22 = t.h22 - t.i22;
        const Vec3 slideI = (t.i11 * x1 + t.i12 * x2) * t.t1 + (t.i12 * x1 + t.i22 * x2) * t.t2;
        const Vec3 slideJ = (j11 * x1 + j12 * x2) * t.t1 + (j12 * x1 + j22 * x2) * t.t2;
        if (slideI.squaredNorm() + slideJ.squaredNorm() > square(kModelSlide * size_)) return false;
        best = t;
        best.u = (t.u + x1 * t.t1 + x2 * t.t2).normalized();
        best.g = t.g - 0.5 * decrement;
        best.pi += slideI;
        best.pj -= slideJ;
        ++modelSteps;
        return true;
    }

    static constexpr double kModelSlide = 1e-3;

    /// Slope of g along the great circle through t.u in the direction of the tangent step s
    /// taken from `from`.
    double slope(const Trial& t, const Vec3& from, const Vec3& s) const {
        return tangentialGradient(t).dot(s) / (from + s).norm();
    }

    /// Line search along the tangent step s (at most half a radian): accepts a point that lowers
    /// g enough (Armijo) where the slope has fallen to half (Wolfe). When a step overshoots the
    /// minimum (the slope changes sign, as Newton does near flat faces, where g grows like
    /// |angle|^(n/(n-1)) and the full step lands several times too far), the bracket is narrowed
    /// by secant steps on the slope. Replaces cur; false if nothing lowered g (stalled).
    bool lineSearch(Trial& cur, Vec3 s) {
        const double len = s.norm();
        if (len > 0.5) s *= 0.5 / len;
        const Vec3 u0 = cur.u;
        const double g0 = cur.g;
        const double d0 = tangentialGradient(cur).dot(s); // < 0: descent
        if (!(d0 < 0.0)) return false;
        double lo = 0.0, dlo = d0, hi = -1.0, dhi = 0.0, alpha = 1.0;
        Trial bestHere = cur;
        for (int k = 0; k < 30; ++k) {
            const Trial next = eval((u0 + alpha * s).normalized());
            if (next.g < 0.0) {
                cur = next;
                separated = true;
                return true;
            }
            if (next.g < bestHere.g) bestHere = next;
            const double dn = slope(next, u0, alpha * s) / alpha; // per unit alpha
            const bool armijo = next.g <= g0 + 1e-4 * alpha * d0;
            if (armijo && std::abs(dn) <= 0.5 * std::abs(d0)) {
                cur = next;
                return true;
            }
            if (!armijo || dn > 0.0) {
                hi = alpha, dhi = dn;
            } else {
                lo = alpha, dlo = dn;
            }
            if (hi < 0.0) { // still going down at the full step: accept it
                cur = next;
                return true;
            }
            // next trial: secant on the slope inside the bracket, kept off its ends
            double t =
                (dhi > 0.0 && dlo < 0.0) ? lo + (hi - lo) * dlo / (dlo - dhi) : 0.5 * (lo + hi);
            t = std::clamp(t, lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo));
            if ((hi - lo) * len < 1e-15) break;
            alpha = t;
        }
        if (bestHere.g < g0) {
            cur = bestHere;
            return true;
        }
        return false;
    }

    const ContactBody& bi_;
    const ContactBody& bj_;
    const ShapeContactSettings& set_;
    Vec3 d_;
    double size_;
};

} // namespace

namespace {

/// Where a pair's search starts, and what the bounds of the supports say there.
struct Start {
    Vec3 u;
    bool warm;    ///< started from a guess (else from the centre line)
    double outer; ///< g at u on bounds of the supports: < 0 means certainly apart
};

Vec3 centreLineOf(const ContactBody& i, const ContactBody& j) {
    const Vec3 d = j.x - i.x;
    const double dist = d.norm();
    return dist > 0.0 ? Vec3(d / dist) : Vec3::UnitZ();
}

/// Where the search starts, and the test on bounds of the supports there (the lanes make both
/// themselves).
Start startOf(const ContactBody& i, const ContactBody& j, const Vec3& guess) {
    Start st;
    const double gn = guess.norm();
    st.warm = gn > 0.0;
    st.u = st.warm ? Vec3(guess / gn) : centreLineOf(i, j);
    // A warm start that separated the bodies last step usually still does: test it on bounds
    // of the supports first, which needs no powers (most pairs of a dense bed are apart).
    st.outer = outerSupport(i, st.u) + outerSupport(j, -st.u) - (j.x - i.x).dot(st.u);
    return st;
}

ShapeContact apart(const Start& st) {
    ShapeContact c;
    c.overlap = st.outer;
    c.normal = -st.u;
    return c;
}

/// The search from its first evaluation to the end, and its result.
ShapeContact finish(Search& s, const ContactBody& i, const ContactBody& j, const Start& st,
                    const Trial& first) {
    ShapeContact c;
    bool ok = s.newton(first);
    if (!ok && !s.separated) {
        c.fellBack = true;
        ok = s.gradientDescent(st.warm ? centreLineOf(i, j) : s.best.u);
    }
    c.iterations = s.evaluations;
    c.modelStep = s.modelSteps > 0;
    const Trial& t = s.best;
    c.overlap = t.g;
    c.normal = -t.u;
    c.touching = !s.separated && t.g > 0.0;
    c.unresolved = !ok && !s.separated;
    c.point = 0.5 * (i.x + t.pi + j.x + t.pj);
    return c;
}

} // namespace

ShapeContact shapeContact(const ContactBody& i, const ContactBody& j, const Vec3& guess,
                          const ShapeContactSettings& settings) {
    ShapeContact c;
    shapeContacts(&i, &j, &guess, 1, &c, settings);
    return c;
}

void shapeContacts(const ContactBody* bi, const ContactBody* bj, const Vec3* guess, std::size_t n,
                   ShapeContact* out, const ShapeContactSettings& settings) {
    SupportLanes lanes;
    Start st[kShapeBatch];
    std::size_t lanePair[kShapeBatch];
    std::size_t used = 0;
    lanes.start = true; // the lanes make the start directions unit
    for (std::size_t k = 0; k < n; ++k) {
        const bool lane = laneable(bi[k]) && laneable(bj[k]);
        if (lane) {
            // the first evaluations of all such pairs together (with the start direction and
            // the test on bounds); their Start is completed from the lanes
            st[k].warm = guess[k].squaredNorm() > 0.0; // as startOf: a norm above zero
            for (int a = 0; a < 3; ++a)
                lanes.u[a][used] = guess[k][a], lanes.d[a][used] = bj[k].x[a] - bi[k].x[a];
            lanes.size[used] = bi[k].radius + bj[k].radius;
            setLaneBody(lanes, 0, used, bi[k]);
            setLaneBody(lanes, 1, used, bj[k]);
            lanePair[used++] = k;
            continue;
        }
        st[k] = startOf(bi[k], bj[k], guess[k]);
        if (st[k].outer < 0.0) {
            out[k] = apart(st[k]);
        } else {
            Search s(bi[k], bj[k], settings);
            out[k] = finish(s, bi[k], bj[k], st[k], s.eval(st[k].u));
        }
    }
    if (used == 0) return;
    lanes.tolerance = settings.tolerance;
    lanes.modelTolerance = settings.modelTolerance;
    evaluateSupportLanes(lanes, used);
    // Most pairs end at their first evaluation (apart, converged, or a step on the quadratic
    // model, all decided in the lanes); the others go on by themselves from their first
    // evaluations.
    Trial first[kShapeBatch];
    std::size_t goOn[kShapeBatch], nGoOn = 0;
    for (std::size_t l = 0; l < used; ++l) {
        const std::size_t k = lanePair[l];
        const double outcome = lanes.outcome[l];
        st[k].u = Vec3(lanes.u[0][l], lanes.u[1][l], lanes.u[2][l]);
        if (outcome == SupportLanes::kBoundApart) {
            st[k].outer = lanes.outer[l];
            out[k] = apart(st[k]);
            continue;
        }
        if (outcome == SupportLanes::kGoOn) {
            first[nGoOn] = Search::fromLane(lanes, l);
            goOn[nGoOn++] = l;
            continue;
        }
        ShapeContact& c = out[k];
        c.iterations = 1;
        c.fellBack = c.unresolved = false;
        const bool model = outcome == SupportLanes::kModelStep;
        c.modelStep = model;
        const double(&u)[3][SupportLanes::kLanes] = model ? lanes.uEnd : lanes.u;
        const double(&p)[2][3][SupportLanes::kLanes] = model ? lanes.pEnd : lanes.p;
        c.overlap = model ? lanes.gEnd[l] : lanes.g[l];
        c.normal = -Vec3(u[0][l], u[1][l], u[2][l]);
        c.touching = c.overlap > 0.0;
        c.point = 0.5 * (bi[k].x + Vec3(p[0][0][l], p[0][1][l], p[0][2][l]) + bj[k].x +
                         Vec3(p[1][0][l], p[1][1][l], p[1][2][l]));
    }
    for (std::size_t m = 0; m < nGoOn; ++m) {
        const std::size_t l = goOn[m], k = lanePair[l];
        Search s(bi[k], bj[k], settings);
        out[k] = finish(s, bi[k], bj[k], st[k], s.take(first[m]));
    }
}

} // namespace dem
