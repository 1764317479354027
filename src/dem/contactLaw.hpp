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

// The law is evaluated in three stages so that the pair loop can run each
// stage over a batch of contacts: short independent iterations keep the
// divider and square-root units busy instead of waiting on one long chain
// per contact. contactForce() composes them for a single contact.

// Stage 1: normal n = r/|r| and overlap delta, from r = r_i - r_j, r2 = |r|^2 < d^2.
struct ContactGeometry {
    Vec3 n;
    double overlap;
};

inline ContactGeometry contactGeometry(const ContactParameters& p, Vec3 r, double r2)
{
    const double dist = std::sqrt(r2);
    return {(1.0 / dist) * r, p.diameter - dist};
}

// Stage 2: normal force and trial (elastic) tangential force. dv = v_i - v_j
// (Lees-Edwards corrected), spinSum = omega_i + omega_j. The spring u (the
// pair's history) is projected onto the current tangent plane, as LAMMPS'
// gran/*/history does (the length lost is second order in the rotation per
// step), and advanced with the slip over dt.
struct TrialForce {
    double fn;   // normal force along n (not clipped at zero, as in the paper)
    Vec3 ft;     // tangential force before the Coulomb limit
    Vec3 dampT;  // gamma_t m_eff v_t (zero for gamma_t = 0)
};

template <ContactModel model>
inline TrialForce trialForce(const ContactParameters& p, const ContactGeometry& g, Vec3 dv,
                             Vec3 spinSum, Vec3& u, double dt)
{
    const Vec3 n = g.n;
    const double f = (model == ContactModel::hertz) ? std::sqrt(g.overlap / p.diameter) : 1.0;
    const double vn = dot(dv, n);
    // Slip velocity at the contact point: contact is at -d/2 n from i and
    // +d/2 n from j, hence the spin contribution -(d/2)(w_i + w_j) x n.
    const Vec3 vt = dv - vn * n - (0.5 * p.diameter) * cross(spinSum, n);
    u -= dot(u, n) * n;
    u += dt * vt;
    TrialForce t;
    t.fn = f * (p.kn * g.overlap - p.gammaN * p.meff * vn);
    t.dampT = Vec3{0, 0, 0};
    if (p.gammaT != 0.0) t.dampT = (p.gammaT * p.meff) * vt; // same branch for all pairs
    t.ft = -f * ((p.kt * u) + t.dampT);
    return t;
}

// Stage 3: Coulomb limit |F_t| <= mu |F_n|. A sliding contact has its force
// scaled to mu |F_n| and its spring shortened to match,
// u' = s u + (s - 1) dampT / k_t (s = 1 leaves u bit-identical). Branch-free:
// sliding and sticking contacts are interleaved at random; the tiny constant
// only guards 0/0 when both forces vanish.
inline ContactForce coulombLimit(const ContactParameters& p, const ContactGeometry& g,
                                 const TrialForce& t, Vec3& u)
{
    const double ftMax = p.mu * std::fabs(t.fn);
    const double scale = std::min(1.0, ftMax / std::sqrt(norm2(t.ft) + 1e-300));
    u = scale * u + ((scale - 1.0) / p.kt) * t.dampT;
    const Vec3 ft = scale * t.ft;
    ContactForce c;
    c.force = t.fn * g.n + ft;
    c.torque = (-0.5 * p.diameter) * cross(g.n, ft);
    c.overlap = g.overlap;
    return c;
}

// One contact, all stages. r = r_i - r_j with |r| < d; `history` is the pair's
// tangential spring u_t.
template <ContactModel model>
inline ContactForce contactForceOf(const ContactParameters& p, Vec3 r, Vec3 dv, Vec3 spinSum,
                                   Vec3& history, double dt)
{
    const ContactGeometry g = contactGeometry(p, r, norm2(r));
    const TrialForce t = trialForce<model>(p, g, dv, spinSum, history, dt);
    return coulombLimit(p, g, t, history);
}

inline ContactForce contactForce(const ContactParameters& p, Vec3 r, Vec3 dv, Vec3 spinSum,
                                 Vec3& history, double dt)
{
    return p.model == ContactModel::hertz
               ? contactForceOf<ContactModel::hertz>(p, r, dv, spinSum, history, dt)
               : contactForceOf<ContactModel::hooke>(p, r, dv, spinSum, history, dt);
}

} // namespace dem
