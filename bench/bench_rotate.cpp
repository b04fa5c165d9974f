// SPDX-License-Identifier: MIT
// Rotating many points: hamilton's single-point loop and batch API against GLM 0.9.9.8 in the same
// binary, on the same non-identity inputs, at three sizes (L1, L2, memory), float and double.
// After Catch2's report it prints ns per point and the speed-up over GLM's q * v loop, and with
// --csv FILE writes the same numbers for bench/plot.sh, --summary FILE the summary text.
// --quick: few samples, small N (CTest). --ops OP,OP,...: only those rows of the operations table
// (for instance --ops to_mat3,to_mat4,from_mat3), with their GLM loops and checks.
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <hamilton/batch.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/quat.hpp>
#include <hamilton/rotation.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat3x4.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#ifndef HAMILTON_BENCH_LABEL
#define HAMILTON_BENCH_LABEL "unlabelled"
#endif
#ifndef HAMILTON_BENCH_NATIVE
#define HAMILTON_BENCH_NATIVE 0  // 1: built with -O3 -march=native (the goals differ)
#endif
#ifndef HAMILTON_BENCH_FLAGS
#define HAMILTON_BENCH_FLAGS "unknown"
#endif

namespace {

using namespace hamilton;

bool quick_mode = false;
std::vector<std::string> op_filter;  // --ops; empty: every operation

// The methods, in the order of the summary table.
const char* const methods[] = {
    "hamilton single-point rotate loop",
    "hamilton batch AoS",
    "hamilton batch SoA",
    "hamilton transform AoS",
    "hamilton rotate_about AoS",
    "glm q*v loop",
    "glm mat3_cast then m*v loop",
    "rotate_sandwich loop",
    "memcpy (same bytes)",
    "copy loop (plain stores)",
    "hamilton pairs batch",
    "glm pairs q[i]*v[i] loop",
    "hamilton pairs SoA batch",
};
const char* const reference_method = "glm q*v loop";

// The other operations, each against the plain GLM loop of the same work, measured at several N
// with inputs that differ from element to element. kind: a scalar function in a loop (goal: at least
// as fast as GLM everywhere), a batch kernel (goal at 1 Ki float: 2x GLM at -O3 -march=native, 3x
// at -O2; at 4 Mi within 1.2x of a memcpy of the same bytes), or the pairs rotation in the
// structure-of-arrays layout (goal at 1 Ki float: 1.8x and 3x).
enum class kind { scalar, kernel, pairs_soa };
struct comparison {
    const char* op;
    const char* ours;
    const char* glm;
    kind k;
    // Kernels: the size per element of the memcpy that moves the same bytes (it reads and writes each
    // byte once, so half of what the kernel reads plus writes), in units of sizeof(T) / 2. 0: none.
    int copy_half_t;
};
const comparison comparisons[] = {
    {"rotate", "hamilton single-point rotate loop", "glm q*v loop", kind::scalar, 0},
    {"normalize", "hamilton normalize loop", "glm normalize loop", kind::scalar, 0},
    {"nlerp", "hamilton nlerp loop", "glm normalize(lerp) loop", kind::scalar, 0},
    {"slerp", "hamilton slerp loop", "glm slerp loop", kind::scalar, 0},
    {"product chain", "hamilton product chain", "glm product chain", kind::scalar, 0},
    {"product a[i]*b[i]", "hamilton product loop", "glm product loop", kind::scalar, 0},
    {"to_mat3", "hamilton to_mat3 loop", "glm mat3_cast loop", kind::scalar, 0},
    {"to_mat4", "hamilton to_mat4 loop", "glm mat4_cast loop", kind::scalar, 0},
    {"from_mat3", "hamilton from_mat3 loop", "glm quat_cast loop", kind::scalar, 0},
    {"pairs AoS", "hamilton pairs batch", "glm pairs q[i]*v[i] loop", kind::scalar, 0},
    {"pairs SoA", "hamilton pairs SoA batch", "glm pairs q[i]*v[i] loop", kind::pairs_soa, 10},
    {"batch normalize", "hamilton batch normalize", "glm normalize loop", kind::kernel, 8},
    {"batch normalize SoA", "hamilton batch normalize SoA", "glm normalize loop", kind::kernel, 8},
    {"batch compose", "hamilton batch compose", "glm product loop", kind::kernel, 12},
    {"batch compose SoA", "hamilton batch compose SoA", "glm product loop", kind::kernel, 12},
    {"batch nlerp", "hamilton batch nlerp", "glm normalize(lerp) loop", kind::kernel, 12},
    {"batch nlerp t[i]", "hamilton batch nlerp t[i]", "glm normalize(lerp) t[i] loop", kind::kernel,
     13},
    {"batch nlerp SoA", "hamilton batch nlerp SoA", "glm normalize(lerp) loop", kind::kernel, 12},
    {"batch slerp", "hamilton batch slerp", "glm slerp loop", kind::kernel, 12},
    {"batch slerp t[i]", "hamilton batch slerp t[i]", "glm slerp t[i] loop", kind::kernel, 13},
    {"palette mat4", "hamilton palette mat4", "glm mat4_cast+t loop", kind::kernel, 23},
    {"palette mat4 scale", "hamilton palette mat4 scale", "glm mat4_cast+t*s loop", kind::kernel,
     24},
    {"palette mat4 xyz scale", "hamilton palette mat4 xyz scale", "glm mat4_cast+t*xyz loop", kind::kernel,
     26},
    {"palette 3x4 rows", "hamilton palette 3x4 rows", "glm 3x4 rows loop", kind::kernel, 19},
    {"palette 3x4 xyz scale", "hamilton palette 3x4 xyz scale", "glm 3x4 rows xyz loop", kind::kernel,
     22},
};

// --ops: whether the operation named op is measured, and whether a method (ours or GLM's loop, or a
// memcpy, which only the batch kernels compare with) belongs to one that is.
bool op_wanted(const char* op) {
    return op_filter.empty() || std::find(op_filter.begin(), op_filter.end(), op) != op_filter.end();
}
bool method_wanted(const char* method) {
    if (op_filter.empty()) return true;
    for (const auto& c : comparisons)
        if (op_wanted(c.op) && (std::strcmp(c.ours, method) == 0 || std::strcmp(c.glm, method) == 0 ||
                                (c.copy_half_t && std::strncmp(method, "memcpy", 6) == 0)))
            return true;
    return false;
}
bool kernels_wanted() {  // a batch kernel (the 4 Mi size) among the measured operations
    for (const auto& c : comparisons)
        if (c.k != kind::scalar && op_wanted(c.op)) return true;
    return false;
}

// name = "<method> | <type> | <n>"; the listener files each benchmark's median under that key.
struct result_key {
    std::string method, type;
    std::size_t n;
    bool operator<(const result_key& o) const {
        return std::tie(type, n, method) < std::tie(o.type, o.n, o.method);
    }
};
std::map<result_key, double> results;  // median ns per call

std::string bench_name(const char* method, const char* type, std::size_t n) {
    return std::string(method) + " | " + type + " | " + std::to_string(n);
}

struct summary_listener : Catch::TestEventListenerBase {
    using TestEventListenerBase::TestEventListenerBase;
    void benchmarkEnded(Catch::BenchmarkStats<> const& stats) override {
        const std::string& name = stats.info.name;
        const auto a = name.find(" | "), b = name.rfind(" | ");
        if (a == std::string::npos || a == b || stats.samples.empty()) return;
        std::vector<double> s;
        for (const auto& d : stats.samples) s.push_back(d.count());
        std::sort(s.begin(), s.end());
        const double median = s.size() % 2 ? s[s.size() / 2] : (s[s.size() / 2 - 1] + s[s.size() / 2]) / 2;
        results[{name.substr(0, a), name.substr(a + 3, b - a - 3), std::stoul(name.substr(b + 3))}] = median;
    }
};

// Deterministic inputs (the same for every method): points in [-1, 1]^3, unit quaternions.
struct lcg {
    std::uint64_t s;
    double next() {  // [-1, 1)
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) * 0x1.0p-52 - 1.0;
    }
};

template <class T>
struct data_set {
    std::size_t n;
    quat<T> q;
    glm::qua<T, glm::defaultp> gq;
    std::vector<vec3<T>> in, out;
    std::vector<T> ix, iy, iz, ox, oy, oz;
    std::vector<glm::vec<3, T, glm::defaultp>> gin, gout;
    std::vector<quat<T>> qs;
    std::vector<glm::qua<T, glm::defaultp>> gqs;

    explicit data_set(std::size_t n_) : n(n_), in(n), out(n), ix(n), iy(n), iz(n), ox(n), oy(n), oz(n),
                                         gin(n), gout(n), qs(n), gqs(n) {
        q = from_axis_angle(vec3<T>{T(1), T(-2), T(3)}, T(0.7));
        gq.x = q.x; gq.y = q.y; gq.z = q.z; gq.w = q.w;  // named fields: GLM's constructor is w-first
        lcg g{12345};
        for (std::size_t i = 0; i < n; ++i) {
            const vec3<T> v{T(g.next()), T(g.next()), T(g.next())};
            in[i] = v;
            ix[i] = v.x; iy[i] = v.y; iz[i] = v.z;
            gin[i] = {v.x, v.y, v.z};
            quat<T> r;
            do r = {T(g.next()), T(g.next()), T(g.next()), T(g.next())}; while (length_squared(r) < T(0.01));
            r = normalize(r);
            qs[i] = r;
            gqs[i].x = r.x; gqs[i].y = r.y; gqs[i].z = r.z; gqs[i].w = r.w;
        }
    }
};

// One element of the output, so the result is consumed; keep_memory makes every store observable.
template <class V>
auto consume(std::vector<V>& out) {
    Catch::Benchmark::keep_memory(out.data());
    return out[out.size() / 2].x;
}

// Sanity: a method's output equals the reference rotation to a few ulps (a benchmark of the wrong
// computation would be worthless). Not a timing assertion.
template <class T, class Get>
void check_output(const data_set<T>& d, const std::vector<vec3<T>>& want, Get got, const char* what) {
    double worst = 0;
    for (std::size_t i = 0; i < d.n; ++i) {
        const vec3<T> g = got(i), w = want[i];
        worst = std::max({worst, std::fabs(double(g.x - w.x)), std::fabs(double(g.y - w.y)),
                          std::fabs(double(g.z - w.z))});
    }
    INFO(what << ": worst difference " << worst);
    CHECK(worst <= 64 * double(std::numeric_limits<T>::epsilon()) * 4);  // |point| <= sqrt(3) (+ |offset|)
}

template <class T>
void run_all(const char* type) {
    std::vector<std::size_t> sizes{1024, 65536, 4194304};
    if (quick_mode) sizes = {1000};  // not a multiple of the block: the tail runs too
    for (std::size_t n : sizes) {
        data_set<T> d(n);
        std::vector<vec3<T>> want(n), want_pairs(n);
        for (std::size_t i = 0; i < n; ++i) {
            want[i] = rotate(d.q, d.in[i]);
            want_pairs[i] = rotate(d.qs[i], d.in[i]);
        }
        const vec3<T> offset{T(0.25), T(-0.5), T(0.75)};
        auto aos = [&](std::size_t i) { return d.out[i]; };
        auto soa = [&](std::size_t i) { return vec3<T>{d.ox[i], d.oy[i], d.oz[i]}; };
        auto gl = [&](std::size_t i) { return vec3<T>{d.gout[i].x, d.gout[i].y, d.gout[i].z}; };

        BENCHMARK_ADVANCED(bench_name(methods[0], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                const quat<T> q = d.q;
                for (std::size_t i = 0; i < n; ++i) d.out[i] = rotate(q, d.in[i]);
                return consume(d.out);
            });
        };
        check_output(d, want, aos, methods[0]);
        BENCHMARK_ADVANCED(bench_name(methods[1], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                rotate(d.q, d.in.data(), d.out.data(), n);
                return consume(d.out);
            });
        };
        check_output(d, want, aos, methods[1]);
        BENCHMARK_ADVANCED(bench_name(methods[2], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                rotate(d.q, d.ix.data(), d.iy.data(), d.iz.data(), d.ox.data(), d.oy.data(), d.oz.data(), n);
                Catch::Benchmark::keep_memory(d.ox.data());
                return d.ox[n / 2] + d.oy[n / 2] + d.oz[n / 2];
            });
        };
        check_output(d, want, soa, methods[2]);
        BENCHMARK_ADVANCED(bench_name(methods[3], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                transform(d.q, offset, d.in.data(), d.out.data(), n);
                return consume(d.out);
            });
        };
        {
            std::vector<vec3<T>> w(n);
            for (std::size_t i = 0; i < n; ++i) w[i] = want[i] + offset;
            check_output(d, w, aos, methods[3]);
        }
        BENCHMARK_ADVANCED(bench_name(methods[4], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                rotate_about(d.q, offset, d.in.data(), d.out.data(), n);
                return consume(d.out);
            });
        };
        {
            std::vector<vec3<T>> w(n);
            for (std::size_t i = 0; i < n; ++i) w[i] = rotate_about(d.q, offset, d.in[i]);
            check_output(d, w, aos, methods[4]);
        }
        BENCHMARK_ADVANCED(bench_name(methods[5], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                const glm::qua<T, glm::defaultp> q = d.gq;
                for (std::size_t i = 0; i < n; ++i) d.gout[i] = q * d.gin[i];
                return consume(d.gout);
            });
        };
        check_output(d, want, gl, methods[5]);
        BENCHMARK_ADVANCED(bench_name(methods[6], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                const glm::mat<3, 3, T, glm::defaultp> m = glm::mat3_cast(d.gq);
                for (std::size_t i = 0; i < n; ++i) d.gout[i] = m * d.gin[i];
                return consume(d.gout);
            });
        };
        check_output(d, want, gl, methods[6]);
        BENCHMARK_ADVANCED(bench_name(methods[7], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                const quat<T> q = d.q;
                for (std::size_t i = 0; i < n; ++i) d.out[i] = rotate_sandwich(q, d.in[i]);
                return consume(d.out);
            });
        };
        check_output(d, want, aos, methods[7]);
        BENCHMARK_ADVANCED(bench_name(methods[8], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                std::memcpy(static_cast<void*>(d.out.data()), d.in.data(), n * sizeof(vec3<T>));
                return consume(d.out);
            });
        };
        // A copy the compilers cannot turn into a memcpy call: the sign flip is one xor per vector,
        // so this is the speed of a streaming loop with ordinary (cache-allocating) stores.
        BENCHMARK_ADVANCED(bench_name(methods[9], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                for (std::size_t i = 0; i < n; ++i) d.out[i] = -d.in[i];
                return consume(d.out);
            });
        };
        BENCHMARK_ADVANCED(bench_name(methods[10], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                rotate(d.qs.data(), d.in.data(), d.out.data(), n);
                return consume(d.out);
            });
        };
        check_output(d, want_pairs, aos, methods[10]);
        BENCHMARK_ADVANCED(bench_name(methods[11], type, n))(Catch::Benchmark::Chronometer meter) {
            meter.measure([&] {
                for (std::size_t i = 0; i < n; ++i) d.gout[i] = d.gqs[i] * d.gin[i];
                return consume(d.gout);
            });
        };
        check_output(d, want_pairs, gl, methods[11]);
        {
            std::vector<T> qx(n), qy(n), qz(n), qw(n);
            for (std::size_t i = 0; i < n; ++i) {
                qx[i] = d.qs[i].x; qy[i] = d.qs[i].y; qz[i] = d.qs[i].z; qw[i] = d.qs[i].w;
            }
            BENCHMARK_ADVANCED(bench_name(methods[12], type, n))(Catch::Benchmark::Chronometer meter) {
                meter.measure([&] {
                    rotate(quat_arrays<const T>{qx.data(), qy.data(), qz.data(), qw.data()}, d.ix.data(), d.iy.data(),
                           d.iz.data(), d.ox.data(), d.oy.data(), d.oz.data(), n);
                    Catch::Benchmark::keep_memory(d.ox.data());
                    return d.ox[n / 2] + d.oy[n / 2] + d.oz[n / 2];
                });
            };
            check_output(d, want_pairs, soa, methods[12]);
        }
    }
}

std::string copy_name(int half_t) {
    return "memcpy " + std::to_string(half_t / 2) + (half_t % 2 ? ".5" : "") + " T per element";
}

template <class T>
struct soa_operands {
    std::vector<T> ax, ay, az, aw, bx, by, bz, bw, ox, oy, oz, ow;
    soa_operands(const std::vector<quat<T>>& qa, const std::vector<quat<T>>& qb) {
        for (auto* v : {&ax, &ay, &az, &aw, &bx, &by, &bz, &bw, &ox, &oy, &oz, &ow}) v->resize(qa.size());
        for (std::size_t i = 0; i < qa.size(); ++i) {
            ax[i] = qa[i].x; ay[i] = qa[i].y; az[i] = qa[i].z; aw[i] = qa[i].w;
            bx[i] = qb[i].x; by[i] = qb[i].y; bz[i] = qb[i].z; bw[i] = qb[i].w;
        }
    }
    quat_arrays<const T> a() const { return {ax.data(), ay.data(), az.data(), aw.data()}; }
    quat_arrays<const T> b() const { return {bx.data(), by.data(), bz.data(), bw.data()}; }
    quat_arrays<T> out() { return {ox.data(), oy.data(), oz.data(), ow.data()}; }
    void copy_out(std::vector<quat<T>>& q) const {
        for (std::size_t i = 0; i < q.size(); ++i) q[i] = {ox[i], oy[i], oz[i], ow[i]};
    }
};

template <class T>
void run_ops(const char* type) {
    using gquat = glm::qua<T, glm::defaultp>;
    using gvec3 = glm::vec<3, T, glm::defaultp>;
    using gvec4 = glm::vec<4, T, glm::defaultp>;
    using gmat3 = glm::mat<3, 3, T, glm::defaultp>;
    using gmat4 = glm::mat<4, 4, T, glm::defaultp>;
    using gmat34 = glm::mat<3, 4, T, glm::defaultp>;  // 3 columns of vec4: the 3x4 row palette's bytes
    std::vector<std::size_t> sizes{1024, 65536, 4194304};
    if (quick_mode) sizes = {1000};
    for (const std::size_t n : sizes) {
        const bool streaming = n > 65536;  // at 4 Mi only the batch kernels (and their copies) run
        if (streaming && !kernels_wanted()) continue;
        data_set<T> d(n);
        // a[i], b[i]: unrelated unit quaternions (every angle between them); g*: the same values for GLM.
        std::vector<quat<T>> a(d.qs), b(n), nu(n), out(n);
        std::vector<gquat> ga(d.gqs), gb(n), gnu(n), gout(n);
        std::vector<T> ts(n), s1(n);
        std::vector<vec3<T>> tr(n), s3(n);
        std::vector<gvec3> gtr(n), gs3(n);
        lcg g{777};
        for (std::size_t i = 0; i < n; ++i) {
            b[i] = d.qs[(i * 7 + 3) % n];
            gb[i] = d.gqs[(i * 7 + 3) % n];
            nu[i] = a[i] * T(1.5 + 0.4 * g.next());  // not unit, a different length each, for normalize
            gnu[i].x = nu[i].x; gnu[i].y = nu[i].y; gnu[i].z = nu[i].z; gnu[i].w = nu[i].w;
            ts[i] = T(0.5 + 0.5 * g.next());
            s1[i] = T(1.25 + 0.5 * g.next());
            tr[i] = {T(10 * g.next()), T(10 * g.next()), T(10 * g.next())};
            s3[i] = {T(1.25 + 0.5 * g.next()), T(1.25 + 0.5 * g.next()), T(1.25 + 0.5 * g.next())};
            gtr[i] = {tr[i].x, tr[i].y, tr[i].z};
            gs3[i] = {s3[i].x, s3[i].y, s3[i].z};
        }
        const T t = T(0.3);
        auto run = [&](const char* name, auto&& body) {
            if (!method_wanted(name)) return;
            BENCHMARK_ADVANCED(bench_name(name, type, n))(Catch::Benchmark::Chronometer meter) { meter.measure(body); };
        };
        auto qcheck = [&](const char* what, auto&& want) {  // hamilton's last output against GLM's
            if (!op_wanted(what)) return;
            double worst = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const quat<T> w = want(i);
                worst = std::max({worst, std::fabs(double(out[i].x - w.x)), std::fabs(double(out[i].y - w.y)),
                                  std::fabs(double(out[i].z - w.z)), std::fabs(double(out[i].w - w.w))});
            }
            INFO(what << ": worst difference " << worst);
            CHECK(worst <= 1e3 * double(std::numeric_limits<T>::epsilon()));
        };
        auto from_glm = [&](std::size_t i) { return quat<T>{gout[i].x, gout[i].y, gout[i].z, gout[i].w}; };
        auto glm_align = [](const gquat& p, const gquat& q) { return glm::dot(p, q) < T(0) ? -q : q; };

        // normalize
        if (!streaming) {
            run("hamilton normalize loop", [&] {
                for (std::size_t i = 0; i < n; ++i) out[i] = normalize(nu[i]);
                return consume(out);
            });
        }
        run("glm normalize loop", [&] {
            for (std::size_t i = 0; i < n; ++i) gout[i] = glm::normalize(gnu[i]);
            return consume(gout);
        });
        run("hamilton batch normalize", [&] {
            normalize(nu.data(), out.data(), n);
            return consume(out);
        });
        qcheck("batch normalize", from_glm);
        {
            std::vector<T> x(n), y(n), z(n), w(n), ox(n), oy(n), oz(n), ow(n);
            for (std::size_t i = 0; i < n; ++i) { x[i] = nu[i].x; y[i] = nu[i].y; z[i] = nu[i].z; w[i] = nu[i].w; }
            run("hamilton batch normalize SoA", [&] {
                normalize(quat_arrays<const T>{x.data(), y.data(), z.data(), w.data()},
                          quat_arrays<T>{ox.data(), oy.data(), oz.data(), ow.data()}, n);
                Catch::Benchmark::keep_memory(ox.data());
                return ox[n / 2] + ow[n / 2];
            });
            for (std::size_t i = 0; i < n; ++i) out[i] = {ox[i], oy[i], oz[i], ow[i]};
            qcheck("batch normalize SoA", from_glm);
        }

        // products
        if (!streaming) {
            run("hamilton product chain", [&] {  // serially dependent: the latency of one product
                quat<T> acc = a[0];
                for (std::size_t i = 1; i < n; ++i) acc = acc * a[i];
                return acc.x + acc.w;
            });
            run("glm product chain", [&] {
                gquat acc = ga[0];
                for (std::size_t i = 1; i < n; ++i) acc = acc * ga[i];
                return acc.x + acc.w;
            });
            run("hamilton product loop", [&] {
                for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
                return consume(out);
            });
        }
        run("glm product loop", [&] {
            for (std::size_t i = 0; i < n; ++i) gout[i] = ga[i] * gb[i];
            return consume(gout);
        });
        run("hamilton batch compose", [&] {
            compose(a.data(), b.data(), out.data(), n);
            return consume(out);
        });
        qcheck("batch compose", from_glm);
        // a and b as structure-of-arrays inputs, and an output of that shape, for the SoA kernels' rows.
        std::optional<soa_operands<T>> so;
        if (op_wanted("batch compose SoA") || op_wanted("batch nlerp SoA")) so.emplace(a, b);
        if (so) {
            run("hamilton batch compose SoA", [&] {
                compose(so->a(), so->b(), so->out(), n);
                Catch::Benchmark::keep_memory(so->ox.data());
                return so->ox[n / 2] + so->ow[n / 2];
            });
            so->copy_out(out);
            qcheck("batch compose SoA", from_glm);
        }

        // nlerp: GLM's lerp with the same shortest-arc sign choice, then normalize
        if (!streaming) {
            run("hamilton nlerp loop", [&] {
                for (std::size_t i = 0; i < n; ++i) out[i] = nlerp(a[i], b[i], t);
                return consume(out);
            });
        }
        run("glm normalize(lerp) loop", [&] {
            for (std::size_t i = 0; i < n; ++i) gout[i] = glm::normalize(glm::lerp(ga[i], glm_align(ga[i], gb[i]), t));
            return consume(gout);
        });
        run("hamilton batch nlerp", [&] {
            nlerp(a.data(), b.data(), t, out.data(), n);
            return consume(out);
        });
        qcheck("batch nlerp", from_glm);
        if (so) {
            run("hamilton batch nlerp SoA", [&] {
                nlerp(so->a(), so->b(), t, so->out(), n);
                Catch::Benchmark::keep_memory(so->ox.data());
                return so->ox[n / 2] + so->ow[n / 2];
            });
            so->copy_out(out);
            qcheck("batch nlerp SoA", from_glm);
        }
        run("glm normalize(lerp) t[i] loop", [&] {
            for (std::size_t i = 0; i < n; ++i)
                gout[i] = glm::normalize(glm::lerp(ga[i], glm_align(ga[i], gb[i]), ts[i]));
            return consume(gout);
        });
        run("hamilton batch nlerp t[i]", [&] {
            nlerp(a.data(), b.data(), ts.data(), out.data(), n);
            return consume(out);
        });
        qcheck("batch nlerp t[i]", from_glm);

        // slerp (GLM's takes the shortest arc too)
        if (!streaming) {
            run("hamilton slerp loop", [&] {
                for (std::size_t i = 0; i < n; ++i) out[i] = slerp(a[i], b[i], t);
                return consume(out);
            });
        }
        run("glm slerp loop", [&] {
            for (std::size_t i = 0; i < n; ++i) gout[i] = glm::slerp(ga[i], gb[i], t);
            return consume(gout);
        });
        run("hamilton batch slerp", [&] {
            slerp(a.data(), b.data(), t, out.data(), n);
            return consume(out);
        });
        qcheck("batch slerp", [&](std::size_t i) {  // GLM's result may be the other sign
            const quat<T> w = from_glm(i);
            return dot(w, out[i]) < T(0) ? -w : w;
        });
        run("glm slerp t[i] loop", [&] {
            for (std::size_t i = 0; i < n; ++i) gout[i] = glm::slerp(ga[i], gb[i], ts[i]);
            return consume(gout);
        });
        run("hamilton batch slerp t[i]", [&] {
            slerp(a.data(), b.data(), ts.data(), out.data(), n);
            return consume(out);
        });

        // matrices
        std::vector<mat3<T>> ms(n);
        std::vector<gmat3> gms(n);
        if (!streaming) {
            for (std::size_t i = 0; i < n; ++i) {
                ms[i] = to_mat3(a[i]);
                gms[i] = glm::mat3_cast(ga[i]);
            }
            run("hamilton to_mat3 loop", [&] {
                for (std::size_t i = 0; i < n; ++i) ms[i] = to_mat3(a[i]);
                Catch::Benchmark::keep_memory(ms.data());
                return ms[n / 2].data[4];
            });
            run("glm mat3_cast loop", [&] {
                for (std::size_t i = 0; i < n; ++i) gms[i] = glm::mat3_cast(ga[i]);
                Catch::Benchmark::keep_memory(gms.data());
                return gms[n / 2][1][1];
            });
            run("hamilton from_mat3 loop", [&] {
                for (std::size_t i = 0; i < n; ++i) out[i] = from_mat3(ms[i]);
                return consume(out);
            });
            run("glm quat_cast loop", [&] {
                for (std::size_t i = 0; i < n; ++i) gout[i] = glm::quat_cast(gms[i]);
                return consume(gout);
            });
            qcheck("from_mat3", [&](std::size_t i) {
                const quat<T> w = from_glm(i);
                return dot(w, out[i]) < T(0) ? -w : w;
            });
        }
        std::vector<mat4<T>> m4(n);
        std::vector<gmat4> gm4(n);
        if (!streaming) {
            run("hamilton to_mat4 loop", [&] {
                for (std::size_t i = 0; i < n; ++i) m4[i] = to_mat4(a[i]);
                Catch::Benchmark::keep_memory(m4.data());
                return m4[n / 2].data[5];
            });
            run("glm mat4_cast loop", [&] {
                for (std::size_t i = 0; i < n; ++i) gm4[i] = glm::mat4_cast(ga[i]);
                Catch::Benchmark::keep_memory(gm4.data());
                return gm4[n / 2][1][1];
            });
        }
        auto m4_result = [&] {
            Catch::Benchmark::keep_memory(m4.data());
            return m4[n / 2].data[5] + m4[n / 2].data[12];
        };
        auto gm4_result = [&] {
            Catch::Benchmark::keep_memory(gm4.data());
            return gm4[n / 2][1][1] + gm4[n / 2][3][0];
        };
        auto mcheck = [&](const char* what, const T* ours, const T* theirs, std::size_t count) {
            if (!op_wanted(what)) return;
            double worst = 0;
            for (std::size_t k = 0; k < count; ++k) worst = std::max(worst, std::fabs(double(ours[k] - theirs[k])));
            INFO(what << ": worst difference " << worst);
            CHECK(worst <= 1e3 * double(std::numeric_limits<T>::epsilon()));
        };
        run("glm mat4_cast+t loop", [&] {
            for (std::size_t i = 0; i < n; ++i) {
                gmat4 m = glm::mat4_cast(ga[i]);
                m[3] = gvec4(gtr[i], T(1));
                gm4[i] = m;
            }
            return gm4_result();
        });
        run("hamilton palette mat4", [&] {
            to_mat4(a.data(), tr.data(), m4.data(), n);
            return m4_result();
        });
        mcheck("palette mat4", m4.data()->data, &gm4.data()[0][0][0], 16 * n);
        run("glm mat4_cast+t*s loop", [&] {
            for (std::size_t i = 0; i < n; ++i) {
                gmat4 m = glm::mat4_cast(ga[i]);
                m[0] *= s1[i];
                m[1] *= s1[i];
                m[2] *= s1[i];
                m[3] = gvec4(gtr[i], T(1));
                gm4[i] = m;
            }
            return gm4_result();
        });
        run("hamilton palette mat4 scale", [&] {
            to_mat4(a.data(), tr.data(), s1.data(), m4.data(), n);
            return m4_result();
        });
        mcheck("palette mat4 scale", m4.data()->data, &gm4.data()[0][0][0], 16 * n);
        run("glm mat4_cast+t*xyz loop", [&] {
            for (std::size_t i = 0; i < n; ++i) {
                gmat4 m = glm::mat4_cast(ga[i]);
                m[0] *= gs3[i].x;
                m[1] *= gs3[i].y;
                m[2] *= gs3[i].z;
                m[3] = gvec4(gtr[i], T(1));
                gm4[i] = m;
            }
            return gm4_result();
        });
        run("hamilton palette mat4 xyz scale", [&] {
            to_mat4(a.data(), tr.data(), s3.data(), m4.data(), n);
            return m4_result();
        });
        mcheck("palette mat4 xyz scale", m4.data()->data, &gm4.data()[0][0][0], 16 * n);
        std::vector<T> rows(12 * n);
        std::vector<gmat34> grows(n);
        auto rows_result = [&] {
            Catch::Benchmark::keep_memory(rows.data());
            return rows[12 * (n / 2) + 5];
        };
        auto grows_result = [&] {
            Catch::Benchmark::keep_memory(grows.data());
            return grows[n / 2][1][1];
        };
        run("glm 3x4 rows loop", [&] {
            for (std::size_t i = 0; i < n; ++i) {
                const gmat3 r = glm::mat3_cast(ga[i]);
                grows[i] = gmat34(gvec4(r[0][0], r[1][0], r[2][0], gtr[i].x), gvec4(r[0][1], r[1][1], r[2][1], gtr[i].y),
                                  gvec4(r[0][2], r[1][2], r[2][2], gtr[i].z));
            }
            return grows_result();
        });
        run("hamilton palette 3x4 rows", [&] {
            to_rows3x4(a.data(), tr.data(), rows.data(), n);
            return rows_result();
        });
        mcheck("palette 3x4 rows", rows.data(), &grows.data()[0][0][0], 12 * n);
        run("glm 3x4 rows xyz loop", [&] {
            for (std::size_t i = 0; i < n; ++i) {
                const gmat3 r = glm::mat3_cast(ga[i]);
                const gvec3 s = gs3[i];
                grows[i] = gmat34(gvec4(r[0][0] * s.x, r[1][0] * s.y, r[2][0] * s.z, gtr[i].x),
                                  gvec4(r[0][1] * s.x, r[1][1] * s.y, r[2][1] * s.z, gtr[i].y),
                                  gvec4(r[0][2] * s.x, r[1][2] * s.y, r[2][2] * s.z, gtr[i].z));
            }
            return grows_result();
        });
        run("hamilton palette 3x4 xyz scale", [&] {
            to_rows3x4(a.data(), tr.data(), s3.data(), rows.data(), n);
            return rows_result();
        });
        mcheck("palette 3x4 xyz scale", rows.data(), &grows.data()[0][0][0], 12 * n);

        // The copies the streaming goal compares against, at 4 Mi.
        if (streaming || quick_mode) {
            std::vector<int> halves;
            for (const auto& c : comparisons)
                if (c.copy_half_t && std::find(halves.begin(), halves.end(), c.copy_half_t) == halves.end())
                    halves.push_back(c.copy_half_t);
            for (const int h : halves) {
                const std::size_t bytes = n * sizeof(T) * std::size_t(h) / 2;
                std::vector<unsigned char> src(bytes, 1), dst(bytes);
                run(copy_name(h).c_str(), [&] {
                    std::memcpy(dst.data(), src.data(), bytes);
                    Catch::Benchmark::keep_memory(dst.data());
                    return dst[bytes / 2];
                });
            }
        }
    }
}

std::string cpu_model() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) {
            const auto c = line.find(':');
            if (c != std::string::npos) return line.substr(c + 2);
        }
    return "unknown";
}

std::string compiler() {
#if defined(__clang__)
    return std::string("clang++ ") + __clang_version__;
#elif defined(__GNUC__)
    return std::string("g++ ") + __VERSION__;
#else
    return "unknown compiler";
#endif
}

// The summary goes to stdout and, with --summary FILE, to FILE as well.
std::FILE* summary_file = nullptr;
void say(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    if (summary_file) {
        std::va_list copy;
        va_copy(copy, args);
        std::vfprintf(summary_file, format, copy);
        va_end(copy);
    }
    std::vprintf(format, args);
    va_end(args);
}

void print_summary(const char* csv_path) {
    std::FILE* csv = csv_path ? std::fopen(csv_path, "w") : nullptr;
    if (csv_path && !csv) std::fprintf(stderr, "cannot write %s\n", csv_path);
    if (csv)
        std::fprintf(csv, "build,type,method,n,ns_per_point,speedup_vs_glm,table,glm_method,goal,vs_memcpy\n");
    say("\n=== hamilton benchmark summary (%s) ===\n", HAMILTON_BENCH_LABEL);
    char date[32] = "unknown";
    const std::time_t now = std::time(nullptr);
    if (const std::tm* utc = std::gmtime(&now)) std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", utc);
    say("CPU:      %s\ncompiler: %s\nflags:    %s\ndate:     %s\n", cpu_model().c_str(), compiler().c_str(),
                HAMILTON_BENCH_FLAGS, date);
    say("ns per point (median of the samples), and in brackets the speed-up over GLM's q * v loop\n"
                "in the same run (2.0x = twice as fast as GLM).\n");
    for (const char* type : {"float", "double"}) {
        std::vector<std::size_t> sizes;
        for (const auto& r : results)
            if (r.first.type == type && r.first.method == reference_method &&
                std::find(sizes.begin(), sizes.end(), r.first.n) == sizes.end())
                sizes.push_back(r.first.n);
        if (sizes.empty()) continue;
        say("\n%-34s", type);
        for (std::size_t n : sizes) say(" | %17s", ("N = " + std::to_string(n)).c_str());
        say("\n");
        for (const char* m : methods) {
            say("%-34s", m);
            for (std::size_t n : sizes) {
                const auto it = results.find({m, type, n});
                const auto ref = results.find({reference_method, type, n});
                if (it == results.end()) {
                    say(" | %17s", "-");
                    continue;
                }
                const double ns = it->second / double(n);
                const double speedup = ref == results.end() ? 0 : ref->second / it->second;
                say(" | %7.3f (%5.2fx)", ns, speedup);
                if (csv)
                    std::fprintf(csv, "%s,%s,%s,%zu,%.5f,%.4f,points,%s,none,0\n", HAMILTON_BENCH_LABEL, type, m, n, ns,
                                 speedup, reference_method);
            }
            say("\n");
        }
    }
    // The operations against their GLM loops, each with its goal.
    say("\nother operations and the batch kernels against the plain GLM loop of the same work:\n"
                "ns per element, the speed-up over GLM (GLM ns / hamilton ns), and the goal; at 4 Mi a batch\n"
                "kernel's goal is its time against a memcpy of the same bytes (kernel ns / memcpy ns <= 1.2).\n"
                "'ok' met, 'MISSED' not met, '-' no goal at that size.\n");
    int missed = 0, met = 0;
    for (const char* type : {"float", "double"}) {
        std::vector<std::size_t> sizes;
        for (const auto& r : results)
            for (const auto& c : comparisons)
                if (r.first.type == type && r.first.method == c.glm &&
                    std::find(sizes.begin(), sizes.end(), r.first.n) == sizes.end())
                    sizes.push_back(r.first.n);
        if (sizes.empty()) continue;
        say("\n%-24s", type);
        for (std::size_t n : sizes) say(" | %-31s", ("N = " + std::to_string(n)).c_str());
        say("\n");
        for (const auto& c : comparisons) {
            say("%-24s", c.op);
            for (std::size_t n : sizes) {
                const auto a = results.find({c.ours, type, n}), b = results.find({c.glm, type, n});
                if (a == results.end() || b == results.end()) {
                    say(" | %-31s", "-");
                    continue;
                }
                const double ns = a->second / double(n), ratio = b->second / a->second;
                char goal[48] = "-";
                bool has_goal = false, ok = true;
                double copy_ratio = 0;
                const bool is_float = std::strcmp(type, "float") == 0;
                if (n > 65536 && c.copy_half_t) {
                    const auto m = results.find({copy_name(c.copy_half_t), type, n});
                    if (m != results.end()) {
                        copy_ratio = a->second / m->second;
                        has_goal = true;
                        ok = copy_ratio <= 1.2;
                        std::snprintf(goal, sizeof goal, "%.2f cp %s", copy_ratio, ok ? "ok" : "MISSED");
                    }
                } else if (c.k == kind::scalar && n <= 65536) {
                    has_goal = true;
                    ok = ratio >= 1.0;
                    std::snprintf(goal, sizeof goal, ">=1 %s", ok ? "ok" : "MISSED");
                } else if (c.k != kind::scalar && n == 1024 && is_float) {
                    const double want = c.k == kind::kernel ? (HAMILTON_BENCH_NATIVE ? 2.0 : 3.0)
                                                            : (HAMILTON_BENCH_NATIVE ? 1.8 : 3.0);
                    has_goal = true;
                    ok = ratio >= want;
                    std::snprintf(goal, sizeof goal, ">=%.1f %s", want, ok ? "ok" : "MISSED");
                }
                if (has_goal) (ok ? met : missed) += 1;
                say(" | %7.3f %5.2fx %-14s", ns, ratio, goal);
                if (csv)
                    std::fprintf(csv, "%s,%s,%s,%zu,%.5f,%.4f,ops,%s,%s,%.4f\n", HAMILTON_BENCH_LABEL, type, c.op, n, ns,
                                 ratio, c.glm, has_goal ? (ok ? "met" : "missed") : "none", copy_ratio);
            }
            say("\n");
        }
    }
    say("\ngoals met: %d, missed: %d\n", met, missed);
    if (csv) std::fclose(csv);
    std::fflush(stdout);
}

}  // namespace

CATCH_REGISTER_LISTENER(summary_listener)

TEST_CASE("rotate many points: hamilton and GLM, float", "[bench]") { run_all<float>("float"); }
TEST_CASE("rotate many points: hamilton and GLM, double", "[bench]") { run_all<double>("double"); }
TEST_CASE("other operations and the batch kernels: hamilton and GLM, float", "[bench][ops]") { run_ops<float>("float"); }
TEST_CASE("other operations and the batch kernels: hamilton and GLM, double", "[bench][ops]") {
    run_ops<double>("double");
}

int main(int argc, char** argv) {
    const char* csv_path = nullptr;
    const char* summary_path = nullptr;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) quick_mode = true;
        else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) csv_path = argv[++i];
        else if (std::strcmp(argv[i], "--summary") == 0 && i + 1 < argc) summary_path = argv[++i];
        else if (std::strcmp(argv[i], "--ops") == 0 && i + 1 < argc) {
            std::string list = argv[++i];
            for (std::size_t b = 0, e; b <= list.size(); b = e + 1) {
                e = std::min(list.find(',', b), list.size());
                if (e > b) op_filter.push_back(list.substr(b, e - b));
            }
        }
        else rest.push_back(argv[i]);
    }
    Catch::Session session;
    auto& cfg = session.configData();
    if (quick_mode) {
        cfg.benchmarkSamples = 3;
        cfg.benchmarkWarmupTime = 1;
        cfg.benchmarkNoAnalysis = true;
    } else {
        cfg.benchmarkSamples = 25;
        cfg.benchmarkResamples = 2000;
        cfg.benchmarkWarmupTime = 20;
    }
    if (const int rc = session.applyCommandLine(static_cast<int>(rest.size()), rest.data())) return rc;
    const int failed = session.run();
    if (summary_path && !(summary_file = std::fopen(summary_path, "w"))) std::fprintf(stderr, "cannot write %s\n", summary_path);
    print_summary(csv_path);
    if (summary_file) std::fclose(summary_file);
    return failed;
}
