#pragma once
// Forces and torques are summed as 64-bit integers in units of 1/scale.
// Integer sums do not depend on the order of their terms, so a particle's
// total force is the same whichever thread evaluates which of its contacts:
// results are bit-identical for any thread count, and the threads' share of
// the work can follow their measured speed (see loadBalance.hpp) without
// changing the result. Antisymmetry is exact too (F_ji = -F_ij to the last
// unit), so momentum is conserved exactly by the contact forces.
//
// The unit is chosen every step from a strict bound on any contact force, so
// no particle's sum can overflow; it is about 1e-17 of that bound, close to
// the rounding of a double-precision sum of the largest forces.
#include "contactLaw.hpp"

#include <cmath>
#include <cstdint>

namespace dem {

struct FixedVec3 {
    std::int64_t x, y, z;
};

inline FixedVec3& operator+=(FixedVec3& a, FixedVec3 b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
inline FixedVec3& operator-=(FixedVec3& a, FixedVec3 b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }

// Powers of two, so scaling is exact and only the conversion rounds.
struct FixedPointScale {
    double force = 1.0;
    double torque = 1.0;
};

// Round to nearest, then an exact conversion: both vectorise (llrint does not).
inline std::int64_t toFixed(double v, double scale) { return static_cast<std::int64_t>(std::nearbyint(v * scale)); }

// unit * q in double precision; unit is 1/scale, possibly times other factors.
inline Vec3 fromFixed(FixedVec3 q, double unit)
{
    return {unit * static_cast<double>(q.x), unit * static_cast<double>(q.y), unit * static_cast<double>(q.z)};
}

// Strict bounds on |F| and |torque| of any contact whose relative velocity
// |v_i - v_j| (Lees-Edwards velocity jump included) is at most
// maxRelativeSpeed. With delta <= d and f(delta/d) <= 1, and F_t normal to n,
//   |F_n| <= k_n d + gamma_n m_eff maxRelativeSpeed,  |F_t| <= mu |F_n|,
//   |F| <= sqrt(1 + mu^2) |F_n|,  |torque| <= (d/2) mu |F_n|.
struct ContactBound {
    double force, torque;
};

inline ContactBound contactBound(const ContactParameters& p, double maxRelativeSpeed)
{
    const double fn = p.kn * p.diameter + p.gammaN * p.meff * maxRelativeSpeed;
    return {std::sqrt(1.0 + p.mu * p.mu) * fn, 0.5 * p.diameter * p.mu * fn};
}

// Units for the contacts of one step: maxContacts terms of the bound stay
// below 2^62 (no particle's sum can overflow). Zero when the bound is not
// finite (a system that has blown up).
inline FixedPointScale fixedPointScale(const ContactParameters& p, double maxRelativeSpeed,
                                       std::uint32_t maxContacts)
{
    const double terms = static_cast<double>(maxContacts > 0 ? maxContacts : 1);
    const auto unitFor = [&](double bound) {
        if (!std::isfinite(bound)) return 0.0;
        if (bound <= 0.0) return 1.0; // such terms are exactly zero
        int e;
        std::frexp(0x1p62 / (terms * bound), &e); // 2^(e-1) <= 2^62 / (terms bound) < 2^e
        return std::ldexp(1.0, e - 1);
    };
    const ContactBound b = contactBound(p, maxRelativeSpeed);
    return {unitFor(b.force), unitFor(b.torque)};
}

} // namespace dem
