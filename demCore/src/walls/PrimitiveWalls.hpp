// The analytic walls: an infinite plane, the inside of a box, the inside of a drum (cylinder).
// Each is its own exact geometry (no triangles); planes and boxes are made of flat faces alone,
// so the driver finds their touches of superquadrics a batch at a time (FlatTouchBatch.hpp).
#pragma once

#include "walls/Wall.hpp"

#include <string>

namespace dem {

/// An infinite plane; particles live on the side the normal points to.
class PlaneWall final : public Wall {
  public:
    PlaneWall(std::string name, int material, Motion m, Vec3 point, Vec3 normal);
    std::string kind() const override { return "plane"; }
    bool shapeMoves() const override;
    int touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                  double margin) const override;
    int flatFacesOf(const ParticleStore& p, std::size_t i, FlatFace* out,
                    double margin) const override;

  private:
    void moved(double t) override;
    Vec3 p0_, n0_; ///< reference geometry
    Vec3 p_, n_;   ///< at the current time
};

/// The inside of an axis-aligned box: six planes, elements 0..5 = -x, +x, -y, +y, -z, +z.
class BoxWall final : public Wall {
  public:
    BoxWall(std::string name, int material, Vec3 lo, Vec3 hi);
    std::string kind() const override { return "box"; }
    int touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                  double margin) const override;
    int flatFacesOf(const ParticleStore& p, std::size_t i, FlatFace* out,
                    double margin) const override;

  private:
    Vec3 lo_, hi_;
};

/// The inside of a cylinder (a drum shell, element 0), optionally closed by flat end caps
/// (elements 1 and 2) at axial positions [0, length] from `base`. Rotation about its own axis
/// leaves the shape in place but moves its surface.
class CylinderWall final : public Wall {
  public:
    CylinderWall(std::string name, int material, Motion m, Vec3 base, Vec3 axis, double radius,
                 double length, bool capped);
    std::string kind() const override { return "cylinder"; }
    int touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                  double margin) const override;
    double radius() const { return radius_; }

  private:
    Vec3 base_, axis_;
    double radius_, length_;
    bool capped_;
};

} // namespace dem
