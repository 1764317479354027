#pragma once
// Contact law of Chialvo, Sun & Sundaresan (2012), Eq. (1):
//   F_n = f(delta/d) [ k_n delta n - gamma_n m_eff v_n ]
//   F_t = f(delta/d) [ -k_t u_t - gamma_t m_eff v_t ],  |F_t| <= mu |F_n|
// with f = 1 (linear spring-dashpot, "hooke") or f = sqrt(delta/d) ("hertz").
// The normal force is not clipped at zero (as in the paper and LAMMPS'
// gran/hooke/history), so the restitution formula below is exact for LSD.
#include "vec3.hpp"

#include <algorithm>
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
// `history` is the tangential spring u_t of this pair; it is projected onto the
// current tangent plane, advanced with the tangential slip and truncated on
// Coulomb sliding. The law is a template parameter so the linear model pays
// nothing for f = sqrt(delta/d).
template <ContactModel model>
inline ContactForce contactForceOf(const ContactParameters& p, Vec3 r, double dist, Vec3 dv,
                                   Vec3 spinSum, Vec3& history, double dt)
{
    const double invDist = 1.0 / dist;
    const Vec3 n = invDist * r;
    const double overlap = p.diameter - dist;
    const double f = (model == ContactModel::hertz) ? std::sqrt(overlap / p.diameter) : 1.0;

    const double vn = dot(dv, n);
    // Slip velocity at the contact point: contact is at -d/2 n from i and
    // +d/2 n from j, hence the spin contribution -(d/2)(w_i + w_j) x n.
    const Vec3 vt = dv - vn * n - (0.5 * p.diameter) * cross(spinSum, n);

    // Keep the stored spring in the tangent plane of the (rotated) contact by
    // projection, as LAMMPS' gran/*/history does. The length lost is second
    // order in the rotation per step (negligible at dt = t_c/50) and skipping
    // a rescale saves a sqrt and a division per contact.
    Vec3 u = history;
    u -= dot(u, n) * n;
    u += dt * vt;

    const double fnMag = f * (p.kn * overlap - p.gammaN * p.meff * vn);
    Vec3 dampT{0, 0, 0};
    if (p.gammaT != 0.0) dampT = (p.gammaT * p.meff) * vt; // branch is the same for all pairs
    const Vec3 ft = -f * ((p.kt * u) + dampT);

    // Coulomb: scale the force down to mu |F_n| and shorten the spring to
    // match, u' = s u + (s - 1) dampT / k_t (s = 1 leaves u bit-identical).
    // Branch-free because sliding and sticking contacts are interleaved at
    // random; the tiny constant only guards 0/0 when both forces vanish.
    const double ftMax = p.mu * std::fabs(fnMag);
    const double scale = std::min(1.0, ftMax / std::sqrt(norm2(ft) + 1e-300));
    history = scale * u + ((scale - 1.0) / p.kt) * dampT;

    ContactForce c;
    const Vec3 fts = scale * ft;
    c.force = fnMag * n + fts;
    c.torque = (-0.5 * p.diameter) * cross(n, fts);
    c.overlap = overlap;
    return c;
}

// Runtime dispatch on the law (tests and one-off use; loops use contactForceOf).
inline ContactForce contactForce(const ContactParameters& p, Vec3 r, double dist, Vec3 dv,
                                 Vec3 spinSum, Vec3& history, double dt)
{
    return p.model == ContactModel::hertz
               ? contactForceOf<ContactModel::hertz>(p, r, dist, dv, spinSum, history, dt)
               : contactForceOf<ContactModel::hooke>(p, r, dist, dv, spinSum, history, dt);
}

} // namespace dem
