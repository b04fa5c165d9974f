#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Include cost: the best of N runs of `-fsyntax-only -std=c++17` on a translation unit that includes
# only <hamilton/hamilton.hpp>, against one that includes GLM's <glm/glm.hpp> and
# <glm/gtc/quaternion.hpp>, with each compiler, at baseline and with -march=native. Prints a
# markdown table (seconds). The opt-in headers are timed too, for reference.
#
#   bench/include_cost.sh [N]        N runs per cell, best kept (default 9; at least 1)
#   CXXS="g++ clang++-19" bench/include_cost.sh
#
# A measurement, not a test: the numbers depend on the machine and on what else runs on it.
set -euo pipefail

runs=${1:-9}
compilers=${CXXS:-"g++ clang++"}
include_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../include" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

printf '#include <hamilton/hamilton.hpp>\n' > "$work/hamilton.cpp"
printf '#include <glm/glm.hpp>\n#include <glm/gtc/quaternion.hpp>\n' > "$work/glm.cpp"
printf '#include <hamilton/hamilton.hpp>\n#include <hamilton/iostream.hpp>\n#include <hamilton/random.hpp>\n' \
    > "$work/optin.cpp"

# best_seconds CXX FLAGS FILE: the fastest of $runs compilations, in seconds with 3 decimals.
best_seconds() {
    local cxx=$1 flags=$2 file=$3 best=0 start elapsed i
    for ((i = 0; i < runs; ++i)); do
        start=$(date +%s%N)
        # shellcheck disable=SC2086
        "$cxx" -std=c++17 -fsyntax-only $flags -I"$include_dir" "$file"
        elapsed=$(($(date +%s%N) - start))
        if ((i == 0 || elapsed < best)); then best=$elapsed; fi
    done
    printf '%d.%03d' $((best / 1000000000)) $((best / 1000000 % 1000))
}

echo "| compiler | flags | hamilton.hpp | glm.hpp + gtc/quaternion.hpp | hamilton / GLM | hamilton.hpp + iostream.hpp + random.hpp |"
echo "|---|---|---|---|---|---|"
for cxx in $compilers; do
    version=$("$cxx" --version | head -n 1)
    for flags in "" "-march=native"; do
        h=$(best_seconds "$cxx" "$flags" "$work/hamilton.cpp")
        g=$(best_seconds "$cxx" "$flags" "$work/glm.cpp")
        o=$(best_seconds "$cxx" "$flags" "$work/optin.cpp")
        ratio=$(awk -v h="$h" -v g="$g" 'BEGIN { printf "%.2f", h / g }')
        echo "| $version | ${flags:-(none)} | $h s | $g s | $ratio | $o s |"
    done
done
echo
echo "Best of $runs runs each, -fsyntax-only -std=c++17; $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average $(cut -d' ' -f1-3 /proc/loadavg)."
