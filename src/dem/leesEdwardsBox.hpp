#pragma once
// Periodic box with Lees-Edwards images for simple shear: flow along x,
// gradient along z. The periodic image above the box (z + Lz) is displaced by
// `offset` along x and moves with +shearRate*Lz along x. Positions are wrapped
// into [0, L) at every neighbour rebuild and move freely in between (by less
// than the skin), so no wrapping sits in the time step. Velocities are
// lab-frame: the streaming profile is u_x(z) = shearRate * z (bottom face at
// rest, as LAMMPS' fix deform with compute temp/deform).
#include "vec3.hpp"

namespace dem {

struct LeesEdwardsBox {
    Vec3 length{1, 1, 1};
    double shearRate = 0.0; // d u_x / d z
    // x shift of the upper image. It grows continuously between neighbour
    // rebuilds (pairs keep a fixed image code meanwhile) and is wrapped into
    // [0, Lx) together with the particles at each rebuild.
    double offset = 0.0;

    double volume() const { return length.x * length.y * length.z; }
    double faceVelocity() const { return shearRate * length.z; }

    // Advances the image offset by one time step (no wrapping, see above).
    void advance(double dt) { offset += faceVelocity() * dt; }
    // Brings the offset back into [0, Lx).
    void wrapOffset();
};

// Image of a pair as fixed between rebuilds: r_ij = r_i - r_j - shift with
// shift = (ix Lx + iz offset, iy Ly, iz Lz), and the image moves with
// iz * faceVelocity along x. ix is in [-2, 2] (the offset adds up to one box
// length), iy and iz in [-1, 1]; code = (ix+2) + 5 (iy+1) + 15 (iz+1).
constexpr int imageCodes = 45;

struct ImageTable {
    Vec3 shift[imageCodes];
    double velocityShift[imageCodes];
};

inline int imageCode(int ix, int iy, int iz) { return (ix + 2) + 5 * (iy + 1) + 15 * (iz + 1); }

inline ImageTable imageTable(const LeesEdwardsBox& box)
{
    ImageTable t;
    for (int c = 0; c < imageCodes; ++c) {
        const int ix = c % 5 - 2, iy = (c / 5) % 3 - 1, iz = c / 15 - 1;
        t.shift[c] = {ix * box.length.x + iz * box.offset, iy * box.length.y, iz * box.length.z};
        t.velocityShift[c] = iz * box.faceVelocity();
    }
    return t;
}

// Streaming (mean) velocity at height z.
inline Vec3 streamingVelocity(const LeesEdwardsBox& box, double z)
{
    return {box.shearRate * z, 0.0, 0.0};
}

// Nearest image of a coordinate difference d in (-2L, 2L). Compares instead
// of floor(): on baseline x86-64 floor() is a library call, and this runs for
// every listed pair every step.
inline double wrapPeriodic(double d, double length)
{
    const double half = 0.5 * length;
    if (d > half) d -= length;
    if (d > half) d -= length;
    if (d < -half) d += length;
    if (d < -half) d += length;
    return d;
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
    // A step moves a particle by much less than a box length, and the offset
    // is in [0, Lx): one correction each way suffices.
    if (r.x >= box.length.x) r.x -= box.length.x;
    else if (r.x < 0.0) r.x += box.length.x;
    if (r.x >= box.length.x) r.x -= box.length.x; // after an offset shift
    else if (r.x < 0.0) r.x += box.length.x;
    if (r.y >= box.length.y) r.y -= box.length.y;
    else if (r.y < 0.0) r.y += box.length.y;
    // -1e-17 + L rounds to L: keep the half-open interval.
    if (r.x >= box.length.x) r.x = 0.0;
    if (r.y >= box.length.y) r.y = 0.0;
}

} // namespace dem
