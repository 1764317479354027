#pragma once
// Contact law of Chialvo, Sun & Sundaresan (2012), Eq. (1):
//   F_n = f(delta/d) [ k_n delta n - gamma_n m_eff v_n ]
//   F_t = f(delta/d) [ -k_t u_t - gamma_t m_eff v_t ],  |F_t| <= mu |F_n|
// with f = 1 (linear spring-dashpot, "hooke") or f = sqrt(delta/d) ("hertz").
// The normal force is not clipped at zero (as in the paper and LAMMPS'
// gran/hooke/history), so the restitution formula below is exact for LSD.
#include "vec3.hpp"

#include <string>

namespace dem {

enum class ContactModel { hooke, hertz };

ContactModel parseContactModel(const std::string& name); // throws on unknown
const char* contactModelName(ContactModel model);

struct ContactParameters {
    ContactModel model = ContactModel::hooke;
    double kn = 1.0;
    double kt = 2.0 / 7.0;
    double gammaN = 0.0; // 1/time; multiplies m_eff v_n
    double gammaT = 0.0;
    double mu = 0.5;
    double diameter = 1.0;
    double meff = 0.0;   // m/2 for identical spheres
};

// gamma_n such that e = exp(-gamma_n pi / sqrt(4 k_n/m_eff - gamma_n^2)).
double dampingFromRestitution(double restitution, double kn, double meff);

// Duration of a linear spring-dashpot binary collision.
double collisionTime(double kn, double gammaN, double meff);

// Everything a pair needs from the contact for forces and measurements.
struct ContactForce {
    Vec3 force;      // on particle i (particle j gets -force)
    Vec3 torque;     // on i and, identically, on j (equal spheres)
    double overlap;  // delta
};

// Evaluates one contact. r = r_i - r_j with |r| = dist < d, n = r/dist,
// dv = v_i - v_j (Lees-Edwards corrected), spinSum = omega_i + omega_j.
// `history` is the tangential spring u_t of this pair; it is rotated into the
// current tangent plane (magnitude kept: the spring turns with the contact),
// advanced with the tangential slip and truncated on Coulomb sliding.
inline ContactForce contactForce(const ContactParameters& p, Vec3 r, double dist,
                                 Vec3 dv, Vec3 spinSum, Vec3& history, double dt)
{
    const double invDist = 1.0 / dist;
    const Vec3 n = invDist * r;
    const double overlap = p.diameter - dist;
    const double f = (p.model == ContactModel::hertz) ? std::sqrt(overlap / p.diameter) : 1.0;

    const double vn = dot(dv, n);
    // Slip velocity at the contact point: contact is at -d/2 n from i and
    // +d/2 n from j, hence the spin contribution -(d/2)(w_i + w_j) x n.
    const Vec3 vt = dv - vn * n - (0.5 * p.diameter) * cross(spinSum, n);

    // Keep the stored spring in the tangent plane of the (rotated) contact.
    Vec3 u = history;
    const double uOld2 = norm2(u);
    if (uOld2 > 0.0) {
        u -= dot(u, n) * n;
        const double uNew2 = norm2(u);
        if (uNew2 > 0.0) u = std::sqrt(uOld2 / uNew2) * u;
    }
    u += dt * vt;

    const double fnMag = f * (p.kn * overlap - p.gammaN * p.meff * vn);
    const Vec3 dampT = (p.gammaT * p.meff) * vt;
    Vec3 ft = -f * ((p.kt * u) + dampT);

    const double ftMax = p.mu * std::fabs(fnMag);
    const double ft2 = norm2(ft);
    if (ft2 > ftMax * ftMax) {
        if (ft2 > 0.0) {
            // Sliding: cap the force and shorten the spring to match it.
            ft = (ftMax / std::sqrt(ft2)) * ft;
            u = (-1.0 / p.kt) * ((1.0 / f) * ft + dampT);
        } else {
            ft = Vec3{0, 0, 0};
            u = Vec3{0, 0, 0};
        }
    }
    history = u;

    ContactForce c;
    c.force = fnMag * n + ft;
    c.torque = (-0.5 * p.diameter) * cross(n, ft);
    c.overlap = overlap;
    return c;
}

} // namespace dem
