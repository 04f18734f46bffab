// 'rocking': an oscillating turn about a fixed axis (a rocking screen, a swinging chute, a
// tilting pan), starting at `start`:
//
//   a(t) = A sin(2 pi f s + phi),   s = max(t - start, 0)
//
// In the case file: amplitude A (degrees), frequency f (Hz), phase phi (degrees, default 0),
// origin and axis (default the wall's own), start (s, default 0).
#include "io/DictKeys.hpp"
#include "motions/MotionTable.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

class Rocking final : public MotionLaw {
  public:
    Rocking(double amplitude, double frequency, double phase, double start)
        : a_(amplitude), w_(2.0 * kPi * frequency), phi_(phase), start_(start) {}
    double angle(double t) const override {
        return a_ * std::sin(w_ * std::max(t - start_, 0.0) + phi_);
    }
    double angularSpeed(double t) const override {
        return t < start_ ? 0.0 : a_ * w_ * std::cos(w_ * (t - start_) + phi_);
    }
    bool rotates() const override { return a_ != 0.0; }

  private:
    double a_, w_, phi_, start_; ///< rad, rad/s, rad, s
};

} // namespace

Motion readRockingMotion(const MotionInput& in) {
    const Dict& d = in.dict;
    Motion m;
    m.origin = d.getVec3("origin", in.origin);
    m.axis = getDirection(d, "axis", in.axis).normalized();
    const double amplitude = d.getInRange("amplitude", 0.0, 90.0) * kPi / 180.0;
    const double frequency = d.getPositive("frequency");
    const double phase = d.getDouble("phase", 0.0) * kPi / 180.0;
    const double start = d.getNonNegative("start", 0.0);
    m.law = std::make_shared<Rocking>(amplitude, frequency, phase, start);
    return m;
}

} // namespace dem
