#!/usr/bin/env bash
# Submits a gur certify campaign to Slurm: an array job of M shards, each
# `gur certify --shard auto` writing its JSON report, and a merge job that
# depends on it (--dependency=afterok) and writes the report of the whole
# campaign. docs/certification.md §7.4.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: scripts/certify-slurm.sh [options] [-- gur-certify-options...]

Submits `gur certify --cases N --seed S` to Slurm as an array job of M tasks
(task K runs `gur certify --shard auto`, the cases with index = K mod M, and
writes OUT/shard-K.json) and a merge job that starts when every task has
succeeded (sbatch --dependency=afterok) and runs `gur certify --merge` on
the M reports: OUT/report.txt (the text report), OUT/report.json. The merged
report equals a one-process run's but for the timing.

  --cases N         cases of the campaign (default 1000000)
  --seed S          seed of the campaign (default 1)
  --shards M        array tasks (default 16)
  --jobs J          threads per task: sbatch --cpus-per-task=J, gur --jobs J
                    (default 1)
  --partition P     Slurm partition of both jobs (default: the cluster's)
  --time T          time limit of each array task, sbatch --time (default:
                    the partition's)
  --out DIR         output directory, on a file system the nodes share
                    (default ./certify-SEED-N); it holds the two batch
                    scripts, logs/, failures/ (reproducers), the reports
  --gur PATH        the gur program, as the nodes see it (default: gur on
                    PATH, made absolute)
  --sbatch-arg ARG  one more sbatch option for both jobs (repeatable), e.g.
                    --sbatch-arg=--account=proj --sbatch-arg=--qos=long
  --wait            wait for the merge job and exit with its exit code (0:
                    no violation, no soundness failure; 1: some)
  --dry-run         write the batch scripts and print the sbatch commands,
                    submit nothing
  -h, --help        this text
Options after -- go to every task's gur certify (e.g. -- --slices 0
--partitions 0 --bits 160).

A task whose gur certify found violations (exit 1) has still written its
report and exits 0, so that the merge runs; the verdict is the merge job's
exit code and OUT/report.txt. A task that could not run (exit 2, a crash, a
timeout) fails: the merge job is then cancelled (--kill-on-invalid-dep) and
the task's log is OUT/logs/shard-K.log.
EOF
}

die() {
  echo "certify-slurm.sh: $*" >&2
  exit 2
}

cases=1000000
seed=1
shards=16
jobs=1
partition=
time_limit=
out=
gur=
wait=0
dry=0
sbatch_args=()
gur_args=()

need() { [[ $# -ge 2 && -n $2 ]] || die "$1 needs a value (see --help)"; }
whole() { [[ $2 =~ ^[0-9]+$ ]] || die "$1 expects a whole number, got '$2'"; }

while [[ $# -gt 0 ]]; do
  case $1 in
    -h | --help) usage; exit 0 ;;
    --cases) need "$@"; whole "$1" "$2"; cases=$2; shift 2 ;;
    --seed) need "$@"; whole "$1" "$2"; seed=$2; shift 2 ;;
    --shards) need "$@"; whole "$1" "$2"; shards=$2; shift 2 ;;
    --jobs) need "$@"; whole "$1" "$2"; jobs=$2; shift 2 ;;
    --partition) need "$@"; partition=$2; shift 2 ;;
    --time) need "$@"; time_limit=$2; shift 2 ;;
    --out) need "$@"; out=$2; shift 2 ;;
    --gur) need "$@"; gur=$2; shift 2 ;;
    --sbatch-arg) need "$@"; sbatch_args+=("$2"); shift 2 ;;
    --sbatch-arg=*) sbatch_args+=("${1#--sbatch-arg=}"); shift ;;
    --wait) wait=1; shift ;;
    --dry-run) dry=1; shift ;;
    --) shift; gur_args=("$@"); break ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done

((shards >= 1 && shards <= 1048576)) || die "--shards must be in [1, 1048576], got $shards"
((jobs >= 1 && jobs <= 4096)) || die "--jobs must be in [1, 4096], got $jobs"
if [[ -z $gur ]]; then
  gur=$(command -v gur) || die "no gur on PATH: give --gur PATH"
fi
[[ -x $gur ]] || die "--gur: '$gur' is not an executable file"
gur=$(realpath "$gur")
[[ -n $out ]] || out="certify-$seed-$cases"
mkdir -p "$out/logs" "$out/failures" || die "--out: cannot create '$out'"
out=$(realpath "$out")
if ((!dry)); then
  command -v sbatch >/dev/null || die "no sbatch on PATH (is this a Slurm login node?)"
fi
# A mistake in the options shows here, before anything is queued.
"$gur" certify --help >/dev/null || die "'$gur certify --help' failed"

q() { printf '%q ' "$@"; }
q1() { printf '%q' "$1"; }

# The array task: K from the environment (--shard auto), its report, and
# exit 0 on exit 1 (the report holds the violations; the merge shows them).
cat >"$out/certify-shard.sh" <<EOF
#!/usr/bin/env bash
# One shard of a gur certify campaign (written by scripts/certify-slurm.sh).
set -u
status=0
$(q "$gur" certify --cases "$cases" --seed "$seed" --shard auto --jobs "$jobs" \
  --out "$out/failures" --progress-interval 60 "${gur_args[@]}") \\
  --report $(q1 "$out")/shard-\${SLURM_ARRAY_TASK_ID}.json || status=\$?
if [[ \$status -eq 1 ]]; then
  echo "certify-shard.sh: shard \${SLURM_ARRAY_TASK_ID} found violations; see the merged report" >&2
  exit 0
fi
exit \$status
EOF

reports=()
for ((k = 0; k < shards; ++k)); do reports+=("$out/shard-$k.json"); done
cat >"$out/certify-merge.sh" <<EOF
#!/usr/bin/env bash
# The merge of a gur certify campaign's shards (written by scripts/certify-slurm.sh).
set -u
$(q "$gur" certify --merge "${reports[@]}" --report "$out/report.json") >$(q1 "$out/report.txt")
status=\$?
cat $(q1 "$out/report.txt")
exit \$status
EOF
chmod +x "$out/certify-shard.sh" "$out/certify-merge.sh"

common=(--parsable "${sbatch_args[@]}")
[[ -n $partition ]] && common+=(--partition="$partition")
array=(sbatch "${common[@]}" --job-name=gur-certify --array=0-$((shards - 1))
  --cpus-per-task="$jobs" --output="$out/logs/shard-%a.log")
[[ -n $time_limit ]] && array+=(--time="$time_limit")
array+=("$out/certify-shard.sh")
merge_cmd() {
  local m=(sbatch "${common[@]}" --job-name=gur-certify-merge --dependency="afterok:$1"
    --kill-on-invalid-dep=yes --output="$out/logs/merge.log")
  ((wait)) && m+=(--wait)
  m+=("$out/certify-merge.sh")
  printf '%s\n' "${m[@]}"
}

if ((dry)); then
  q "${array[@]}"; echo
  mapfile -t m < <(merge_cmd ARRAY_JOB_ID)
  q "${m[@]}"; echo
  exit 0
fi

array_id=$("${array[@]}") || die "sbatch of the array job failed"
array_id=${array_id%%;*}
echo "certify-slurm.sh: array job $array_id: $shards shards of $cases cases (seed $seed), logs in $out/logs"
mapfile -t m < <(merge_cmd "$array_id")
if ((wait)); then
  echo "certify-slurm.sh: merge job after $array_id; waiting for it"
  status=0
  "${m[@]}" >/dev/null || status=$?
  echo "certify-slurm.sh: merge job done (exit $status): $out/report.txt"
  [[ -f $out/report.txt ]] && cat "$out/report.txt"
  exit "$status"
fi
merge_id=$("${m[@]}") || die "sbatch of the merge job failed (the array job $array_id is queued)"
merge_id=${merge_id%%;*}
echo "certify-slurm.sh: merge job $merge_id after $array_id: $out/report.txt"
