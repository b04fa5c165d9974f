// SPDX-License-Identifier: MIT
// Every worked example of the source document "Quaternions and Rotations", in its order, computed
// with hamilton and checked. Where the document is wrong, the correct value is printed beside the
// document's claim with the reason. Exits non-zero if any printed value is wrong.
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

using namespace hamilton;
using namespace hamilton::literals;

namespace {

int failures = 0;

/// Records a failed check; the program's exit code is the number of failures.
void check(bool ok, const char* what) {
    if (!ok) std::printf("  WRONG: %s\n", what);
    failures += ok ? 0 : 1;
}

/// Component-wise agreement within `ulps` epsilons of the larger magnitude.
bool near(const quatd& a, const quatd& b, double ulps = 8) {
    const double tol = ulps * std::numeric_limits<double>::epsilon() * std::fmax(1.0, length(b));
    return std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol && std::fabs(a.z - b.z) <= tol &&
           std::fabs(a.w - b.w) <= tol;
}
bool near(const vec3d& a, const vec3d& b, double ulps = 8) { return near(quatd{a, 0}, quatd{b, 0}, ulps); }

/// Rounds to 6 significant digits of the largest of a, b, c (so a rounding residue of 1e-16 next to 1
/// becomes 0, and -0 becomes 0).
double round6(double v, double a, double b = 0, double c = 0) {
    const double big = std::fmax(std::fmax(std::fabs(a), std::fabs(b)), std::fabs(c));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::fabs(v) <= 1e-9 * big ? 0.0 : std::strtod(buf, nullptr) + 0.0;
}
/// q in the document's notation (hamilton::to_string), to 6 significant digits.
std::string str(const quatd& q) {
    const double m = std::fmax(std::fabs(q.w), std::fmax(std::fabs(q.x), std::fmax(std::fabs(q.y), std::fabs(q.z))));
    return to_string(quatd{round6(q.x, m), round6(q.y, m), round6(q.z, m), round6(q.w, m)});
}
/// (x, y, z) to 6 significant digits.
std::string str(const vec3d& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", round6(v.x, v.x, v.y, v.z), round6(v.y, v.x, v.y, v.z),
                  round6(v.z, v.x, v.y, v.z));
    return buf;
}

constexpr double deg = radians(1.0);

}  // namespace

int main() {
    std::printf("The worked examples of \"Quaternions and Rotations\", in order. a + bi + cj + dk;\n"
                "hamilton stores it as quatd{x, y, z, w} = {b, c, d, a}.\n\n");

    // Section 7: the formulas.
    const quatd p = 1 + 2.5_i - 5.71_j, pp = 0.5 - 2_i + 3_k;
    const double a = p.w, b = p.x, c = p.y, d = p.z, a2 = pp.w, b2 = pp.x, c2 = pp.y, d2 = pp.z;
    const quatd formula{a * b2 + b * a2 + c * d2 - d * c2, a * c2 + c * a2 - b * d2 + d * b2,
                        a * d2 + d * a2 + b * c2 - c * b2, a * a2 - b * b2 - c * c2 - d * d2};
    const auto parsed = from_string("1 + 2.5i - 5.71j");
    std::printf("7   from_string(\"1 + 2.5i - 5.71j\") = %s, stored as {x, y, z, w} = {%g, %g, %g, %g}\n"
                "    (%s)(%s) = %s (section formula = operator*)\n",
                str(parsed.value.value_or(quatd{})).c_str(), p.x, p.y, p.z, p.w, str(p).c_str(), str(pp).c_str(),
                str(p * pp).c_str());
    check(parsed.value == p && near(p * pp, formula, 1) && p + pp == quatd{b + b2, c + c2, d + d2, a + a2},
          "section 7 formulas");

    // Section 8: the six unit products, the axiom, a product, conjugate, inverse, division.
    const quatd i = 1_i, j = 1_j, k = 1_k;
    std::printf("8   ij = %s, ji = %s, jk = %s, kj = %s, ki = %s, ik = %s\n", str(i * j).c_str(),
                str(j * i).c_str(), str(j * k).c_str(), str(k * j).c_str(), str(k * i).c_str(),
                str(i * k).c_str());
    check(i * j == k && j * i == -k && j * k == i && k * j == -i && k * i == j && i * k == -j, "ij = k, ...");
    std::printf("    the axiom: i^2 = %s, j^2 = %s, k^2 = %s, ijk = %s\n", str(i * i).c_str(),
                str(j * j).c_str(), str(k * k).c_str(), str(i * j * k).c_str());
    const quatd minus_one = quatd::real(-1);
    check(i * i == minus_one && j * j == minus_one && k * k == minus_one && i * j * k == minus_one, "axiom");
    const quatd q = 1 - 1_i + 2_j, r = 1_j - 1_k;
    std::printf("    (%s)(%s) = %s   (document: -2 - 2i - 2k)\n", str(q).c_str(), str(r).c_str(),
                str(q * r).c_str());
    check(q * r == -2 - 2_i - 2_k, "(1 - i + 2j)(j - k)");
    std::printf("    q = %s: conjugate %s, q q-bar = %s,\n    q^-1 = %s = (1 + i - 2j)/6\n", str(q).c_str(),
                str(conjugate(q)).c_str(), str(q * conjugate(q)).c_str(), str(inverse(q)).c_str());
    check(q * conjugate(q) == quatd::real(6) && near(inverse(q), (1 + 1_i - 2_j) / 6.0) &&
              near(q * inverse(q), quatd{}),
          "conjugate and inverse");
    std::printf("    right division q/r = q r^-1 = %s; left division r^-1 q = %s\n", str(q / r).c_str(),
                str(left_divide(r, q)).c_str());
    check(near(q / r * r, q) && near(r * left_divide(r, q), q), "division");

    // Section 10: 180 degree rotations and the order of a product.
    const vec3d v{1, 2, 3};
    std::printf("10  rotating %s: by i -> %s, j -> %s, k -> %s, -i -> %s\n", str(v).c_str(),
                str(rotate(i, v)).c_str(), str(rotate(j, v)).c_str(), str(rotate(k, v)).c_str(),
                str(rotate(-i, v)).c_str());
    check(rotate(i, v) == vec3d{1, -2, -3} && rotate(j, v) == vec3d{-1, 2, -3} &&
              rotate(k, v) == vec3d{-1, -2, 3} && rotate(-i, v) == rotate(i, v),
          "180 degree rotations");
    std::printf("    i then j is the product j i = %s, the same rotation as k (q and -q are one rotation)\n",
                str(j * i).c_str());
    check(rotate(j * i, v) == rotate(k, v), "i then j = k");
    const quatd qx = from_axis_angle(vec3d{1, 0, 0}, 90 * deg), qy = from_axis_angle(vec3d{0, 1, 0}, 90 * deg);
    const vec3d z{0, 0, 1};
    std::printf("    document: \"q q' represents first applying q, then q'\". Wrong for p -> q p q^-1:\n"
                "    q = 90 deg about x, q' = 90 deg about y, p = %s: (q q') p = %s;\n"
                "    q' first, then q gives %s; q first, then q' gives %s. So q q' applies q' FIRST.\n",
                str(z).c_str(), str(rotate(qx * qy, z)).c_str(), str(rotate(qx, rotate(qy, z))).c_str(),
                str(rotate(qy, rotate(qx, z))).c_str());
    check(near(rotate(qx * qy, z), vec3d{1, 0, 0}) && near(rotate(qy, rotate(qx, z)), vec3d{0, -1, 0}),
          "composition order");

    // Section 11: the square roots of i.
    const quatd root = sqrt(i);
    const double h = std::sqrt(2.0) / 2;
    std::printf("11  sqrt(i) = %s, whose square is %s: the roots are +-(sqrt2/2 + sqrt2/2 i).\n",
                str(root).c_str(), str(root * root).c_str());
    const quatd claim = std::sqrt(2.0) + std::sqrt(2.0) * 1_i;
    std::printf("    document: +-(sqrt2 + sqrt2 i). Wrong: a^2 = 1/2 gives a = sqrt2/2; (%s)^2 = %s.\n",
                str(claim).c_str(), str(claim * claim).c_str());
    check(near(root, quatd{h, 0, 0, h}) && near(root * root, i) && near(claim * claim, 4 * i), "sqrt(i)");
    std::printf("    sqrt(i) is the rotation by +90 deg about x: %s\n",
                str(from_axis_angle(vec3d{1, 0, 0}, 90 * deg)).c_str());
    check(near(root, qx), "sqrt(i) is 90 degrees about x");

    // Section 12: the exponential of an axis-angle.
    const vec3d axis{1, 2, 2};  // m = 3
    const double theta = 60 * deg, m = std::sqrt(dot(axis, axis));
    const quatd e = exp(quatd::pure(axis / m) * (theta / 2));
    std::printf("12  axis %s, m = %.6g, theta = 60 deg: e^(theta/2 (i/3 + 2j/3 + 2k/3))\n"
                "    = %s\n    = cos 30 + (i/3 + 2j/3 + 2k/3) sin 30 = from_axis_angle(axis, theta)\n",
                str(axis).c_str(), m, str(e).c_str());
    check(near(e, quatd{axis / m * std::sin(theta / 2), std::cos(theta / 2)}) && near(e, from_axis_angle(axis, theta)),
          "exp of an axis-angle");

    // Section 13: rotating points, about the origin and about a centre.
    const quatd qz = from_axis_angle(vec3d{0, 0, 1}, 90 * deg);
    const vec3d point{2, 0, 0}, centre{1, 1, 0};
    std::printf("13  90 deg about z: %s -> %s by q (xi + yj + zk) q^-1 (3q, not unit: %s);\n"
                "    about the centre %s: %s -> (p - c) rotated, + c = %s\n",
                str(point).c_str(), str(rotate(qz, point)).c_str(), str(rotate_sandwich(3.0 * qz, point)).c_str(),
                str(centre).c_str(), str(point).c_str(), str(rotate_about(qz, centre, point)).c_str());
    check(near(rotate(qz, point), vec3d{0, 2, 0}) && near(rotate_sandwich(3.0 * qz, point), vec3d{0, 2, 0}) &&
              near(rotate_about(qz, centre, point), vec3d{2, 2, 0}),
          "rotating points");

    // Section 14: the axis and angle back, from a non-unit quaternion.
    const vec3d u{2.0 / 7, 3.0 / 7, 6.0 / 7};
    const quatd g = 2.0 * from_axis_angle(u, 100 * deg);
    const double m1 = length(g);                                       // m'
    const double mv = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z) / m1;  // m = |(b, c, d)| / m'
    const vec3d got_axis = vector_part(g) / m1 / mv;
    const double got_angle = 2 * std::atan2(mv, g.w / m1);
    std::printf("14  q = %s: m' = %.6g,\n"
                "    m = sqrt(b^2 + c^2 + d^2)/m' = sin(theta/2) = %.6g, axis = (b, c, d)/m'/m\n"
                "    = %s, theta = 2 atan2(m, a/m') = %.6g deg\n",
                str(g).c_str(), m1, mv, str(got_axis).c_str(), got_angle / deg);
    const axis_angle<double> lib = to_axis_angle(g);
    std::printf("    to_axis_angle(q) does the same: axis %s, angle %.6g deg\n", str(lib.axis).c_str(),
                lib.angle / deg);
    check(near(got_axis, u) && std::fabs(got_angle - 100 * deg) <= 8 * std::numeric_limits<double>::epsilon() &&
              near(lib.axis, u) && std::fabs(lib.angle - 100 * deg) <= 8 * std::numeric_limits<double>::epsilon(),
          "axis and angle back");
    const double doc_m = std::sqrt(g.w * g.w + g.x * g.x + g.y * g.y) / m1;
    const vec3d doc_axis = vector_part(g) / m1 / doc_m;
    std::printf("    document: m = sqrt(a^2 + b^2 + c^2)/m' = %.6g gives axis %s of\n"
                "    length %.6g, not a unit vector: a is the cosine part and d is left out; use b, c, d.\n",
                doc_m, str(doc_axis).c_str(), length(doc_axis));
    check(std::fabs(length(doc_axis) - 1) > 0.01, "the document's divisor is wrong");

    std::printf("\n%s\n", failures == 0 ? "All values check." : "SOME VALUES ARE WRONG.");
    return failures;
}
