// SPDX-License-Identifier: MIT
// Rotating many points: hamilton's single-point loop and batch API against GLM 0.9.9.8 in the same
// binary, on the same non-identity inputs, at three sizes (L1, L2, memory), float and double.
// After Catch2's report it prints ns per point and the speed-up over GLM's q * v loop, and with
// --csv FILE writes the same numbers for bench/plot.sh. --quick: few samples, small N (CTest).
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <hamilton/batch.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/quat.hpp>
#include <hamilton/rotation.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#ifndef HAMILTON_BENCH_LABEL
#define HAMILTON_BENCH_LABEL "unlabelled"
#endif
#ifndef HAMILTON_BENCH_FLAGS
#define HAMILTON_BENCH_FLAGS "unknown"
#endif

namespace {

using namespace hamilton;

bool quick_mode = false;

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
};
const char* const reference_method = "glm q*v loop";

// Other operations over arrays of quaternions (N = 1024), each against its GLM counterpart.
const char* const extras[][2] = {
    {"hamilton normalize loop", "glm normalize loop"},
    {"hamilton slerp loop", "glm slerp loop"},
    {"hamilton product chain", "glm product chain"},
    {"hamilton to_mat3 loop", "glm mat3_cast loop"},
    {"hamilton from_mat3 loop", "glm quat_cast loop"},
};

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
    }
}

template <class T>
void run_extras(const char* type) {
    using gquat = glm::qua<T, glm::defaultp>;
    using gmat = glm::mat<3, 3, T, glm::defaultp>;
    const std::size_t n = 1024;
    data_set<T> d(n);
    std::vector<quat<T>> qa(n), qout(n);
    std::vector<gquat> ga(n), gout(n);
    std::vector<mat3<T>> ms(n);
    std::vector<gmat> gms(n);
    for (std::size_t i = 0; i < n; ++i) {
        qa[i] = d.qs[i] * T(1.5);  // not unit, for normalize
        ga[i].x = qa[i].x; ga[i].y = qa[i].y; ga[i].z = qa[i].z; ga[i].w = qa[i].w;
        ms[i] = to_mat3(d.qs[i]);
        gms[i] = glm::mat3_cast(d.gqs[i]);
    }
    const T t = T(0.3);
    auto run = [&](const char* name, auto&& body) {
        BENCHMARK_ADVANCED(bench_name(name, type, n))(Catch::Benchmark::Chronometer meter) { meter.measure(body); };
    };
    run(extras[0][0], [&] {
        for (std::size_t i = 0; i < n; ++i) qout[i] = normalize(qa[i]);
        return consume(qout);
    });
    run(extras[0][1], [&] {
        for (std::size_t i = 0; i < n; ++i) gout[i] = glm::normalize(ga[i]);
        return consume(gout);
    });
    run(extras[1][0], [&] {
        for (std::size_t i = 0; i + 1 < n; ++i) qout[i] = slerp(d.qs[i], d.qs[i + 1], t);
        return consume(qout);
    });
    run(extras[1][1], [&] {
        for (std::size_t i = 0; i + 1 < n; ++i) gout[i] = glm::slerp(d.gqs[i], d.gqs[i + 1], t);
        return consume(gout);
    });
    run(extras[2][0], [&] {  // serially dependent: the latency of one product
        quat<T> acc = d.qs[0];
        for (std::size_t i = 1; i < n; ++i) acc = acc * d.qs[i];
        return acc.x + acc.w;
    });
    run(extras[2][1], [&] {
        gquat acc = d.gqs[0];
        for (std::size_t i = 1; i < n; ++i) acc = acc * d.gqs[i];
        return acc.x + acc.w;
    });
    run(extras[3][0], [&] {
        for (std::size_t i = 0; i < n; ++i) ms[i] = to_mat3(d.qs[i]);
        Catch::Benchmark::keep_memory(ms.data());
        return ms[n / 2].data[4];
    });
    run(extras[3][1], [&] {
        for (std::size_t i = 0; i < n; ++i) gms[i] = glm::mat3_cast(d.gqs[i]);
        Catch::Benchmark::keep_memory(gms.data());
        return gms[n / 2][1][1];
    });
    run(extras[4][0], [&] {
        for (std::size_t i = 0; i < n; ++i) qout[i] = from_mat3(ms[i]);
        return consume(qout);
    });
    run(extras[4][1], [&] {
        for (std::size_t i = 0; i < n; ++i) gout[i] = glm::quat_cast(gms[i]);
        return consume(gout);
    });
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

void print_summary(const char* csv_path) {
    std::FILE* csv = csv_path ? std::fopen(csv_path, "w") : nullptr;
    if (csv_path && !csv) std::fprintf(stderr, "cannot write %s\n", csv_path);
    if (csv) std::fprintf(csv, "build,type,method,n,ns_per_point,speedup_vs_glm\n");
    std::printf("\n=== hamilton benchmark summary (%s) ===\n", HAMILTON_BENCH_LABEL);
    char date[32] = "unknown";
    const std::time_t now = std::time(nullptr);
    if (const std::tm* utc = std::gmtime(&now)) std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", utc);
    std::printf("CPU:      %s\ncompiler: %s\nflags:    %s\ndate:     %s\n", cpu_model().c_str(), compiler().c_str(),
                HAMILTON_BENCH_FLAGS, date);
    std::printf("ns per point (median of the samples), and in brackets the speed-up over GLM's q * v loop\n"
                "in the same run (2.0x = twice as fast as GLM).\n");
    for (const char* type : {"float", "double"}) {
        std::vector<std::size_t> sizes;
        for (const auto& r : results)
            if (r.first.type == type && r.first.method == reference_method &&
                std::find(sizes.begin(), sizes.end(), r.first.n) == sizes.end())
                sizes.push_back(r.first.n);
        if (sizes.empty()) continue;
        std::printf("\n%-34s", type);
        for (std::size_t n : sizes) std::printf(" | %17s", ("N = " + std::to_string(n)).c_str());
        std::printf("\n");
        for (const char* m : methods) {
            std::printf("%-34s", m);
            for (std::size_t n : sizes) {
                const auto it = results.find({m, type, n});
                const auto ref = results.find({reference_method, type, n});
                if (it == results.end()) {
                    std::printf(" | %17s", "-");
                    continue;
                }
                const double ns = it->second / double(n);
                const double speedup = ref == results.end() ? 0 : ref->second / it->second;
                std::printf(" | %7.3f (%5.2fx)", ns, speedup);
                if (csv) std::fprintf(csv, "%s,%s,%s,%zu,%.5f,%.4f\n", HAMILTON_BENCH_LABEL, type, m, n, ns, speedup);
            }
            std::printf("\n");
        }
    }
    std::printf("\nother operations, N = 1024: ns per element, and the speed-up over the GLM counterpart\n");
    for (const char* type : {"float", "double"})
        for (const auto& e : extras) {
            const auto a = results.find({e[0], type, 1024}), b = results.find({e[1], type, 1024});
            if (a == results.end() || b == results.end()) continue;
            std::printf("%-7s %-26s %8.3f (%5.2fx)   %-22s %8.3f\n", type, e[0], a->second / 1024,
                        b->second / a->second, e[1], b->second / 1024);
            if (csv)
                std::fprintf(csv, "%s,%s,%s,1024,%.5f,%.4f\n%s,%s,%s,1024,%.5f,1\n", HAMILTON_BENCH_LABEL, type,
                             e[0], a->second / 1024, b->second / a->second, HAMILTON_BENCH_LABEL, type, e[1],
                             b->second / 1024);
        }
    if (csv) std::fclose(csv);
    std::fflush(stdout);
}

}  // namespace

CATCH_REGISTER_LISTENER(summary_listener)

TEST_CASE("rotate many points: hamilton and GLM, float", "[bench]") { run_all<float>("float"); }
TEST_CASE("rotate many points: hamilton and GLM, double", "[bench]") { run_all<double>("double"); }
TEST_CASE("other operations over arrays: hamilton and GLM", "[bench][extras]") {
    run_extras<float>("float");
    run_extras<double>("double");
}

int main(int argc, char** argv) {
    const char* csv_path = nullptr;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) quick_mode = true;
        else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) csv_path = argv[++i];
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
    print_summary(csv_path);
    return failed;
}
