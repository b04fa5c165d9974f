#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The operations table of one benchmark run as Markdown, every build side by side, each ratio against
# its goal: what the README's and docs/performance.md's tables are pasted from.
# Usage: report.sh DIR   (DIR holds the run's bench-BUILD.csv and summary-BUILD.txt files)
set -euo pipefail
dir=${1:?usage: $0 DIR}
builds="g++-O2 g++-O3-native clang-O2 clang-O3-native"
csvs=()
present=()
for b in $builds; do
  if [ -f "$dir/bench-$b.csv" ]; then csvs+=("$dir/bench-$b.csv"); present+=("$b"); fi
done
[ ${#csvs[@]} -ge 1 ] || { echo "no bench-*.csv in $dir" >&2; exit 2; }

echo "Machine and builds of this run (from each build's summary):"
echo
for b in "${present[@]}"; do
  s="$dir/summary-$b.txt"
  [ -f "$s" ] || continue
  cpu=$(sed -n 's/^CPU: *//p' "$s"); cc=$(sed -n 's/^compiler: *//p' "$s")
  fl=$(sed -n 's/^flags: *//p' "$s"); dt=$(sed -n 's/^date: *//p' "$s")
  echo "- \`$b\`: $cc, \`$fl\`, $cpu, $dt"
done

cat "${csvs[@]}" | grep -v '^build,' | awk -F, -v order="${present[*]}" '
  $7 == "points" && $3 != "glm q*v loop" {
    pk = $2 SUBSEP $3 SUBSEP $1
    if ($4 < 65536) p1[pk] = $6 + 0
    else if ($4 == 65536) p64[pk] = $6 + 0
    else pcp[pk] = $6 + 0
    if (!(($2 SUBSEP $3) in pseen)) { pseen[$2 SUBSEP $3] = 1; pm[$2, ++npm[$2]] = $3 }
  }
  $7 == "ops" {
    key = $2 SUBSEP $3 SUBSEP $1
    if ($4 < 65536) { r1[key] = $6 + 0; g1[key] = $9; ns1[key] = $5 + 0 }
    else if ($4 == 65536) { r64[key] = $6 + 0; g64[key] = $9 }
    else if ($4 > 65536) { cp[key] = $10 + 0; gcp[key] = $9; ns4[key] = $5 + 0 }
    if (!(($2 SUBSEP $3) in seen)) { seen[$2 SUBSEP $3] = 1; ops[$2, ++nops[$2]] = $3 }
  }
  function head(type, b, nb,    i) {
    printf "\n| %s |", type
    for (i = 1; i <= nb; i++) printf " %s |", b[i]
    printf "\n|---|"
    for (i = 1; i <= nb; i++) printf "---|"
    printf "\n"
  }
  function cell(v, goal, suffix) {
    s = sprintf("%.2f%s", v, suffix)
    if (goal == "missed") { s = "**" s "**"; missed++ } else if (goal == "met") met++
    return s
  }
  END {
    nb = split(order, b, " ")
    printf "\nRotating points: the speed-up over GLM'"'"'s q * v loop in the same binary at N = 1 Ki · 64 Ki · 4 Mi.\n"
    for (t = 1; t <= 2; t++) {
      type = t == 1 ? "float" : "double"
      if (!npm[type]) continue
      head(type, b, nb)
      for (o = 1; o <= npm[type]; o++) {
        m = pm[type, o]
        printf "| %s |", m
        for (i = 1; i <= nb; i++) {
          k = type SUBSEP m SUBSEP b[i]
          c = (k in p1) ? sprintf("%.2f", p1[k]) : "-"
          if (k in p64) c = c sprintf(" · %.2f", p64[k])
          if (k in pcp) c = c sprintf(" · %.2f", pcp[k])
          printf " %s |", c
        }
        printf "\n"
      }
    }
    printf "\nOther operations and the batch kernels against the plain GLM loop of the same work. Each cell:\n"
    printf "GLM time / hamilton time (above 1 = hamilton faster) at N = 1 Ki and 64 Ki, and for a batch\n"
    printf "kernel at 4 Mi its time against a memcpy of the same bytes (\"cp\", goal <= 1.2). A ratio in\n"
    printf "**bold** misses its goal (scalar operations: >= 1 at 1 Ki and 64 Ki; batch kernels at 1 Ki float:\n"
    printf ">= 3 at -O2 and >= 2 at -O3 -march=native; pairs SoA: >= 3 and >= 1.8).\n"
    for (t = 1; t <= 2; t++) {
      type = t == 1 ? "float" : "double"
      if (!nops[type]) continue
      head(type, b, nb)
      for (o = 1; o <= nops[type]; o++) {
        op = ops[type, o]
        printf "| %s |", op
        for (i = 1; i <= nb; i++) {
          k = type SUBSEP op SUBSEP b[i]
          c = ""
          if (k in r1) c = cell(r1[k], g1[k], "")
          if (k in r64) c = c " · " cell(r64[k], g64[k], "")
          if (k in cp && cp[k] > 0) c = c " · " cell(cp[k], gcp[k], " cp")
          printf " %s |", c
        }
        printf "\n"
      }
    }
    printf "\nGoals met: %d, missed: %d.\n", met, missed
    # Each missed 4 Mi cell: the 1 Ki time of the kernel (its data in L1) over the 4 Mi memcpy time,
    # next to its 4 Mi cp. At 1.2 or more the arithmetic alone misses the goal at any size (the
    # 4 Mi goal then waits on a faster kernel); below it, memory traffic loses the goal.
    n4 = 0
    for (t = 1; t <= 2; t++) {
      type = t == 1 ? "float" : "double"
      for (o = 1; o <= nops[type]; o++) {
        op = ops[type, o]
        for (i = 1; i <= nb; i++) {
          k = type SUBSEP op SUBSEP b[i]
          if ((k in cp) && cp[k] > 0 && gcp[k] == "missed" && (k in ns1)) {
            miss4[k] = sprintf("%.2f / %.2f cp", ns1[k] * cp[k] / ns4[k], cp[k])
            row4[type, op] = 1
            n4++
          }
        }
      }
    }
    if (!n4) exit
    printf "\nThe 4 Mi misses, compute-bound or memory-bound. Each cell: the kernel'"'"'s time at 1 Ki (in cache)\n"
    printf "over the 4 Mi memcpy'"'"'s time, then its 4 Mi cp. A first figure of 1.2 or more is a kernel whose\n"
    printf "arithmetic alone misses the goal (compute-bound); below 1.2, memory traffic loses it. \"-\": met.\n"
    for (t = 1; t <= 2; t++) {
      type = t == 1 ? "float" : "double"
      first = 1
      for (o = 1; o <= nops[type]; o++) {
        op = ops[type, o]
        if (!((type, op) in row4)) continue
        if (first) { head(type, b, nb); first = 0 }
        printf "| %s |", op
        for (i = 1; i <= nb; i++) {
          k = type SUBSEP op SUBSEP b[i]
          printf " %s |", (k in miss4) ? miss4[k] : "-"
        }
        printf "\n"
      }
    }
  }'
