#!/usr/bin/env bash
# The student's edit-to-picture cycle (target: at most 15 s on a 2-core machine): for each lesson,
# a change to its student.cpp (touched, so that it is compiled again) followed by
# ./scripts/lesson.sh NN -- build, checks, both pictures, the comparison and the trees -- timed
# from the command to its last line. Writes bench/results/lesson_cycle.csv and prints a table.
#   bench/lesson_cycle.sh [NN ...]      (default: every lesson)
set -uo pipefail
cd "$(dirname "$0")/.."
results=bench/results
mkdir -p "$results"
lessons=("$@")
[ ${#lessons[@]} -eq 0 ] && lessons=(01 02 03 04 05 06 07)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
./scripts/lesson.sh 01 --out "$out" >/dev/null 2>&1  # builds the programs once, outside the timing
echo "lesson,seconds,exit_code" > "$results/lesson_cycle.csv"
echo "edit-to-picture cycle (touch student.cpp; ./scripts/lesson.sh NN), load $(cut -d' ' -f1 /proc/loadavg)"
worst=0
for n in "${lessons[@]}"; do
  touch lessons/"$n"-*/student.cpp
  start=$(date +%s%N)
  ./scripts/lesson.sh "$n" --out "$out" >/dev/null 2>&1
  code=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  [ $ms -gt $worst ] && worst=$ms
  printf "  lesson %s  %5d ms  (exit %d)\n" "$n" "$ms" "$code"
  echo "$n,$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000))),$code" >> "$results/lesson_cycle.csv"
done
printf "  slowest: %d.%01d s (target: 15 s)\n" $((worst / 1000)) $(((worst % 1000) / 100))
