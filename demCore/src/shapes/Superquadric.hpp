// Superquadric shapes (Cleary 2009, Eq. 3) and their exact mass properties.
//
// In its body frame a superquadric is the set F(x) <= 1 with
//
//   F(x, y, z) = (|x/a|^n2 + |y/b|^n2)^(n1/n2) + |z/c|^n1,
//
// the two-exponent superellipsoid (Barr 1981). n1 = n2 = m gives Cleary's form
// |x/a|^m + |y/b|^m + |z/c|^m = 1; m = 2 is an ellipsoid, large m a box with rounded edges, and
// n1 >> n2 = 2 a cylinder with rounded rims. Exponents below 2 (concave-edged, star-like shapes)
// are refused: contact detection needs a convex body. In the notation of Jaklic, Leonardis and
// Solina (2000), eps1 = 2/n1 and eps2 = 2/n2.
#pragma once

#include "core/Types.hpp"

#include <string>

namespace dem {

struct Superquadric {
    Vec3 halfAxes = Vec3::Ones(); ///< a, b, c along the body x, y, z axes, m
    double n1 = 2.0;              ///< exponent between z and the xy plane (>= 2)
    double n2 = 2.0;              ///< exponent between x and y (>= 2)

    /// Cleary's one-exponent form.
    static Superquadric uniform(double a, double b, double c, double m) {
        return {Vec3(a, b, c), m, m};
    }

    /// Empty if usable, else what is wrong (for the case reader's message).
    std::string problem() const;

    /// F(x) in the body frame: < 1 inside, 1 on the surface, > 1 outside.
    double insideFunction(const Vec3& body) const;

    /// The surface point at latitude eta in [-pi/2, pi/2] and longitude omega in (-pi, pi].
    Vec3 surfacePoint(double eta, double omega) const;

    /// The support point: the surface point farthest along direction d (body frame, any
    /// length), where the outward normal is parallel to d. Closed form for both exponents.
    Vec3 support(const Vec3& d) const;
};

/// What a shape weighs and how it turns, per unit density, in its body frame.
struct ShapeProperties {
    double volume = 0.0;             ///< m^3
    Vec3 principalInertia;           ///< about the body axes, per unit density (m^5)
    double boundingRadius = 0.0;     ///< of the smallest centred sphere that holds it, m
    double equivalentDiameter = 0.0; ///< of the sphere of the same volume, m
    /// Largest (x cross n) . J^-1 (x cross n) over surface points x with normal n, J the
    /// principal inertia per unit density (m^-3). A blow along n at x meets the effective mass
    /// 1 / (1/m + |x cross n|^2_{I^-1}); the lightest over the surface is m / (1 + V c).
    double turningCompliance = 0.0;
};

/// Exact volume and principal moments from the beta-function formulas (Jaklic et al. 2000,
/// section 2.5); bounding radius by maximising |x| over the surface.
ShapeProperties shapeProperties(const Superquadric& s);

/// The properties of the same shape scaled by `factor` in every direction (no new search).
ShapeProperties scaledProperties(const ShapeProperties& p, double factor);

/// Exact volume alone (cheap: shapeProperties also searches the bounding radius).
double superquadricVolume(const Superquadric& s);

/// The shape of exponents n1, n2 and aspect ratios b/a, c/a scaled to the volume of a sphere
/// of diameter d (how particle creation sizes shapes from a size distribution).
Superquadric superquadricOfEquivalentDiameter(double d, double bOverA, double cOverA, double n1,
                                              double n2);

/// Euler's beta function B(x, y) = Gamma(x) Gamma(y) / Gamma(x + y), x, y > 0.
double betaFunction(double x, double y);

} // namespace dem
