// SPDX-License-Identifier: MIT
// Section 11's "hard project": a0 = i and a(n) = sqrt(a(n-1)) is the rotation by 180°/2^n about x, so
// the rotation by any angle is the product of the a(n) picked by the binary digits of angle/180°.
// Compares that product with from_axis_angle over many angles, in float and double, for x, y and z.
// Exits non-zero if either construction is further than its stated bound from the exact rotation.
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace hamilton;

namespace {

constexpr int roots = 64;  // a(0) .. a(63): beyond 2^-63 a digit changes nothing even in long double
constexpr long double pi_l = pi<long double>;

/// The table a(n) = sqrt(a(n-1)), a(0) = the unit quaternion along coordinate axis `axis`.
template <class T>
struct root_table {
    quat<T> a[roots];
    explicit root_table(int axis) {
        a[0] = quat<T>{T(axis == 0), T(axis == 1), T(axis == 2), T(0)};
        for (int n = 1; n < roots; ++n) a[n] = sqrt(a[n - 1]);
    }
    /// The rotation by angle_rad in [0, 2π): the product of a(n) over the binary digits of angle/π.
    quat<T> rotation(T angle_rad) const {
        long double t = static_cast<long double>(angle_rad) / pi_l;  // b0.b1b2b3... in binary
        quat<T> q{};
        for (int n = 0; n < roots && t > 0; ++n, t *= 2) {
            if (t >= 1) {
                q = q * a[n];
                t -= 1;
            }
        }
        return q;
    }
};

/// max |component error| / ε(T) of q against the exact rotation by angle about axis.
template <class T>
double error_eps(const quat<T>& q, int axis, T angle_rad) {
    const long double h = static_cast<long double>(angle_rad) / 2, s = std::sin(h);
    const long double want[4] = {axis == 0 ? s : 0, axis == 1 ? s : 0, axis == 2 ? s : 0, std::cos(h)};
    const long double got[4] = {q.x, q.y, q.z, q.w};
    long double e = 0;
    for (int n = 0; n < 4; ++n) e = std::fmax(e, std::fabs(got[n] - want[n]));
    return static_cast<double>(e / static_cast<long double>(std::numeric_limits<T>::epsilon()));
}

struct worst {
    double roots = 0, axis_angle = 0;
};

/// The largest errors of both constructions over `count` angles evenly spread over [0, 2π).
template <class T>
worst measure(int axis, int count) {
    const root_table<T> table(axis);
    const vec3<T> unit_axis{T(axis == 0), T(axis == 1), T(axis == 2)};
    worst w;
    for (int n = 0; n < count; ++n) {
        const T angle = static_cast<T>(2 * pi_l * (n + 0.5L) / count);
        w.roots = std::fmax(w.roots, error_eps(table.rotation(angle), axis, angle));
        w.axis_angle = std::fmax(w.axis_angle, error_eps(from_axis_angle(unit_axis, angle), axis, angle));
    }
    return w;
}

}  // namespace

int main() {
    int failures = 0;
    const root_table<double> x(0);
    std::printf("Section 11: a0 = i, a(n) = sqrt(a(n-1)) is the rotation by 180/2^n degrees about x.\n");
    for (int n = 1; n <= 4; ++n)
        std::printf("  a%d = %-42s (%g degrees)\n", n, to_string(x.a[n]).c_str(), 180.0 / (1 << n));
    std::printf("  (the document gives the roots of i as +-(sqrt2 + sqrt2 i); from a^2 = 1/2 they are\n"
                "  +-(sqrt2/2 + sqrt2/2 i), and a1 is the one with positive real part)\n\n");

    // One angle worked by hand: 100° = 180° * 0.100011100011...b, so a1 a5 a6 a7 a11 a12 a13 ...
    const double angle = radians(100.0);
    std::printf("100 degrees: 100/180 = 0.");
    long double t = 100.0L / 180 * 2;
    for (int n = 1; n <= 16; ++n, t *= 2) {
        std::printf("%d", t >= 1 ? 1 : 0);
        if (t >= 1) t -= 1;
    }
    std::printf("... in binary, so the product a1 a5 a6 a7 a11 a12 a13 ...\n");
    const quatd built = x.rotation(angle), direct = from_axis_angle(vec3d{1, 0, 0}, angle);
    std::printf("  product of roots:            %s\n  from_axis_angle(x, 100 deg): %s\n\n", to_string(built).c_str(),
                to_string(direct).c_str());

    // Bounds, in ε of the type: from_axis_angle is a sine and a cosine (a couple of roundings); the
    // product adds up the rounding of every root (each is correctly rounded, but w = 1 - tiny rounds
    // the same way for all of them) and of every product, one factor per 1-digit of angle/180°. The
    // digits themselves are taken exactly, in long double.
    const double bound_roots = 64, bound_axis_angle = 4;
    const int count = 10000;
    std::printf("Largest error over %d angles in [0, 360) degrees, in units of epsilon of the type:\n", count);
    std::printf("  axis  type    product of roots   from_axis_angle\n");
    const char* names = "xyz";
    for (int axis = 0; axis < 3; ++axis) {
        const worst f = measure<float>(axis, count), d = measure<double>(axis, count);
        std::printf("  %c     float   %8.2f           %8.2f\n", names[axis], f.roots, f.axis_angle);
        std::printf("  %c     double  %8.2f           %8.2f\n", names[axis], d.roots, d.axis_angle);
        for (const worst& w : {f, d})
            if (!(w.roots <= bound_roots && w.axis_angle <= bound_axis_angle)) ++failures;
    }
    std::printf("Bounds: %g eps for the product, %g eps for from_axis_angle.\n", bound_roots, bound_axis_angle);
    if (!(error_eps(built, 0, angle) <= bound_roots && error_eps(direct, 0, angle) <= bound_axis_angle)) ++failures;
    std::printf("%s\n", failures == 0 ? "Both constructions give the same rotations, within the bounds."
                                      : "SOME ERRORS EXCEED THEIR BOUND.");
    return failures;
}
