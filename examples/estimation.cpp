// SPDX-License-Identifier: MIT
// Estimating a rotation from noisy data: recover a known rotation from noisy point pairs with
// align_vectors (Wahba's problem, scipy's a ≈ R b), and the mean of noisy orientation samples with
// average_rotation (Markley's mean, immune to the samples' signs), each printed against the truth.
// The noise comes from a fixed seed through a generator of our own, so the output is the same on
// every standard library. Exits non-zero if an error is out of its bound.
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

using namespace hamilton;

namespace {


/// Uniform in [0, 1) and standard normal (Box-Muller) from a seeded mt19937_64; std's
/// distributions differ between standard libraries, these do not.
struct noise {
    std::mt19937_64 g{20261212};
    double uniform() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
    double normal() {
        const double u = 1 - uniform(), v = uniform();
        return std::sqrt(-2 * std::log(u)) * std::cos(2 * pi<double> * v);
    }
    vec3d normal3(double sigma) { return {sigma * normal(), sigma * normal(), sigma * normal()}; }
};

double deg(double rad) { return degrees(rad); }

}  // namespace

int main() {
    int failures = 0;
    auto check = [&failures](bool ok, const char* what) {
        if (!ok) {
            std::printf("  FAIL: %s\n", what);
            ++failures;
        }
    };
    noise rnd;
    const quatd truth = from_axis_angle(vec3d{1, 2, 2}, 0.9);
    std::printf("truth: 0.9 rad (%.2f deg) about (1, 2, 2)/3\n\n", deg(0.9));

    // 1. Point pairs: b in a 2 m cube, a = R b + noise of 1 cm per axis.
    const std::size_t n = 200;
    const double sigma = 0.01;
    std::vector<vec3d> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        b[i] = vec3d{2 * rnd.uniform() - 1, 2 * rnd.uniform() - 1, 2 * rnd.uniform() - 1};
        a[i] = rotate(truth, b[i]) + rnd.normal3(sigma);
    }
    const alignment<double> fit = align_vectors(a.data(), b.data(), nullptr, n);
    const double fit_error = angle_between(fit.rotation, truth);
    // The residual of a perfect fit is the noise itself: rssd ~ sigma sqrt(3 n) (minus 3 fitted dof).
    const double expected_rssd = sigma * std::sqrt(3.0 * static_cast<double>(n) - 3);
    // The statistical error of the fit: rms angle sigma sqrt(trace H^-1), H = Σ (|b|² I - b bᵀ), which
    // for b uniform in the cube is about n 2/3 I: sigma sqrt(4.5 / n).
    const double statistical = sigma * std::sqrt(4.5 / static_cast<double>(n));
    std::printf("align_vectors, %zu point pairs, noise %.0f mm per axis:\n", n, sigma * 1000);
    std::printf("  rotation error %.4f deg (statistical: about %.4f deg rms)\n", deg(fit_error), deg(statistical));
    std::printf("  rssd %.4f m (the noise alone: %.4f m)\n", fit.rssd, expected_rssd);
    check(fit_error < 3 * statistical, "alignment error within 3x the statistical error");
    check(fit.rssd > 0.8 * expected_rssd && fit.rssd < 1.2 * expected_rssd, "rssd within 20% of the noise level");

    // The same pairs with the first 20 corrupted by 0.5 m, down-weighted to 1e-3: barely moves.
    std::vector<double> w(n, 1.0);
    for (std::size_t i = 0; i < 20; ++i) {
        a[i] = a[i] + rnd.normal3(0.5);
        w[i] = 1e-3;
    }
    const double plain = angle_between(align_vectors(a.data(), b.data(), nullptr, n).rotation, truth);
    const double weighted = angle_between(align_vectors(a.data(), b.data(), w.data(), n).rotation, truth);
    std::printf("  20 outliers of 0.5 m: error %.4f deg unweighted, %.4f deg with weight 1e-3 on them\n",
                deg(plain), deg(weighted));
    check(weighted < plain / 4 && weighted < 3 * statistical, "down-weighting the outliers restores the fit");

    // One pair only: the rotation is not determined; the shortest arc from b to a is returned.
    const vec3d a1{0, 0, 1}, b1{1, 0, 0};
    const alignment<double> single = align_vectors(&a1, &b1, nullptr, 1);
    const axis_angle<double> s = to_axis_angle(single.rotation);
    std::printf("  a single pair x -> z: %.1f deg about (%.0f, %.0f, %.0f), rssd %s\n\n", deg(s.angle), s.axis.x,
                s.axis.y, s.axis.z, single.rssd < 1e-12 ? "0 (to rounding)" : "not 0");
    check(std::fabs(deg(s.angle) - 90) < 1e-9 && std::fabs(s.axis.y + 1) < 1e-12, "single pair: 90 deg about -y");

    // 2. Orientation samples: truth turned by 3 deg of noise per axis, half of them stored as -q.
    const std::size_t m = 500;
    std::vector<quatd> samples(m);
    for (std::size_t i = 0; i < m; ++i) {
        samples[i] = normalize(truth * from_rotation_vector(rnd.normal3(3 * pi<double> / 180)));
        if (i % 2) samples[i] = -samples[i];  // the same orientation, the other sign
    }
    const quatd mean = average_rotation(samples.data(), nullptr, m);
    quatd sum{0, 0, 0, 0};
    for (const quatd& q : samples) sum += q;
    const double mean_error = angle_between(mean, truth);
    const double sum_error = angle_between(normalize(sum), truth);
    // The mean of m samples with per-axis noise s is off by about s sqrt(3 / m).
    const double expected = 3 * std::sqrt(3.0 / static_cast<double>(m));
    std::printf("average_rotation, %zu samples, noise 3 deg per axis, every other one stored as -q:\n", m);
    std::printf("  mean error %.3f deg (statistical: about %.3f deg);\n", deg(mean_error), expected);
    std::printf("  the naive normalize(sum of q) is %.1f deg off: the signs cancel it\n", deg(sum_error));
    check(deg(mean_error) < 3 * expected, "mean within 3x the statistical error");
    check(deg(sum_error) > 10, "the naive sum is visibly wrong");
    // The mean of angles is the angle of the mean: the rotation vectors of the samples relative
    // to the estimate average to about zero.
    vec3d drift{};
    for (const quatd& q : samples) drift += to_rotation_vector(conjugate(mean) * q);
    drift /= static_cast<double>(m);
    std::printf("  mean residual rotation vector: %.2g rad (first-order optimality)\n", length(drift));
    check(length(drift) < 1e-4, "residual rotation vectors average to zero");
    std::printf(failures ? "\n%d check(s) FAILED\n" : "\nall checks passed\n", failures);
    return failures ? 1 : 0;
}
