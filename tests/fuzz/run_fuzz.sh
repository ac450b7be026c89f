#!/usr/bin/env bash
# run_fuzz.sh FUZZER CORPUS WORK SECONDS: fuzzes for SECONDS from a copy of CORPUS in WORK, on
# one process, with a memory cap, a per-input time cap and leak detection; exit status non-zero
# on any finding (the reproducer is left in WORK, named crash-*, leak-*, timeout-* or oom-*).
set -euo pipefail
fuzzer="$1" corpus="$2" work="$3" seconds="$4"
rm -rf "$work"
mkdir -p "$work/corpus"
cp "$corpus"/* "$work/corpus/"
cd "$work"
exec "$fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
  -print_final_stats=1 corpus
