#!/usr/bin/env bash
# Runs libFuzzer harnesses one after another (never two at once), each on a working copy of its
# seed corpus, and prints one line per harness: executions, corpus size, findings.
#   run_fuzzers.sh FUZZ_BUILD_DIR SEED_CORPUS_DIR WORK_DIR SECONDS_EACH [HARNESS...]
# SECONDS_EACH = 0: replay the seed corpus only (-runs=0), as CI does first.
# Exit 1 when a harness found a crash (its input is kept under WORK_DIR/HARNESS/), 3 when the
# harness itself could not run.
set -uo pipefail
mkdir -p "$3"
build=$(realpath "$1") seeds=$(realpath "$2") work=$(realpath "$3") seconds=$4
shift 4
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(codec cycle_record scenario sequence suite campaign elf decoder dem)
status=0
for h in "${harnesses[@]}"; do
  exe=$build/fuzz_$h
  [ -x "$exe" ] || { echo "run_fuzzers: $exe is not built" >&2; exit 3; }
  dir=$work/$h
  mkdir -p "$dir/corpus"
  cp -n "$seeds/$h"/* "$dir/corpus/" 2>/dev/null || true
  if [ "$seconds" = 0 ]; then
    args=(-runs=0 "$dir/corpus")
  else
    args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 "$dir/corpus")
  fi
  (cd "$dir" && "$exe" -artifact_prefix="$dir/" "${args[@]}") > "$dir/log.txt" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log.txt" | tail -1)
  [ -n "$execs" ] || execs=$(grep -o 'Done [0-9]* runs' "$dir/log.txt" | tail -1 | awk '{print $2}')
  found=$(ls "$dir" | grep -cE '^(crash|leak|timeout|oom)-' || true)
  echo "$h: exit $rc, ${execs:-?} executions, $(ls "$dir/corpus" | wc -l) corpus inputs, $found findings"
  if [ $rc -ne 0 ] || [ "$found" -gt 0 ]; then
    status=1
    grep -m5 -E 'ERROR|SUMMARY|terminate|what\(\)' "$dir/log.txt" | sed "s/^/  $h: /"
  fi
done
exit $status
