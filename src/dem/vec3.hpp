#pragma once
// Minimal 3-vector used for every per-particle and per-contact quantity.
// A plain aggregate (no constructors) keeps arrays of it trivially copyable
// and lets the compiler keep components in registers in the contact loop.
#include <cmath>

namespace dem {

struct Vec3 {
    double x, y, z;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3& operator+=(Vec3& a, Vec3 b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
inline Vec3& operator-=(Vec3& a, Vec3 b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm2(Vec3 a) { return dot(a, a); }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(Vec3 a, Vec3 b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Row-major 3x3 tensor; used for stress accumulators (r_ij F_ij is not
// symmetric with friction, so all nine components are kept).
struct Tensor3 {
    double c[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double operator()(int i, int j) const { return c[3 * i + j]; }
    void addOuter(Vec3 a, Vec3 b, double w = 1.0)
    {
        const double av[3] = {a.x, a.y, a.z};
        const double bv[3] = {b.x, b.y, b.z};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) c[3 * i + j] += w * av[i] * bv[j];
    }
    Tensor3& operator+=(const Tensor3& o)
    {
        for (int k = 0; k < 9; ++k) c[k] += o.c[k];
        return *this;
    }
    double trace() const { return c[0] + c[4] + c[8]; }
};

} // namespace dem
