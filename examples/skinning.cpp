// SPDX-License-Identifier: MIT
// The candy-wrapper artefact: a cylinder along x skinned to two bones, the second twisted about the
// cylinder's axis by up to 180°, with linear blend skinning (the bones' matrices blended, i.e. the
// transformed points averaged) and with dual-quaternion blending (blend() and skin_points()).
// Linear blending shrinks the cross-section where the weights are mixed, to a point at 180°; the
// dual-quaternion blend is a rigid motion at every vertex and keeps it. Prints the cross-section
// area and the mesh volume against the rest pose for both, and writes skinning.svg (the working
// directory): both meshes at 180° and the area ratio against the twist. Exits non-zero if a number
// departs from its closed form or the file cannot be written.
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace hamilton;

namespace {

constexpr double deg = radians(1.0);
constexpr double length_x = 4, radius = 0.5;
constexpr int rings = 41, around = 32;  // ring r at x = length_x r / (rings - 1)

double smoothstep(double a, double b, double x) {
    const double t = x <= a ? 0 : x >= b ? 1 : (x - a) / (b - a);
    return t * t * (3 - 2 * t);
}

/// The rest mesh: rings of `around` vertices, then the two cap centres.
struct mesh {
    std::vector<vec3d> points;
    std::vector<bone_influence<double>> influences;
    mesh() {
        for (int r = 0; r < rings; ++r) {
            const double x = length_x * r / (rings - 1);
            // Bone 0 holds the left half, bone 1 the right; the weights cross over in x in [1, 3].
            const double w1 = smoothstep(1, 3, x);
            for (int k = 0; k < around; ++k) {
                const double a = 2 * pi<double> * k / around;
                points.push_back({x, radius * std::cos(a), radius * std::sin(a)});
                influences.push_back({{0, 1, 0, 0}, {1 - w1, w1, 0, 0}});
            }
        }
        for (int end = 0; end < 2; ++end) {
            points.push_back({end ? length_x : 0, 0, 0});
            influences.push_back({{0, 1, 0, 0}, {end ? 0.0 : 1.0, end ? 1.0 : 0.0, 0, 0}});
        }
    }
    static std::size_t index(int r, int k) { return static_cast<std::size_t>(r * around + (k % around)); }
};

/// The area of ring r's polygon, projected on the plane x = const (shoelace formula in y, z).
double ring_area(const std::vector<vec3d>& p, int r) {
    double a = 0;
    for (int k = 0; k < around; ++k) {
        const vec3d& u = p[mesh::index(r, k)];
        const vec3d& v = p[mesh::index(r, k + 1)];
        a += u.y * v.z - v.y * u.z;
    }
    return std::fabs(a) / 2;
}

/// The volume of the closed mesh (side quads as two triangles, two fans for the caps), by the
/// divergence theorem: the sum of the signed tetrahedra (origin, triangle) a · (b × c) / 6.
double volume(const std::vector<vec3d>& p) {
    double v = 0;
    auto tri = [&](const vec3d& a, const vec3d& b, const vec3d& c) { v += dot(a, cross(b, c)) / 6; };
    for (int r = 0; r + 1 < rings; ++r)
        for (int k = 0; k < around; ++k) {
            const vec3d &a = p[mesh::index(r, k)], &b = p[mesh::index(r, k + 1)];
            const vec3d &c = p[mesh::index(r + 1, k + 1)], &d = p[mesh::index(r + 1, k)];
            tri(a, b, c);
            tri(a, c, d);
        }
    const vec3d &c0 = p[p.size() - 2], &c1 = p[p.size() - 1];
    for (int k = 0; k < around; ++k) {
        tri(c0, p[mesh::index(0, k + 1)], p[mesh::index(0, k)]);
        tri(c1, p[mesh::index(rings - 1, k)], p[mesh::index(rings - 1, k + 1)]);
    }
    return std::fabs(v);
}

struct posed {
    std::vector<vec3d> lbs, dqs;
};

/// Bone 0 stays; bone 1 twists by `twist` about the x axis (the cylinder's axis).
posed pose(const mesh& m, double twist) {
    const dualquatd bones[2] = {dualquatd{}, from_rotation_translation(from_axis_angle(vec3d{1, 0, 0}, twist), vec3d{})};
    const mat4d matrices[2] = {to_mat4(bones[0]), to_mat4(bones[1])};
    posed out;
    out.lbs.resize(m.points.size());
    out.dqs.resize(m.points.size());
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const double* w = m.influences[i].weight;
        // Linear blend skinning: the matrices blended linearly, which is the points blended.
        out.lbs[i] = transform_point(matrices[0], m.points[i]) * w[0] + transform_point(matrices[1], m.points[i]) * w[1];
    }
    skin_points(bones, 2, m.influences.data(), m.points.data(), out.dqs.data(), m.points.size());
    return out;
}

// The drawing: an oblique view (turned 20° about y, then 25° about x), scaled and centred.
struct pt {
    double x, y;
};
pt project(const vec3d& p, double cx, double cy) {
    const quatd view = from_axis_angle(vec3d{1, 0, 0}, 25 * deg) * from_axis_angle(vec3d{0, 1, 0}, -20 * deg);
    const vec3d v = rotate(view, p - vec3d{length_x / 2, 0, 0});
    return {cx + 80 * v.x, cy - 80 * v.y};
}
void draw_mesh(std::FILE* f, const std::vector<vec3d>& p, double cx, double cy, const char* colour) {
    for (int r = 0; r < rings; r += 2) {  // every other ring, closed
        std::fprintf(f, "<polygon fill=\"none\" stroke=\"%s\" stroke-width=\"1\" points=\"", colour);
        for (int k = 0; k < around; ++k) {
            const pt q = project(p[mesh::index(r, k)], cx, cy);
            std::fprintf(f, "%.1f,%.1f ", q.x, q.y);
        }
        std::fprintf(f, "\"/>\n");
    }
    for (int k = 0; k < around; k += 4) {  // lines along the length: they show the twist
        std::fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-opacity=\"0.6\" points=\"", colour);
        for (int r = 0; r < rings; ++r) {
            const pt q = project(p[mesh::index(r, k)], cx, cy);
            std::fprintf(f, "%.1f,%.1f ", q.x, q.y);
        }
        std::fprintf(f, "\"/>\n");
    }
}

}  // namespace

int main() {
    const mesh m;
    const int mid = rings / 2;  // x = 2: the weights are 1/2 and 1/2
    const double rest_area = ring_area(m.points, mid), rest_volume = volume(m.points);
    int failures = 0;
    auto expect = [&](bool ok, const char* what, double twist_deg) {
        if (!ok) {
            std::printf("FAIL: %s at %g deg\n", what, twist_deg);
            ++failures;
        }
    };

    std::printf("A cylinder (length %g, radius %g, %d rings of %d vertices) on two bones; bone 1 twists\n"
                "about the axis, weights crossing over smoothly in x in [1, 3]. Area of the middle ring\n"
                "(weights 1/2, 1/2) and volume of the closed mesh, as a fraction of the rest pose:\n\n",
                length_x, radius, rings, around);
    std::printf(" twist | LBS area | DQS area | LBS volume | DQS volume | cos^2(twist/2)\n");
    std::printf("-------+----------+----------+------------+------------+---------------\n");
    std::vector<double> lbs_curve, dqs_curve;
    for (int twist_deg = 0; twist_deg <= 180; twist_deg += 5) {
        const double twist = twist_deg * deg;
        const posed p = pose(m, twist);
        const double la = ring_area(p.lbs, mid) / rest_area, da = ring_area(p.dqs, mid) / rest_area;
        lbs_curve.push_back(la);
        dqs_curve.push_back(da);
        const double lv = volume(p.lbs) / rest_volume, dv = volume(p.dqs) / rest_volume;
        if (twist_deg % 45 == 0)
            std::printf(" %5d | %8.6f | %8.6f | %10.6f | %10.6f | %8.6f\n", twist_deg, la, da, lv, dv,
                        std::cos(twist / 2) * std::cos(twist / 2));
        // Closed forms: at weights (1/2, 1/2) linear blending scales the ring's radius by
        // |cos(twist/2)|, so the area by cos²(twist/2); DLB of two rotations about one axis is the
        // rotation about it by the blended angle, so every vertex keeps its distance to the axis.
        const double c = std::cos(twist / 2);
        expect(std::fabs(la - c * c) <= 1e-12, "LBS middle area = cos^2(twist/2)", twist_deg);
        for (const vec3d& v : p.dqs)
            if (std::fabs(std::hypot(v.y, v.z) - (v.y == 0 && v.z == 0 ? 0 : radius)) > 1e-12)
                ++failures;
        expect(std::fabs(da - 1) <= 1e-12, "DQS middle area kept", twist_deg);
        // DLB of the identity and the twist θ with weights (1 - w, w) is the twist by
        // φ = 2 atan2(w sin(θ/2), 1 - w + w cos(θ/2)): each ring turned rigidly. The mesh of those
        // rings has the DQS volume; what it lacks of 1 is the triangulated mesh's own chord error
        // between rings turned against each other, not skinning.
        std::vector<vec3d> rigid_rings = m.points;
        for (std::size_t i = 0; i < rigid_rings.size(); ++i) {
            const double w = m.influences[i].weight[1];
            const double phi = 2 * std::atan2(w * std::sin(twist / 2), 1 - w + w * std::cos(twist / 2));
            const vec3d& v = m.points[i];
            rigid_rings[i] = {v.x, v.y * std::cos(phi) - v.z * std::sin(phi), v.y * std::sin(phi) + v.z * std::cos(phi)};
            if (length(p.dqs[i] - rigid_rings[i]) > 1e-12) ++failures;
        }
        expect(std::fabs(dv - volume(rigid_rings) / rest_volume) <= 1e-12, "DQS volume = the rigid rings' volume", twist_deg);
        expect(twist_deg == 0 ? std::fabs(lv - 1) <= 1e-12 : lv < dv, "LBS loses volume", twist_deg);
    }
    const posed p180 = pose(m, pi<double>);
    std::printf("\nAt 180 deg the linear blend pinches the middle ring to a point (area %.6f of the rest pose)\n"
                "and loses %.1f%% of the volume; the dual-quaternion blend keeps the area (%.12f) and the volume\n"
                "(%.6f; the 0.5%% it lacks is the triangulated mesh's chord error between turned rings,\n"
                "the same for the rings turned rigidly by the closed form): the candy wrapper is gone.\n",
                ring_area(p180.lbs, mid) / rest_area, 100 * (1 - volume(p180.lbs) / rest_volume),
                ring_area(p180.dqs, mid) / rest_area, volume(p180.dqs) / rest_volume);

    const char* file = "skinning.svg";
    std::FILE* f = std::fopen(file, "w");
    if (!f) {
        std::printf("FAIL: cannot write %s\n", file);
        return 1;
    }
    std::fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"560\" viewBox=\"0 0 760 560\" "
                    "font-family=\"sans-serif\">\n<rect width=\"760\" height=\"560\" fill=\"white\"/>\n");
    std::fprintf(f, "<text x=\"380\" y=\"26\" text-anchor=\"middle\" font-size=\"17\">hamilton: a cylinder twisted "
                    "180&#176; by two bones</text>\n");
    draw_mesh(f, p180.lbs, 190, 160, "#ff7f0e");
    draw_mesh(f, p180.dqs, 570, 160, "#1f77b4");
    std::fprintf(f, "<text x=\"190\" y=\"290\" text-anchor=\"middle\">linear blend skinning: the candy wrapper</text>\n"
                    "<text x=\"570\" y=\"290\" text-anchor=\"middle\">dual-quaternion blend: volume kept</text>\n");
    // The plot: middle-ring area ratio against the twist.
    const double x0 = 90, x1 = 700, y0 = 510, y1 = 330;
    std::fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#999\"/>\n", x0, y0, x1, y0);
    std::fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#999\"/>\n", x0, y0, x0, y1);
    for (int k = 0; k <= 4; ++k) {
        const double y = y0 + (y1 - y0) * k / 4;
        std::fprintf(f, "<text x=\"%g\" y=\"%.1f\" text-anchor=\"end\" font-size=\"11\">%.2f</text>\n", x0 - 6, y + 4, k / 4.0);
        const double x = x0 + (x1 - x0) * k / 4;
        std::fprintf(f, "<text x=\"%.1f\" y=\"%g\" text-anchor=\"middle\" font-size=\"11\">%d&#176;</text>\n", x, y0 + 16, 45 * k);
    }
    const std::vector<double>* curves[2] = {&lbs_curve, &dqs_curve};
    const char* colours[2] = {"#ff7f0e", "#1f77b4"};
    for (int c = 0; c < 2; ++c) {
        std::fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\" points=\"", colours[c]);
        for (std::size_t i = 0; i < curves[c]->size(); ++i)
            std::fprintf(f, "%.1f,%.1f ", x0 + (x1 - x0) * double(i) / double(curves[c]->size() - 1),
                         y0 + (y1 - y0) * (*curves[c])[i]);
        std::fprintf(f, "\"/>\n");
    }
    std::fprintf(f, "<text x=\"%g\" y=\"%g\" font-size=\"12\">middle-ring area / rest area against the twist</text>\n"
                    "<text x=\"%g\" y=\"%g\" font-size=\"12\" fill=\"#1f77b4\">dual quaternions: 1</text>\n"
                    "<text x=\"%g\" y=\"%g\" font-size=\"12\" fill=\"#ff7f0e\">linear blend: cos&#178;(twist/2)</text>\n</svg>\n",
                x0, y1 - 12, x1 - 200, y1 + 20, x1 - 200, y1 + 38);
    std::fclose(f);
    std::printf("\nwrote %s\n", file);
    return failures ? 1 : 0;
}
