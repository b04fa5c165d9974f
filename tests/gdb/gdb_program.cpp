// SPDX-License-Identifier: MIT
// A small program for the gdb pretty-printer test (tests/gdb/CMakeLists.txt): gdb stops in
// hamilton_gdb_stop() and prints the caller's locals.
#include <hamilton/hamilton.hpp>

#include <cstdio>

// Out of line and with a side effect, so the break point and the caller's frame exist at -O0.
extern "C" __attribute__((noinline)) void hamilton_gdb_stop(const void* p) { std::printf("%p\n", p); }

int main() {
    using namespace hamilton;
    const quatf quarter_z = from_axis_angle(vec3f{0, 0, 1}, 1.57079633f);
    const quatd negative{-0.5, 0.5, -0.5, -0.5};
    const quatf identity{};
    const quatd scaled{0, 0, 3, 4};
    const vec3f point{1, -2.5f, 0.1f};
    mat3d rows;
    rows(0, 1) = 5;
    rows(2, 0) = 0.25;
    const mat4f transform(mat3f{}, vec3f{7, 8, 9});
    const quatl wide{0, 0, 0, 1};
    hamilton_gdb_stop(&quarter_z);
    hamilton_gdb_stop(&negative);
    hamilton_gdb_stop(&identity);
    hamilton_gdb_stop(&scaled);
    hamilton_gdb_stop(&point);
    hamilton_gdb_stop(&rows);
    hamilton_gdb_stop(&transform);
    hamilton_gdb_stop(&wide);
    return 0;
}
