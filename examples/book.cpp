// SPDX-License-Identifier: MIT
// Penrose's book experiment (source document, section 3): three 90° turns about x, y and z in one
// order and in the reverse order end differently. The document says "clockwise" in two senses, so the
// program does both, prints the book after every turn beside the document's description, and shows
// which reading reproduces the outcomes the document reports. Exits non-zero if a state is wrong.
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <cstdio>
#include <string>

using namespace hamilton;

namespace {


// Global axes as in the document: x toward you, y to your right, z up (right-handed).
enum dir { toward_you, away, right, left, up, down, none };
const char* const dir_name[] = {"toward you", "away", "right", "left", "up", "down", "oblique"};

/// The global direction a unit vector points along, or `none` if it is not an axis direction.
dir name_of(const vec3d& v) {
    const vec3d axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int n = 0; n < 6; ++n)
        if (length(v - axes[n]) < 1e-12) return static_cast<dir>(n);
    return none;
}

/// Where the book's parts point. Local z runs from the back cover to the front cover, local y along
/// a line of text, local x from the top of a page to its bottom: so the top is local -x and the
/// spine (on the left of a closed book lying face up) is local -y.
struct book {
    dir front, top, spine;
};
book state(const quatd& q) {
    return {name_of(rotate(q, vec3d{0, 0, 1})), name_of(rotate(q, vec3d{-1, 0, 0})),
            name_of(rotate(q, vec3d{0, -1, 0}))};
}
std::string describe(const book& b) {
    return std::string("front cover ") + dir_name[b.front] + ", top " + dir_name[b.top] + ", spine " +
           dir_name[b.spine];
}
/// The outcome in the document's words: upright or upside down, and which cover faces you.
std::string outcome(const book& b) {
    const std::string pose = b.top == up ? "upright" : b.top == down ? "upside down" : "top " + std::string(dir_name[b.top]);
    const std::string cover = b.front == toward_you ? "front cover facing you"
                              : b.front == away     ? "back cover facing you"
                                                    : "front cover " + std::string(dir_name[b.front]);
    return pose + ", " + cover;
}

/// One statement of the document about the book after a turn: a part and where it points.
struct claim {
    const char* words;
    dir front, top, spine;  // `none` = the document says nothing about that part
};
bool agrees(const book& b, const claim& c) {
    return (c.front == none || c.front == b.front) && (c.top == none || c.top == b.top) &&
           (c.spine == none || c.spine == b.spine);
}

struct turn_order {
    const char* name;
    int axis[3];       // 0 = x, 1 = y, 2 = z, in the order the turns are made
    claim said[3];     // the document's description after each turn
};

const turn_order orders[2] = {
    {"x, then y, then z", {0, 1, 2},
     {{"resting on its spine", none, none, down},
      {"upside down, with the spine facing you", none, down, toward_you},
      {"upside down, back cover facing you", away, down, none}}},
    {"z, then y, then x", {2, 1, 0},
     {{"front cover facing the ceiling, top to the left", up, left, none},
      {"spine up, back cover facing you, top to the left", away, left, up},
      {"upright, back cover facing you", away, up, none}}},
};

/// Turns the book by three quarter turns, sign[n] * 90° about the n-th axis of the order, and returns
/// the state after each turn.
struct run {
    book after[3];
};
run turn(const turn_order& o, const int sign[3]) {
    run r{};
    quatd q{};
    for (int n = 0; n < 3; ++n) {
        const vec3d axis{double(o.axis[n] == 0), double(o.axis[n] == 1), double(o.axis[n] == 2)};
        q = from_axis_angle(axis, sign[n] * pi<double> / 2) * q;  // the new turn acts after the earlier ones
        r.after[n] = state(q);
    }
    return r;
}

}  // namespace

int main() {
    int failures = 0;
    const book start = state(quatd{});
    if (start.front != up || start.top != away || start.spine != left) ++failures;
    std::printf(
        "Penrose's book (section 3). Axes: x toward you, y to your right, z up. The closed book lies\n"
        "face up; its local z runs back cover -> front cover, local y along a line of text, local x from\n"
        "the top of a page to its bottom (the document says +z for that one; it must be +x).\n"
        "The document says \"clockwise\" in two senses:\n"
        "  A = -90 deg by the right-hand rule: clockwise seen from the positive axis looking at the origin\n"
        "      (step 3: \"as a person standing to the right of the book looking at it would see it\");\n"
        "  B = +90 deg: section 2 calls the right-hand turn about z (x toward y) \"clockwise\".\n"
        "Start: %s.\n",
        describe(start).c_str());

    const int sense_a[3] = {-1, -1, -1}, sense_b[3] = {1, 1, 1}, mixed[3] = {1, -1, -1};
    run a[2], b[2], m[2];
    for (int o = 0; o < 2; ++o) {
        a[o] = turn(orders[o], sense_a);
        b[o] = turn(orders[o], sense_b);
        m[o] = turn(orders[o], mixed);
        std::printf("\nTurns about the fixed axes %s:\n", orders[o].name);
        const char* axis_name = "xyz";
        for (int n = 0; n < 3; ++n) {
            const claim& c = orders[o].said[n];
            std::printf("  after %c  document: %s\n", axis_name[orders[o].axis[n]], c.words);
            std::printf("           A: %-50s %s\n", describe(a[o].after[n]).c_str(),
                        agrees(a[o].after[n], c) ? "agrees" : "differs");
            std::printf("           B: %-50s %s\n", describe(b[o].after[n]).c_str(),
                        agrees(b[o].after[n], c) ? "agrees" : "differs");
            // Every state must be an axis-aligned book; the mixed reading must agree at every step.
            for (const book* s : {&a[o].after[n], &b[o].after[n], &m[o].after[n]})
                if (s->front == none || s->top == none || s->spine == none) ++failures;
            if (!agrees(m[o].after[n], c)) ++failures;
        }
    }

    std::printf("\nOutcomes:   after x, y, z                          after z, y, x\n");
    std::printf("  document  %-38s %s\n", orders[0].said[2].words, orders[1].said[2].words);
    const run* const readings[3] = {a, b, m};
    const char* const reading_name[3] = {"A", "B", "B, A, A"};
    for (int r = 0; r < 3; ++r)
        std::printf("  %-9s %-38s %s\n", reading_name[r], outcome(readings[r][0].after[2]).c_str(),
                    outcome(readings[r][1].after[2]).c_str());

    // Which choices of a sense per turn reproduce every state the document describes, in both orders?
    int matching = 0, mixed_matches = 0;
    for (int bits = 0; bits < 8; ++bits) {
        const int sign[3] = {bits & 1 ? -1 : 1, bits & 2 ? -1 : 1, bits & 4 ? -1 : 1};
        bool all = true;
        for (int o = 0; o < 2; ++o) {
            const run r = turn(orders[o], sign);
            for (int n = 0; n < 3; ++n) all = all && agrees(r.after[n], orders[o].said[n]);
        }
        matching += all ? 1 : 0;
        mixed_matches += all && bits == 6 ? 1 : 0;  // bits 6: +90, -90, -90
    }
    if (matching != 1 || mixed_matches != 1) ++failures;
    std::printf(
        "Neither sense alone gives the document's outcomes. Of the 8 ways to pick a sense per turn, only\n"
        "B, A, A gives them, with every state the document describes on the way: the document turns\n"
        "+90 deg first and -90 deg after. In every reading the two orders end differently: turns about\n"
        "the axes do not commute.\n");

    // The worked-out outcomes (by hand: R_x(90) takes y to z, R_y(90) z to x, R_z(90) x to y).
    const book want_a[2] = {{toward_you, down, right}, {away, down, left}};
    const book want_b[2] = {{toward_you, up, left}, {toward_you, down, right}};
    for (int o = 0; o < 2; ++o) {
        const book &ga = a[o].after[2], &gb = b[o].after[2];
        if (ga.front != want_a[o].front || ga.top != want_a[o].top || ga.spine != want_a[o].spine) ++failures;
        if (gb.front != want_b[o].front || gb.top != want_b[o].top || gb.spine != want_b[o].spine) ++failures;
    }
    for (const run* r : {a, b, m}) {
        const book &x = r[0].after[2], &z = r[1].after[2];
        if (x.front == z.front && x.top == z.top) ++failures;  // the orders must end differently
    }
    std::printf("%s\n", failures == 0 ? "All states check." : "SOME STATES ARE WRONG.");
    return failures;
}
