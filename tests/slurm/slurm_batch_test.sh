#!/usr/bin/env bash
# scripts/slurm-batch on a real Slurm: a private single-node cluster on
# localhost (localhost_slurm.sh) runs a six-job suite of real `roboflow run`
# jobs as 3 shards. Shows that
#   1. a task killed mid-run leaves its unfinished jobs missing from the
#      merged result, and --wait exits 1 saying which shard died;
#   2. rerunning the same command runs only those jobs (the others are not
#      run again) and --wait exits 0;
#   3. the merged records equal a local `roboflow batch` of the same suite:
#      same job ids, same records apart from the measured wall time, and the
#      same traces byte for byte.
# Also: a second submission into a folder whose submission is still running
# is refused, and options that slurm-batch owns are refused.
#
# Usage: slurm_batch_test.sh ROBOFLOW_BINARY SOURCE_DIR
# Needs root and Debian's munge, slurmctld, slurmd, slurm-client. Every wait
# is bounded; on failure it prints the Slurm and job logs. The daemons and
# everything they ran are stopped on every exit.
set -euo pipefail
roboflow=$1
source_dir=$2
slurm_batch=$source_dir/scripts/slurm-batch
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=localhost_slurm.sh
source "$here/localhost_slurm.sh"

work=$(mktemp -d /tmp/roboflow-slurm-test.XXXXXX)
# munged wants the folders above its socket searchable by all.
chmod 755 "$work"
background=()
finish() {
  local status=$?
  local pid
  for pid in "${background[@]}"; do kill "$pid" 2> /dev/null || true; done
  if [ "$status" -ne 0 ]; then
    echo "===== FAILED (exit $status); logs follow"
    slurm_logs
    for file in "$work"/out/slurm/*.log "$work"/*.txt; do
      [ -f "$file" ] && echo "----- $file" && cat "$file"
    done
  fi
  slurm_down
  rm -rf "$work"
  exit "$status"
}
trap finish EXIT

fail() {
  echo "FAILED: $*" >&2
  exit 1
}
# check DESCRIPTION COMMAND...: COMMAND must succeed.
check() {
  local what=$1
  shift
  if "$@"; then echo "ok: $what"; else fail "$what"; fi
}
lines() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }
has_lines() { [ "$(lines "$1")" -ge "$2" ]; }

# The suite: zero_blocks (short) and one_block (a few seconds), seeds 0-2,
# as two entries so that zero_blocks comes first (within an entry scenarios
# are sorted). Shard K of 3 gets zero_blocks seed K-1 then one_block seed
# K-1, so a task has a job recorded and one running for seconds when it is
# killed.
mkdir -p "$work/suite"
cp -r "$source_dir/scenarios/blocks_in_box" "$work/suite/"
suite=$work/suite/small.suite.yaml
cat > "$suite" << 'EOF'
roboflow_suite: 1
name: small
entries:
  - program: blocks_in_box/blocks_in_box.flow.yaml
    scenarios: [blocks_in_box/zero_blocks.scenario.yaml]
    seeds: 3
  - program: blocks_in_box/blocks_in_box.flow.yaml
    scenarios: [blocks_in_box/one_block.scenario.yaml]
    seeds: 3
EOF
export LP_NUM_THREADS=1

# The reference: the same suite run locally, and the baseline of the
# Slurm runs.
local_started=$SECONDS
"$roboflow" batch "$suite" --out "$work/local" --jobs 2 --no-images 2> "$work/local.txt" \
  || fail "local roboflow batch failed: $(cat "$work/local.txt")"
local_seconds=$((SECONDS - local_started))

slurm_up "$work/slurm"
started=$SECONDS

# Options slurm-batch owns.
status=0
"$slurm_batch" "$suite" "$work/out" --array=1-2 --roboflow "$roboflow" 2> "$work/refused.txt" || status=$?
check "--array is refused (exit 2)" [ "$status" -eq 2 ]
check "... saying why" grep -qF -- "--array=1-2: slurm-batch sets it itself (use --shards N, --wait)" "$work/refused.txt"

# First submission: wait for it in the background, kill task 2 of the
# array once it has recorded its first job.
run=(timeout 600 "$slurm_batch" "$suite" "$work/out" --shards 3 --no-images --baseline "$work/local"
  --roboflow "$roboflow" --wait)
"${run[@]}" > "$work/first.txt" 2> "$work/first-err.txt" &
first=$!
background+=("$first")
wait_until 60 "slurm-batch printed the array job" grep -q '^array job: ' "$work/first.txt"
array_job=$(sed -n 's/^array job: \([0-9]*\) .*/\1/p' "$work/first.txt")
merge_job=$(sed -n 's/^merge job: \([0-9]*\) .*/\1/p' "$work/first.txt")
check "the merge job waits for the array (afterany)" \
  grep -q "Dependency=afterany:${array_job}_\*" <(scontrol show job "$merge_job")

status=0
"$slurm_batch" "$suite" "$work/out" --shards 3 --roboflow "$roboflow" > /dev/null 2> "$work/busy.txt" || status=$?
check "a second submission while the first runs is refused (exit 2)" [ "$status" -eq 2 ]
check "... naming the running jobs" grep -qF \
  "the previous submission into $work/out (array job $array_job, merge job $merge_job) is still queued or running" \
  "$work/busy.txt"

shard2=$work/out/shards/2-of-3
wait_until 300 "shard 2 recorded its first job" has_lines "$shard2/results.jsonl" 1
scancel "${array_job}_2"
echo "cancelled task ${array_job}_2 with $(lines "$shard2/results.jsonl") of 2 jobs recorded"
status=0
wait "$first" || status=$?
background=()
cat "$work/first.txt" "$work/first-err.txt"
killed_recorded=$(lines "$shard2/results.jsonl")
check "task 2 was killed mid-run: 1 of its 2 jobs recorded" [ "$killed_recorded" -eq 1 ]
check "--wait exits 1 when a shard died" [ "$status" -eq 1 ]
check "... and says which" grep -qF "slurm-batch: shard 2 of 3: the task ended without an exit status" \
  "$work/first-err.txt"
check "the merged result lacks exactly the killed job" [ "$(lines "$work/out/merged/results.jsonl")" -eq 5 ]
check "... and lists it as missing" [ "$(grep -c '^missing: ' "$work/out/merge.txt")" -eq 1 ]
check "merge.txt counts it" grep -qF "merge: 6 jobs, 5 recorded, 1 missing" "$work/out/merge.txt"
first_seconds=$((SECONDS - started))
cp "$work/out/shards/1-of-3/results.jsonl" "$work/shard1-before.jsonl"
cp "$work/out/shards/3-of-3/results.jsonl" "$work/shard3-before.jsonl"
cp "$shard2/results.jsonl" "$work/shard2-before.jsonl"

# Rerun: the same command resumes.
rerun_started=$SECONDS
status=0
"${run[@]}" > "$work/second.txt" 2> "$work/second-err.txt" || status=$?
cat "$work/second.txt" "$work/second-err.txt"
rerun_seconds=$((SECONDS - rerun_started))
check "the rerun's --wait exits 0" [ "$status" -eq 0 ]
check "the verdict file says 0" [ "$(head -n 1 "$work/out/verdict")" = 0 ]
second_array=$(sed -n 's/^array job: \([0-9]*\) .*/\1/p' "$work/second.txt")
log() { echo "$work/out/slurm/shard-$1.$second_array.log"; }
check "shard 1 ran nothing again" grep -qF "(0 run now, 2 done before, 0 recovered)" "$(log 1)"
check "shard 3 ran nothing again" grep -qF "(0 run now, 2 done before, 0 recovered)" "$(log 3)"
check "shard 2 ran only its unfinished job" grep -qE "\((1 run now, 1 done before, 0|0 run now, 1 done before, 1) recovered\)" "$(log 2)"
check "shard 1's results.jsonl is untouched" cmp -s "$work/shard1-before.jsonl" "$work/out/shards/1-of-3/results.jsonl"
check "shard 3's results.jsonl is untouched" cmp -s "$work/shard3-before.jsonl" "$work/out/shards/3-of-3/results.jsonl"
check "shard 2 kept its first record" [ "$(head -n 1 "$shard2/results.jsonl")" = "$(cat "$work/shard2-before.jsonl")" ]
check "... and added the other" [ "$(lines "$shard2/results.jsonl")" -eq 2 ]
check "the merge is complete" grep -qF "merge: 6 jobs, 6 recorded, 0 missing" "$work/out/merge.txt"
check "the report is there" test -s "$work/out/merged/report.html"
check "nothing changed against the baseline" grep -qF "6 jobs: 0 regressed, 0 improved, 0 changed, 6 unchanged" \
  "$work/out/compare.txt"

# A record apart from what is measured: wall_time (and max_rss_mb, should a
# record carry it) and when and where the worker started (started, host),
# one line per job, sorted by job id (each line starts with it).
records() {
  sed -E 's/"(wall_time|max_rss_mb)":[-0-9.eE+]+,//g; s/,"(started|host)":"[^"]*"//g' "$1/results.jsonl" | sort
}
ids() { records "$1" | cut -c 9-20; }
check "same job ids as the local batch" diff <(ids "$work/local") <(ids "$work/out/merged")
check "six of them" [ "$(ids "$work/out/merged" | wc -l)" -eq 6 ]
check "same records apart from the wall time" diff <(records "$work/local") <(records "$work/out/merged")
for id in $(ids "$work/local"); do
  check "job $id: same trace" cmp -s "$work/local/jobs/$id/trace.jsonl" "$work/out/merged/jobs/$id/trace.jsonl"
done

# A regression against the baseline: every real worker crashes
# (ROBOFLOW_TEST_FAULT, which sbatch passes on to the tasks).
status=0
ROBOFLOW_TEST_FAULT=crash timeout 600 "$slurm_batch" "$suite" "$work/crashed" --shards 2 --no-images \
  --baseline "$work/local" --roboflow "$roboflow" --wait > "$work/crashed.txt" 2> "$work/crashed-err.txt" || status=$?
cat "$work/crashed.txt" "$work/crashed-err.txt"
check "--wait exits 1 on a regression" [ "$status" -eq 1 ]
check "... and says so" grep -qF "slurm-batch: compare: a job regressed against $work/local" "$work/crashed-err.txt"
check "compare.txt lists the regressions" grep -qF "6 jobs: 6 regressed" "$work/crashed/compare.txt"
check "... status ok -> crash" grep -qF "status ok -> crash" "$work/crashed/compare.txt"

echo "figures: first submission (task 2 killed) ${first_seconds} s, rerun ${rerun_seconds} s," \
  "local batch --jobs 2 ${local_seconds} s, on $(nproc) CPUs"
echo "slurm_batch_test: all checks passed"
