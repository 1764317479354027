#pragma once
// Periodic box with Lees-Edwards images for simple shear: flow along x,
// gradient along z. The periodic image above the box (z + Lz) is displaced by
// `offset` along x and moves with +shearRate*Lz along x. Positions are kept
// wrapped in [0, L); velocities are lab-frame, so the streaming profile is
// u_x(z) = shearRate * z (bottom face at rest, as LAMMPS' fix deform with
// compute temp/deform).
#include "vec3.hpp"

namespace dem {

struct LeesEdwardsBox {
    Vec3 length{1, 1, 1};
    double shearRate = 0.0; // d u_x / d z
    double offset = 0.0;    // x shift of the upper image, kept in [0, Lx)

    double volume() const { return length.x * length.y * length.z; }
    double faceVelocity() const { return shearRate * length.z; }

    // Advances the image offset by one time step and wraps it into [0, Lx).
    void advance(double dt);
};

// Streaming (mean) velocity at height z.
inline Vec3 streamingVelocity(const LeesEdwardsBox& box, double z)
{
    return {box.shearRate * z, 0.0, 0.0};
}

inline double wrapPeriodic(double d, double length)
{
    return d - length * std::floor(d / length + 0.5);
}

// Minimum-image separation r_i - r_j for wrapped positions. zImage is the
// image of j that was used (+1: the image above, -1: below, 0: same box), so
// that callers can correct the relative velocity with the same image.
inline Vec3 separation(const LeesEdwardsBox& box, Vec3 ri, Vec3 rj, int& zImage)
{
    Vec3 d = ri - rj;
    zImage = 0;
    if (d.z > 0.5 * box.length.z) {
        zImage = 1;
    } else if (d.z < -0.5 * box.length.z) {
        zImage = -1;
    }
    d.z -= zImage * box.length.z;
    d.x = wrapPeriodic(d.x - zImage * box.offset, box.length.x);
    d.y = wrapPeriodic(d.y, box.length.y);
    return d;
}

// Relative velocity v_i - v_j seen through the image zImage of j.
inline Vec3 relativeVelocity(const LeesEdwardsBox& box, Vec3 vi, Vec3 vj, int zImage)
{
    Vec3 dv = vi - vj;
    dv.x -= zImage * box.faceVelocity();
    return dv;
}

// Brings a particle back into the primary box; crossing a z face shifts x by
// the image offset and the velocity by the face velocity (Lees-Edwards).
inline void wrapIntoBox(const LeesEdwardsBox& box, Vec3& r, Vec3& v)
{
    if (r.z >= box.length.z) {
        r.z -= box.length.z;
        r.x -= box.offset;
        v.x -= box.faceVelocity();
    } else if (r.z < 0.0) {
        r.z += box.length.z;
        r.x += box.offset;
        v.x += box.faceVelocity();
    }
    r.x -= box.length.x * std::floor(r.x / box.length.x);
    r.y -= box.length.y * std::floor(r.y / box.length.y);
    // floor() can return exactly L for tiny negative inputs; keep [0, L).
    if (r.x >= box.length.x) r.x -= box.length.x;
    if (r.y >= box.length.y) r.y -= box.length.y;
}

} // namespace dem
