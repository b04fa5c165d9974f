#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Plots ns per point against N for every method, one panel per build (compiler and flags) and type,
# from the CSV files bench_rotate --csv writes.  Usage: plot.sh out.png|out.svg bench-O2.csv [...]
set -euo pipefail
out=$1; shift
[ $# -ge 1 ] || { echo "usage: $0 out.png|out.svg file.csv..." >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# The rotate-points table only (column 7 "points"; the operations table is in the summaries), and of
# it the methods measured at more than one N.
cat "$@" | grep -v '^build,' | awk -F, '$7=="points"' | awk -F, '{k=$1","$2","$3; c[k]++; l[NR]=$0; key[NR]=k} END {for (i=1;i<=NR;i++) if (c[key[i]]>1) print l[i]}' > "$tmp/all.csv"

case "$out" in
  *.svg) term="set terminal svg size 1400,2000 dynamic font 'sans,11'" ;;
  *)     term="set terminal pngcairo size 1400,2000 font 'sans,10'" ;;
esac
panels=$(awk -F, '{print $1","$2}' "$tmp/all.csv" | awk '!seen[$0]++')
npanels=$(echo "$panels" | wc -l)
cols=2; rows=$(( (npanels + cols - 1) / cols ))

{
  echo "$term"
  echo "set output '$out'"
  echo "set datafile separator ','"
  echo "set logscale xy 2"
  echo "set termoption noenhanced"
  echo "set xtics ('1 Ki' 1024, '64 Ki' 65536, '4 Mi' 4194304)"
  echo "set xrange [700:6000000]"
  echo "set xlabel 'N (points)'"
  echo "set ylabel 'ns per point (median)'"
  echo "set grid"
  echo "set key outside right top font ',8'"
  echo "set multiplot layout $rows,$cols title 'hamilton vs GLM: rotating N points ($(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2 | sed 's/^ //'))'"
  p=0
  while IFS=, read -r build type; do
    p=$((p + 1))
    echo "set title '$build, $type'"
    cmd="plot"
    m=0
    colors=('#1f77b4' '#d62728' '#2ca02c' '#ff7f0e' '#9467bd' '#8c564b' '#e377c2' '#7f7f7f' '#bcbd22' '#17becf' '#000000' '#aec7e8' '#98df8a')
    while IFS= read -r method; do
      m=$((m + 1))
      f="$tmp/p${p}_m${m}.dat"
      awk -F, -v b="$build" -v t="$type" -v me="$method" '$1==b && $2==t && $3==me {print $4","$5}' "$tmp/all.csv" | sort -t, -n -k1 > "$f"
      color=${colors[$(( (m - 1) % ${#colors[@]} ))]}
      dash=1; case "$method" in glm*) dash=2 ;; memcpy*|copy*) dash=3 ;; esac
      cmd="$cmd '$f' using 1:2 with linespoints lw 2 lc rgb '$color' dt $dash pt $m title '${method//\'/}',"
    done < <(awk -F, -v b="$build" -v t="$type" '$1==b && $2==t {print $3}' "$tmp/all.csv" | awk '!seen[$0]++')
    echo "${cmd%,}"
  done <<< "$panels"
  echo "unset multiplot"
} > "$tmp/plot.gp"
gnuplot "$tmp/plot.gp"
echo "wrote $out"
