// SPDX-License-Identifier: MIT
// A cube turned through five key orientations (a loop), by squad and by slerp segment after segment,
// written as an animated SVG (squad_cube.svg in the working directory) with a plot of the angular
// speed: slerp's speed jumps at every key, squad's does not. Exits non-zero if squad misses a key,
// leaves the unit sphere, jolts at a key, or the file cannot be written.
#include <hamilton/hamilton.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace hamilton;

namespace {

constexpr double deg = radians(1.0);
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr int keys = 5, segments = keys - 1;  // the last key equals the first: a seamless loop
constexpr double seconds_per_segment = 2;
constexpr int frames_per_segment = 20, frames = segments * frames_per_segment + 1;

struct path {
    quatd key[keys], tangent[keys];
    path() {
        const vec3d x{1, 0, 0}, z{0, 0, 1};
        key[0] = quatd{};
        key[1] = from_axis_angle(z, 90 * deg);
        key[2] = from_axis_angle(x, 90 * deg) * key[1];
        key[3] = from_axis_angle(vec3d{1, 1, 1}, 150 * deg) * key[2];
        key[4] = key[0];
        // Tangents of a closed loop: key 0's neighbours are key 3 and key 1 (key 4 is key 0).
        for (int k = 0; k < keys; ++k) {
            const int prev = k == 0 ? segments - 1 : k - 1, next = k == segments ? 1 : k + 1;
            tangent[k] = squad_tangent(key[prev], key[k], key[next]);
        }
    }
    /// The orientation at time s seconds, in [0, segments * seconds_per_segment].
    quatd at(double s, bool use_squad) const {
        const int k = std::min(int(s / seconds_per_segment), segments - 1);
        const double t = s / seconds_per_segment - k;
        return use_squad ? squad(key[k], key[k + 1], tangent[k], tangent[k + 1], t) : slerp(key[k], key[k + 1], t);
    }
    /// The angular velocity (world axes, degrees per second) at time s, by a central difference:
    /// the axis-angle of q(s + h) q(s - h)^-1 over 2h.
    vec3d velocity(double s, bool use_squad) const {
        const double h = 1e-5;
        const quatd d = at(s + h, use_squad) * conjugate(at(s - h, use_squad));
        return vector_part(log(d.w < 0 ? -d : d)) * (2 / (2 * h) / deg);
    }
    double speed(double s, bool use_squad) const { return length(velocity(s, use_squad)); }
};

// The drawing: a fixed view turned 25° down and 35° round, then a perspective with the eye 6 units away.
struct point2 {
    double x, y, depth;
};
point2 project(const quatd& q, const vec3d& local, double cx, double cy, double scale) {
    const quatd view = from_axis_angle(vec3d{1, 0, 0}, 25 * deg) * from_axis_angle(vec3d{0, 1, 0}, -35 * deg);
    const vec3d p = rotate(view * q, local);
    const double f = 6 / (6 - p.z);
    return {cx + scale * f * p.x, cy - scale * f * p.y, p.z};
}

const vec3d corner[8] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                         {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
const int edge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
const char* const axis_color[3] = {"#d62728", "#2ca02c", "#1f77b4"};  // local +x, +y, +z

/// A line from a to b (local cube coordinates) drawn at every frame of orientations q[], as an SVG
/// <line> whose end points (and, for edges, opacity: the far side is faint) are animated.
void animated_line(std::FILE* out, const quatd* q, int count, const vec3d& a, const vec3d& b, double cx,
                   double cy, double scale, const char* style, bool fade, double dur) {
    std::string values[5];
    char buf[64];
    for (int n = 0; n < count; ++n) {
        const point2 pa = project(q[n], a, cx, cy, scale), pb = project(q[n], b, cx, cy, scale);
        const double v[5] = {pa.x, pa.y, pb.x, pb.y, (pa.depth + pb.depth) / 2 < -0.01 ? 0.25 : 1.0};  // far: faint
        for (int c = 0; c < 5; ++c) {
            std::snprintf(buf, sizeof buf, c < 4 ? "%s%.1f" : "%s%g", n == 0 ? "" : ";", v[c]);
            values[c] += buf;
        }
    }
    const point2 pa = project(q[0], a, cx, cy, scale), pb = project(q[0], b, cx, cy, scale);
    std::fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" %s", pa.x, pa.y, pb.x, pb.y, style);
    if (fade) std::fprintf(out, " stroke-opacity=\"%g\"", (pa.depth + pb.depth) / 2 < -0.01 ? 0.25 : 1.0);
    std::fprintf(out, ">");
    const char* attr[5] = {"x1", "y1", "x2", "y2", "stroke-opacity"};
    for (int c = 0; c < (fade ? 5 : 4) && count > 1; ++c)
        std::fprintf(out, "<animate attributeName=\"%s\" dur=\"%gs\" repeatCount=\"indefinite\" values=\"%s\"/>",
                     attr[c], dur, values[c].c_str());
    std::fprintf(out, "</line>\n");
}

/// A cube at the orientations q[] (count = 1: a still picture), with its local axes in colour.
void cube(std::FILE* out, const quatd* q, int count, double cx, double cy, double scale, double dur) {
    for (const auto& e : edge)
        animated_line(out, q, count, corner[e[0]], corner[e[1]], cx, cy, scale,
                      "stroke=\"#333\" stroke-width=\"2\"", true, dur);
    for (int a = 0; a < 3; ++a) {
        const vec3d tip{a == 0 ? 1.7 : 0, a == 1 ? 1.7 : 0, a == 2 ? 1.7 : 0};
        const std::string style = std::string("stroke=\"") + axis_color[a] + "\" stroke-width=\"4\" stroke-linecap=\"round\"";
        animated_line(out, q, count, vec3d{}, tip, cx, cy, scale, style.c_str(), false, dur);
    }
}

}  // namespace

int main() {
    int failures = 0;
    const path p;
    const double total = segments * seconds_per_segment;

    // Squad passes through every key, on the unit sphere.
    double key_error = 0, unit_error = 0;
    for (int k = 0; k < segments; ++k) {
        key_error = std::fmax(key_error, angle_between(squad(p.key[k], p.key[k + 1], p.tangent[k], p.tangent[k + 1], 0.0), p.key[k]));
        key_error = std::fmax(key_error, angle_between(squad(p.key[k], p.key[k + 1], p.tangent[k], p.tangent[k + 1], 1.0), p.key[k + 1]));
    }
    for (int n = 0; n <= 800; ++n)
        for (bool s : {true, false}) unit_error = std::fmax(unit_error, std::fabs(length(p.at(total * n / 800, s)) - 1));
    std::printf("Five key orientations of a cube, a loop of %g s; squad and slerp (segment by segment).\n", total);
    std::printf("squad meets every key to %.1f eps; both stay unit to %.1f eps.\n", key_error / eps, unit_error / eps);
    if (!(key_error <= 16 * eps && unit_error <= 8 * eps)) ++failures;

    // The angular velocity just before and just after each key.
    std::printf("At each key: angular speed before -> after (deg/s), and the jump of the angular velocity:\n");
    std::printf("  key   squad                          slerp\n");
    for (int k = 0; k < segments; ++k) {
        const double s = k * seconds_per_segment, before = s == 0 ? total - 1e-3 : s - 1e-3, after = s + 1e-3;
        const vec3d q0 = p.velocity(before, true), q1 = p.velocity(after, true);
        const vec3d s0 = p.velocity(before, false), s1 = p.velocity(after, false);
        std::printf("  %d     %5.1f -> %5.1f  (jump %5.1f)    %5.1f -> %5.1f  (jump %5.1f)\n", k, length(q0),
                    length(q1), length(q1 - q0), length(s0), length(s1), length(s1 - s0));
        // Squad is C1 across evenly spaced keys: the velocity changes only by its slope over 2 ms.
        if (length(q1 - q0) > 0.01 * length(q0) || length(s1 - s0) < 10) ++failures;
    }
    std::printf("slerp's angular velocity jumps at every key (the cube jolts); squad's is continuous.\n");

    // The picture.
    quatd sq[frames], sl[frames];
    for (int n = 0; n < frames; ++n) {
        sq[n] = p.at(total * n / (frames - 1), true);
        sl[n] = p.at(total * n / (frames - 1), false);
    }
    const char* file = "squad_cube.svg";
    std::FILE* out = std::fopen(file, "w");
    if (!out) {
        std::printf("cannot write %s\n", file);
        return failures + 1;
    }
    std::fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"580\" viewBox=\"0 0 760 580\" "
                      "font-family=\"sans-serif\" font-size=\"14\">\n<rect width=\"760\" height=\"580\" fill=\"white\"/>\n");
    std::fprintf(out, "<text x=\"380\" y=\"26\" text-anchor=\"middle\" font-size=\"17\">hamilton: squad vs slerp "
                      "through five key orientations (loop of %g s)</text>\n", total);
    cube(out, sq, frames, 190, 170, 55, total);
    cube(out, sl, frames, 570, 170, 55, total);
    std::fprintf(out, "<text x=\"190\" y=\"300\" text-anchor=\"middle\">squad: smooth through the keys</text>\n"
                      "<text x=\"570\" y=\"300\" text-anchor=\"middle\">slerp per segment: jolts at each key</text>\n"
                      "<text x=\"380\" y=\"330\" text-anchor=\"middle\" fill=\"#555\">local axes: "
                      "<tspan fill=\"%s\">x</tspan> <tspan fill=\"%s\">y</tspan> <tspan fill=\"%s\">z</tspan>; "
                      "keys every %g s (key 4 = key 0):</text>\n", axis_color[0], axis_color[1], axis_color[2], seconds_per_segment);
    for (int k = 0; k < segments; ++k) {
        cube(out, &p.key[k], 1, 200 + 120 * k, 375, 14, total);
        std::fprintf(out, "<text x=\"%d\" y=\"420\" text-anchor=\"middle\" font-size=\"12\">key %d</text>\n", 200 + 120 * k, k);
    }
    // The speed plot: x from 60 to 720 over the loop, y from 560 (0 deg/s) up by 1 px per 1.2 deg/s.
    const double x0 = 60, x1 = 720, y0 = 560, per_px = 1.2;
    std::fprintf(out, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#999\"/>\n", x0, y0, x1, y0);
    for (int v = 0; v <= 120; v += 40)
        std::fprintf(out, "<text x=\"%g\" y=\"%.1f\" text-anchor=\"end\" font-size=\"11\">%d</text>"
                          "<line x1=\"%g\" y1=\"%.1f\" x2=\"%g\" y2=\"%.1f\" stroke=\"#eee\"/>\n",
                     x0 - 4, y0 - v / per_px + 4, v, x0, y0 - v / per_px, x1, y0 - v / per_px);
    for (int k = 0; k <= segments; ++k) {
        const double x = x0 + (x1 - x0) * k / segments;
        std::fprintf(out, "<line x1=\"%.1f\" y1=\"440\" x2=\"%.1f\" y2=\"%g\" stroke=\"#ccc\" stroke-dasharray=\"4 3\"/>"
                          "<text x=\"%.1f\" y=\"576\" text-anchor=\"middle\" font-size=\"11\">%g s</text>\n",
                     x, x, y0, x, k * seconds_per_segment);
    }
    for (bool s : {true, false}) {
        std::fprintf(out, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\" points=\"", s ? "#1f77b4" : "#ff7f0e");
        for (int n = 0; n <= 400; ++n) {
            const double t = total * (n + 0.5) / 401;  // never exactly at a key, where slerp has no speed
            std::fprintf(out, "%.1f,%.1f ", x0 + (x1 - x0) * t / total, y0 - p.speed(t, s) / per_px);
        }
        std::fprintf(out, "\"/>\n");
    }
    std::fprintf(out, "<text x=\"%g\" y=\"452\" font-size=\"12\">angular speed (deg/s): "
                      "<tspan fill=\"#1f77b4\">squad</tspan>, <tspan fill=\"#ff7f0e\">slerp</tspan></text>\n", x0 + 6);
    std::fprintf(out, "<line x1=\"%g\" y1=\"440\" x2=\"%g\" y2=\"%g\" stroke=\"#000\"><animate attributeName=\"x1\" "
                      "from=\"%g\" to=\"%g\" dur=\"%gs\" repeatCount=\"indefinite\"/><animate attributeName=\"x2\" "
                      "from=\"%g\" to=\"%g\" dur=\"%gs\" repeatCount=\"indefinite\"/></line>\n</svg>\n",
                 x0, x0, y0, x0, x1, total, x0, x1, total);
    const long size = std::ftell(out);
    if (std::fclose(out) != 0 || size <= 0) ++failures;
    std::printf("Wrote %s (%ld bytes): open it in a browser to watch both cubes.\n", file, size);
    std::printf("%s\n", failures == 0 ? "All values check." : "SOME VALUES ARE WRONG.");
    return failures;
}
