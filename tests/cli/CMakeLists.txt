# Tests of the gur program: exit codes, messages and output contracts.
# gur_cli_test(<name> EXIT <n> [STDOUT re] [STDERR re] [STDOUT_NOT re] [STDIN file] ARGS ...)
# (Regexes avoid double quotes, which do not survive CTest's quoting, and
# unbalanced square brackets, which stop CMake from splitting the argument
# list: match such characters with '.'.)
function(gur_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDOUT;STDERR;STDOUT_NOT;STDERR_NOT;STDIN" "ARGS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:gur>;${T_ARGS}")
  set(defs -DCMD=${cmd} -DEXIT=${T_EXIT})
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT_MATCH=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR_MATCH=${T_STDERR}")
  endif()
  if(DEFINED T_STDOUT_NOT)
    list(APPEND defs "-DSTDOUT_NOT=${T_STDOUT_NOT}")
  endif()
  if(DEFINED T_STDERR_NOT)
    list(APPEND defs "-DSTDERR_NOT=${T_STDERR_NOT}")
  endif()
  if(DEFINED T_STDIN)
    list(APPEND defs "-DSTDIN_FILE=${T_STDIN}")
  endif()
  add_test(NAME "gur_cli: ${name}"
           COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties("gur_cli: ${name}" PROPERTIES LABELS cli)
endfunction()

set(example ${PROJECT_SOURCE_DIR}/examples/peg-in-hole.json)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)

gur_cli_test("no command is a usage error" EXIT 2 STDERR "subcommand" ARGS)
gur_cli_test("--help lists the commands" EXIT 0 STDOUT "validate.*describe" ARGS --help)
gur_cli_test("--version" EXIT 0 STDOUT "gur 0\\.1" ARGS --version)
gur_cli_test("unknown option is a usage error" EXIT 2 ARGS describe --no-such-option)

# validate
gur_cli_test("validate --help" EXIT 0 STDOUT "--strict" ARGS validate --help)
gur_cli_test("validate accepts the example" EXIT 0 STDOUT "valid.*64 basic contacts" ARGS validate ${example})
gur_cli_test("validate reads standard input" EXIT 0 STDOUT "<stdin>: valid" STDIN ${example} ARGS validate -)
gur_cli_test("validate names the path of a bad number" EXIT 2
  STDERR "static\\[0\\]\\.vertices\\[3\\]\\[1\\]: expected a finite number, got .abc."
  ARGS validate ${data}/bad-number.json)
gur_cli_test("validate reports a clockwise polygon" EXIT 2 STDERR "moving.*clockwise.*reverse"
  ARGS validate ${data}/clockwise.json)
gur_cli_test("validate reports a missing file" EXIT 2 STDERR "no-such-file.json"
  ARGS validate ${data}/no-such-file.json)
gur_cli_test("validate --json reports diagnostics" EXIT 2
  STDOUT ".valid.: false.*.path.: .static\\[0\\]\\.vertices\\[3\\]\\[1\\]."
  ARGS validate --json ${data}/bad-number.json)
gur_cli_test("validate: a warning alone keeps exit 0" EXIT 0 STDOUT "warning: .*orientation_unbounded|warning: .*2 ?[*·]? ?eps|warning"
  ARGS validate ${data}/short-edge.json)
gur_cli_test("validate --strict fails on a warning" EXIT 2 ARGS validate --strict ${data}/short-edge.json)

# describe
gur_cli_test("describe --help" EXIT 0 STDOUT "FILE" ARGS describe --help)
gur_cli_test("describe uses the built-in peg-in-hole" EXIT 0
  STDOUT "peg-in-hole.*built-in.*basic contacts: 64 \\(32 type-A, 32 type-B\\).*B:A\\.v0-B0\\.e3"
  ARGS describe)
gur_cli_test("describe a file" EXIT 0 STDOUT "from .*peg-in-hole\\.json" ARGS describe ${example})
gur_cli_test("describe --json" EXIT 0
  STDOUT ".name.: .peg-in-hole.,.*.units.: .mm.*.label.: .A:A\\.e0-B0\\.v0."
  ARGS describe --json)
gur_cli_test("describe rejects an invalid file" EXIT 2 STDERR "clockwise" ARGS describe ${data}/clockwise.json)

# eval
set(query ${data}/estimate-query.json)
gur_cli_test("eval --help" EXIT 0 STDOUT "standard input" ARGS eval --help)
gur_cli_test("eval answers an estimate query" EXIT 0
  STDOUT ".contact.: .B:A\\.v0-B0\\.e5.*.beta_max.: 0\\.0066.*.steps.*.status.: .ok.*.beta_range.*.beta_e.*.vertex_estimate.*.vertex_radius.*.vertex_estimate_T.*.edge.*.psi.*.d_f.*.status.: .inconsistent_vertex."
  STDIN ${query} ARGS eval)
gur_cli_test("eval --input reads a file, --indent -1 writes one line" EXIT 0
  STDOUT "^[{][^\n]*[}]\n$" ARGS eval --input ${query} --indent -1)
gur_cli_test("eval names the path of a bad observation" EXIT 2
  STDOUT ".error.:[{].path.:.estimate\\.observations\\[0\\]\\[2\\]..*finite number"
  STDIN ${data}/estimate-bad.json ARGS eval --indent -1)
gur_cli_test("eval refuses malformed JSON with exit 2" EXIT 2 STDOUT ".error.*line 1"
  STDIN ${data}/observations.csv ARGS eval)
gur_cli_test("eval refuses a task error at its path" EXIT 2
  STDOUT ".path.: .task\\.static\\[0\\]\\.vertices\\[3\\]\\[1\\]."
  STDIN ${data}/estimate-bad-task.json ARGS eval)
gur_cli_test("eval explains that a task file is not a query" EXIT 2 STDOUT "task file.*wrap"
  STDIN ${example} ARGS eval)

# estimate
gur_cli_test("estimate --help" EXIT 0 STDOUT "--observations" ARGS estimate --help)
gur_cli_test("estimate prints a table" EXIT 0
  STDOUT "B:A\\.v0-B0\\.e5.*beta_max.*step.*status.*1 ok.*3 inconsistent_vertex.*2 of 3 observations accepted"
  ARGS estimate --task ${example} --contact "{\"type\": \"B\", \"vertex\": 0, \"object\": 0, \"edge\": 5}"
       --observations ${data}/observations.csv)
gur_cli_test("estimate takes a label and --json" EXIT 0 STDOUT ".contact.: .B:A\\.v0-B0\\.e5..*.steps."
  ARGS estimate --task ${example} --contact B:A.v0-B0.e5 --observations ${data}/observations.csv --json)
gur_cli_test("estimate names the bad CSV line" EXIT 2 STDERR "observations-bad\\.csv:1: expected 3"
  ARGS estimate --task ${example} --contact B:A.v0-B0.e5 --observations ${data}/observations-bad.csv)
gur_cli_test("estimate refuses an out-of-range contact" EXIT 2 STDERR "--contact.*out of range|does not exist"
  ARGS estimate --task ${example} --contact B:A.v9-B0.e5 --observations ${data}/observations.csv)

# the sensing tolerance (docs/spec.md section 6)
gur_cli_test("eval takes a sensing tolerance and reports the grown disks" EXIT 0
  STDOUT ".sensing.:[{].delta_p.:0\\.002,.delta_phi.:1e-05,.vertex_eps.:0\\.0520505[0-9]*,.endpoint_eps.:.0\\.05,0\\.05.,.nothing_shrinks.:false"
  ARGS eval --indent -1 --input ${data}/estimate-sensing.json)
gur_cli_test("eval says when a sensing tolerance is so large that nothing shrinks" EXIT 0
  STDOUT ".nothing_shrinks.:true,.note.:.no accepted observation reduced"
  ARGS eval --indent -1 --input ${data}/estimate-sensing-saturated.json)
gur_cli_test("eval refuses delta_phi of pi/2 or more at its path" EXIT 2
  STDOUT ".path.:.estimate\\.sensing\\.delta_phi.*invalid_sensing"
  ARGS eval --indent -1 --input ${data}/estimate-sensing-bad.json)
gur_cli_test("estimate --sensing prints the grown disks" EXIT 0
  STDOUT "sensing tolerance: delta_p = 0\\.002, delta_phi = 1e-05 rad; grown disks: contact vertex 0\\.0520505"
  ARGS estimate --task ${example} --contact B:A.v0-B0.e5 --observations ${data}/observations.csv --sensing 0.002,1e-5)
gur_cli_test("estimate --sensing refuses a negative delta naming it" EXIT 2
  STDERR "--sensing .delta_p.: negative"
  ARGS estimate --task ${example} --contact B:A.v0-B0.e5 --observations ${data}/observations.csv --sensing=-1,0)
gur_cli_test("estimate --sensing refuses a malformed value" EXIT 2 STDERR "--sensing expects"
  ARGS estimate --task ${example} --contact B:A.v0-B0.e5 --observations ${data}/observations.csv --sensing 0.002)

# demo (the estimators alone, step by step)
gur_cli_test("demo --help" EXIT 0 STDOUT "--seed.*--steps" ARGS demo --help)
gur_cli_test("demo shows the uncertainty shrinking, soundly" EXIT 0
  STDOUT "seed 1.*approach.*B:A\\.v1-B0\\.e2.*insertion.*B:A\\.v0-B0\\.e5.*A:A\\.e1-B0\\.v3.*summary.*% less.*soundness: every actual vertex"
  STDOUT_NOT " NO\n" ARGS demo)
foreach(seed 2 3 5 8 13 21)
  gur_cli_test("demo is sound for seed ${seed}" EXIT 0 STDOUT "soundness: every" ARGS demo --seed ${seed} --steps 12)
endforeach()
gur_cli_test("demo --json" EXIT 0 STDOUT ".seed.: 4.*.tracks.*.beta_width.*.cface_error_modified.*.sound.: true"
  ARGS demo --json --seed 4)
gur_cli_test("demo refuses a bad --steps" EXIT 2 STDERR "--steps" ARGS demo --steps 0)
foreach(seed 1 2 3)
  gur_cli_test("demo --sensing is sound for seed ${seed}" EXIT 0
    STDOUT "readings within the sensing tolerance delta_p = 0.002 mm.*soundness: every"
    ARGS demo --seed ${seed} --steps 12 --sensing 0.002,2e-5)
endforeach()
gur_cli_test("demo --sensing refuses delta_phi of pi/2" EXIT 2 STDERR "--sensing .delta_phi."
  ARGS demo --sensing 0,1.5708)

# eval: the exact queries
if(TARGET gur_exact)
  gur_cli_test("eval answers a slice query at a rational t near phi" EXIT 0
    STDOUT ".slice.:[{].phi.:0\\.05,.t.:.23999/959760.*.candidates.*.vertices.*.pieces.*.free_cells."
    STDIN ${data}/slice-query.json ARGS eval --indent -1)
  gur_cli_test("eval slice at t = 0 finds the peg bottom lying on the hole floor (two contacts)" EXIT 0
    STDOUT ".contacts.:[[].B:A\\.v0-B0\\.e4.,.B:A\\.v1-B0\\.e4.[]]"
    STDIN ${data}/slice-query-t0.json ARGS eval --indent -1)
  gur_cli_test("eval answers a partition query" EXIT 0
    STDOUT ".partition.:[{].critical.:...t.:null,.phi.:3\\.14159.*.events.:..half_turn.*.items.*.face."
    STDIN ${data}/partition-query.json ARGS eval --indent -1)
  gur_cli_test("eval refuses a slice with both phi and t" EXIT 2 STDOUT ".code.:.conflicting_keys."
    STDIN ${data}/slice-query-bad.json ARGS eval --indent -1)
else()
  gur_cli_test("eval refuses exact queries in a float-only build" EXIT 2 STDOUT ".code.:.exact_unavailable."
    STDIN ${data}/slice-query.json ARGS eval --indent -1)
endif()

# slice and partition (docs/cell-partition.md §11)
gur_cli_test("slice --help" EXIT 0 STDOUT "--phi.*--svg.*--view.*--at" ARGS slice --help)
gur_cli_test("partition --help" EXIT 0 STDOUT "C-item table" ARGS partition --help)
gur_cli_test("slice needs exactly one orientation" EXIT 2 STDERR "give exactly one of --phi" ARGS slice)
gur_cli_test("slice refuses a bad --view" EXIT 2 STDERR "--view expects x0,y0,x1,y1"
  ARGS slice --phi 0.05 --svg ${CMAKE_CURRENT_BINARY_DIR}/bad.svg --view 1,2,3)
gur_cli_test("slice --float of the peg at 0.05: 12 pieces, 11 free cells, certified" EXIT 0
  STDOUT "C_contact: 12 pieces.*free cells: 11 trapezoids.*certified: every decision"
  ARGS slice --phi 0.05 --float)
gur_cli_test("slice --svg writes a self-contained SVG" EXIT 0 STDOUT "wrote .*peg-slice\\.svg"
  ARGS slice --phi 0.05 --svg ${CMAKE_CURRENT_BINARY_DIR}/peg-slice.svg)
gur_cli_test("partition --float of the peg: 12 critical orientations, 68 C-items, certified" EXIT 0
  STDOUT "12 critical orientations, 68 C-items of the generic orientations .certified"
  ARGS partition --float)
if(TARGET gur_exact)
  gur_cli_test("slice certifies the float slice of the peg at 0.05 against the exact one" EXIT 0
    STDOUT "t = tan.phi/2. = 23999/959760.*float slice: certified against the exact one"
    ARGS slice --phi 0.05)
  gur_cli_test("slice at t = 0: double contacts, the float slice uncertain, no violation" EXIT 0
    STDOUT "A:A\\.e1-B0\\.v3, B:A\\.v1-B0\\.e3.*float slice: uncertain.*0 violations"
    ARGS slice --t 0)
  gur_cli_test("slice --json carries the float slice and the check" EXIT 0
    STDOUT ".float.:.*.check.:.*.slice\\.pieces.:"
    ARGS slice --phi 0.05 --json)
  gur_cli_test("partition: the exact and float partitions of the peg agree" EXIT 0
    STDOUT "exact partition: 12 critical orientations, 136 C-items.*0 violations.*agrees with the exact one"
    ARGS partition)
else()
  gur_cli_test("slice --t needs the exact reference in a float-only build" EXIT 2
    STDERR "needs the exact reference" ARGS slice --t 1/40)
endif()

# Extreme scales and bounded work (docs/cell-partition.md §12)
gur_cli_test("validate accepts the peg scaled by 1e300" EXIT 0 STDOUT "valid"
  ARGS validate ${data}/peg-scaled-1e300.json)
gur_cli_test("validate refuses a coordinate above 2^1020 at its path" EXIT 2
  STDERR "static\\[0\\]\\.vertices\\[1\\]: vertex 1 .3e.307, -20. exceeds 2.1020 .about 1\\.1e307., the largest magnitude gur supports"
  ARGS validate ${data}/too-large.json)
gur_cli_test("partition refuses a coordinate above 2^1020 with exit 2" EXIT 2
  STDERR "exceeds 2.1020" ARGS partition --float ${data}/too-large.json)
gur_cli_test("partition --float of the peg scaled by 1e-300 ends, certified" EXIT 0
  STDOUT "12 critical orientations, 68 C-items of the generic orientations .certified"
  ARGS partition --float ${data}/peg-scaled-1e-300.json)
gur_cli_test("partition --float of the peg scaled by 1e300: the peg's, certified" EXIT 0
  STDOUT "12 critical orientations, 68 C-items of the generic orientations .certified"
  ARGS partition --float ${data}/peg-scaled-1e300.json)
gur_cli_test("partition refuses a negative --max-seconds" EXIT 2
  STDERR "--max-seconds: expected a positive number" ARGS partition --float --max-seconds=-1)
gur_cli_test("slice refuses --max-seconds 0" EXIT 2
  STDERR "--max-seconds: expected a positive number" ARGS slice --phi 0.05 --max-seconds 0)
gur_cli_test("partition --float --max-seconds stops with exit 1 and says where" EXIT 1
  STDERR "gur partition: stopped after [0-9.]+ s .--max-seconds 1e-09.: float partition: deadline reached during"
  ARGS partition --float --max-seconds 1e-9)
gur_cli_test("slice --float --max-seconds stops with exit 1 and says where" EXIT 1
  STDERR "gur slice: stopped after [0-9.]+ s .--max-seconds 1e-09.: float slice: deadline reached during candidate pairs"
  ARGS slice --phi 0.05 --float --max-seconds 1e-9)
gur_cli_test("quick runs write no progress lines" EXIT 0 STDERR_NOT "gur partition:"
  ARGS partition --float --max-seconds 100)
if(TARGET gur_exact)
  gur_cli_test("slice of the peg scaled by 1e300: the exact sweep does not crash" EXIT 0
    STDOUT "C_contact: 12 pieces.*0 violations|C_contact: 12 pieces.*certified"
    ARGS slice --phi 0.05 ${data}/peg-scaled-1e300.json)
  gur_cli_test("partition of the peg scaled by 1e300: the peg's, no violation" EXIT 0
    STDOUT "exact partition: 12 critical orientations, 136 C-items.*0 violations"
    ARGS partition ${data}/peg-scaled-1e300.json)
  gur_cli_test("partition of the peg scaled by 1e-300 ends: no hang after the exact table" EXIT 0
    STDOUT "exact partition: 12 critical orientations, 136 C-items.*float partition: 20 breakpoints.*0 violations"
    ARGS partition ${data}/peg-scaled-1e-300.json)
  gur_cli_test("slice --max-seconds stops the exact slice with exit 1" EXIT 1
    STDERR "gur slice: stopped after [0-9.]+ s .--max-seconds 1e-09.: exact slice: deadline reached during candidates"
    ARGS slice --phi 0.05 --max-seconds 1e-9)
  # --max-seconds 6 leaves a stage boundary between 2 s and the deadline
  # under AddressSanitizer too (its first check there comes after ~4 s); the
  # times themselves are not asserted (timing goals live in benchmarks).
  gur_cli_test("partition of a 40-vertex comb: a progress line after 2 s, then stopped by --max-seconds" EXIT 1
    STDERR "gur partition: exact partition: [a-z -]+ .candidate contacts. [0-9]+/[0-9]+, [0-9.]+ s.*gur partition: stopped after [0-9.]+ s .--max-seconds 6.: exact partition: deadline reached during"
    ARGS partition ${data}/peg-comb-40.json --max-seconds 6)
endif()

# certify: the slice and partition cross-check (docs/certification.md §7)
if(TARGET gur_exact)
  set(certify_out ${CMAKE_CURRENT_BINARY_DIR}/certify)
  gur_cli_test("certify --help lists --slices and --partitions" EXIT 0
    STDOUT "--slices.*--partitions" ARGS certify --help)
  gur_cli_test("certify runs the slice and partition cross-check after the on-line rows" EXIT 0
    STDOUT "beta_max\\.case.*slice and partition cross-check .float against exact.: 12 slice cases, 1 partition cases, 12 and 1 run.*slice\\.pieces.*slice\\.minkowski.*partition\\.items.*peg_in_hole.*degenerate.*slice time.*result: no violation"
    ARGS certify --cases 20 --slices 12 --partitions 1 --quiet --out ${certify_out})
  gur_cli_test("certify --slices 0 --partitions 0 leaves the slice part out" EXIT 0
    STDOUT_NOT "slice and partition cross-check"
    ARGS certify --cases 10 --slices 0 --partitions 0 --quiet --out ${certify_out})
  # Standard error is a pipe here, not a terminal: whole progress lines.
  gur_cli_test("certify writes whole progress lines to a log, the last at 100 percent" EXIT 0
    STDERR "certify: 1/20 cases \\([0-9.]+%\\), [0-9]+ cases/s, 0 violations, 0 unsound, ETA [0-9]+ s.*certify: 20/20 cases \\(100\\.0%\\)"
    ARGS certify --cases 20 --slices 0 --partitions 0 --progress-interval 1e-9
         --out ${certify_out})
  gur_cli_test("certify --progress-interval 0 writes the summary line only" EXIT 0
    STDERR "certify: 10 cases in" STDERR_NOT "certify: [0-9]+/10 cases"
    ARGS certify --cases 10 --slices 0 --partitions 0 --progress-interval 0 --out ${certify_out})
  gur_cli_test("certify refuses a negative --progress-interval" EXIT 2
    STDERR "progress-interval"
    ARGS certify --cases 10 --progress-interval -1 --out ${certify_out})
  gur_cli_test("certify --json has the slices object" EXIT 0
    STDOUT ".slices.: [{].*.slice_cases.: 6,.*.partition_cases.: 0,.*.result.: .ok.*.slice\\.pieces.: [{].*.families.*.timing.*.cpu_seconds_per_case"
    ARGS certify --cases 4 --slices 6 --partitions 0 --json --quiet --out ${certify_out})
  # The filter tier (docs/certification.md §10): the checks it decided per
  # quantity, in the text and the JSON report; none with --exact-only.
  gur_cli_test("certify reports the checks the filter tier decided" EXIT 0
    STDOUT "filter tier"
    ARGS certify --cases 20 --slices 0 --partitions 0 --quiet --out ${certify_out})
  gur_cli_test("certify --json counts the filter tier's checks" EXIT 0
    STDOUT ".total.: [{][^}]*.filter_tier.: [1-9][0-9]*,[^}]*.exact_tier.: [0-9]+,[^}]*.interval_tier.: 0"
    ARGS certify --cases 20 --slices 0 --partitions 0 --json --quiet --out ${certify_out})
  gur_cli_test("certify --interval-twin counts the checks the interval twin decided" EXIT 0
    STDOUT ".total.: [{][^}]*.filter_tier.: [1-9][0-9]*,[^}]*.interval_tier.: [1-9][0-9]*"
    ARGS certify --cases 20 --slices 0 --partitions 0 --interval-twin --json --quiet
         --out ${certify_out})
  gur_cli_test("certify --interval-twin and --exact-only exclude each other" EXIT 2
    STDERR "excludes"
    ARGS certify --cases 2 --interval-twin --exact-only --out ${certify_out})
  gur_cli_test("certify --exact-only decides every check on the exact path" EXIT 0
    STDOUT ".total.: [{][^}]*.filter_tier.: 0,[^}]*.interval_tier.: 0"
    ARGS certify --cases 20 --slices 0 --partitions 0 --exact-only --json --quiet
         --out ${certify_out})
  foreach(k 0 1)
    gur_cli_test("certify shard ${k}/2 with slices writes its report" EXIT 0
      ARGS certify --cases 8 --slices 9 --partitions 0 --shard ${k}/2 --quiet
           --report ${certify_out}-shard${k}.json --out ${certify_out})
    set_tests_properties("gur_cli: certify shard ${k}/2 with slices writes its report"
      PROPERTIES FIXTURES_SETUP certify_slice_shards)
  endforeach()
  gur_cli_test("certify --merge adds up the slice cases of the shards" EXIT 0
    STDOUT "seed 1, 8 cases, shards 0,1 of 2, 8 run.*9 slice cases, 0 partition cases, 9 and 0 run.*result: no violation"
    ARGS certify --merge ${certify_out}-shard0.json ${certify_out}-shard1.json)
  set_tests_properties("gur_cli: certify --merge adds up the slice cases of the shards"
    PROPERTIES FIXTURES_REQUIRED certify_slice_shards)
  # --jobs: the on-line cases over threads, the same report (docs/certification.md §8).
  add_test(NAME "gur_cli: certify --jobs 1, 2 and 3 give the same report, text, reproducers and exit code"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/same_report.py
                   --jobs $<TARGET_FILE:gur> ${CMAKE_CURRENT_BINARY_DIR}/certify-jobs 1,2,3 --
                   --cases 150 --seed 5 --slices 3 --partitions 0 --quiet)
  set_tests_properties("gur_cli: certify --jobs 1, 2 and 3 give the same report, text, reproducers and exit code"
                       PROPERTIES LABELS cli)
  foreach(bad 0 -1 abc 1.5 4097)
    gur_cli_test("certify refuses --jobs ${bad} naming the option" EXIT 2
      STDERR "--jobs.*${bad}|${bad}.*--jobs"
      ARGS certify --cases 4 --jobs ${bad} --out ${certify_out})
  endforeach()
  gur_cli_test("certify refuses -j 0 naming the option" EXIT 2 STDERR "--jobs"
    ARGS certify --cases 4 -j 0 --out ${certify_out})
  gur_cli_test("certify --merge refuses --jobs" EXIT 2 STDERR "--jobs"
    ARGS certify --merge ${certify_out}-shard0.json --jobs 2)
  gur_cli_test("certify -j 2 names its threads in the summary line" EXIT 0
    STDERR "certify: 6 cases in [0-9.]+ s .[0-9.]+ CPU s, 2 threads."
    ARGS certify --cases 6 --slices 0 --partitions 0 -j 2 --out ${certify_out})
  # --shard auto, in a fake batch environment (the test's own environment,
  # whatever runs ctest, is cleared of both systems' variables first).
  set(no_batch_env SLURM_JOB_ID=unset: SLURM_ARRAY_TASK_ID=unset: SLURM_ARRAY_TASK_COUNT=unset:
                   SLURM_ARRAY_TASK_MIN=unset: SLURM_ARRAY_TASK_MAX=unset:
                   SLURM_ARRAY_TASK_STEP=unset: JOB_COMPLETION_INDEX=unset:)
  gur_cli_test("certify --shard auto without a batch system says so" EXIT 2
    STDERR "--shard auto: neither a Slurm array job .SLURM_ARRAY_TASK_ID. nor a Kubernetes Indexed Job .JOB_COMPLETION_INDEX."
    ARGS certify --cases 8 --shard auto --out ${certify_out})
  gur_cli_test("certify --shard auto takes K/M from a Slurm array task" EXIT 0
    STDOUT "seed 1, 8 cases, shards 1 of 2, 4 run"
    STDERR "certify: shard 1/2 .SLURM_ARRAY_TASK_ID=2 of 1-2."
    ARGS certify --cases 8 --slices 0 --partitions 0 --shard auto --out ${certify_out})
  gur_cli_test("certify --shard auto refuses an array that is not one range" EXIT 2
    STDERR "--shard auto: SLURM_ARRAY_TASK_COUNT=3, but SLURM_ARRAY_TASK_MIN=1 and SLURM_ARRAY_TASK_MAX=2 span 2 tasks"
    ARGS certify --cases 8 --shard auto --out ${certify_out})
  gur_cli_test("certify --shard auto/3 takes K from a Kubernetes Indexed Job" EXIT 0
    STDOUT "seed 1, 8 cases, shards 2 of 3, 2 run"
    STDERR "certify: shard 2/3 .JOB_COMPLETION_INDEX=2 of 3."
    ARGS certify --cases 8 --slices 0 --partitions 0 --shard auto/3 --out ${certify_out})
  gur_cli_test("certify --shard auto needs the count of a Kubernetes Indexed Job" EXIT 2
    STDERR "JOB_COMPLETION_INDEX=2 .a Kubernetes Indexed Job. gives the index but not the number of shards: use --shard auto/M"
    ARGS certify --cases 8 --shard auto --out ${certify_out})
  set_tests_properties("gur_cli: certify --shard auto without a batch system says so"
    PROPERTIES ENVIRONMENT_MODIFICATION "${no_batch_env}")
  set_tests_properties("gur_cli: certify --shard auto takes K/M from a Slurm array task"
    PROPERTIES ENVIRONMENT_MODIFICATION
      "${no_batch_env};SLURM_ARRAY_TASK_ID=set:2;SLURM_ARRAY_TASK_COUNT=set:2;SLURM_ARRAY_TASK_MIN=set:1;SLURM_ARRAY_TASK_MAX=set:2")
  set_tests_properties("gur_cli: certify --shard auto refuses an array that is not one range"
    PROPERTIES ENVIRONMENT_MODIFICATION
      "${no_batch_env};SLURM_ARRAY_TASK_ID=set:2;SLURM_ARRAY_TASK_COUNT=set:3;SLURM_ARRAY_TASK_MIN=set:1;SLURM_ARRAY_TASK_MAX=set:2")
  set_tests_properties("gur_cli: certify --shard auto/3 takes K from a Kubernetes Indexed Job"
    PROPERTIES ENVIRONMENT_MODIFICATION "${no_batch_env};JOB_COMPLETION_INDEX=set:2")
  set_tests_properties("gur_cli: certify --shard auto needs the count of a Kubernetes Indexed Job"
    PROPERTIES ENVIRONMENT_MODIFICATION "${no_batch_env};JOB_COMPLETION_INDEX=set:2")
  gur_cli_test("certify --replay checks a slice query again, Minkowski sums included" EXIT 0
    STDOUT "slice-query\\.json: slice at t = 23999/959760: .* 0 violations: ok"
    ARGS certify --replay ${data}/slice-query.json)
  gur_cli_test("certify --replay checks a partition query again" EXIT 0
    STDOUT "partition-query\\.json: partition: .* 0 violations: ok"
    ARGS certify --replay ${data}/partition-query.json)
endif()

# plan
set(plan_example ${PROJECT_SOURCE_DIR}/examples/peg-in-hole.plan.json)
gur_cli_test("plan --help lists the options" EXIT 0
  STDOUT "--from.*--to.*--length.*--out.*--svg.*--check.*--json" ARGS plan --help)
gur_cli_test("plan --check accepts the example plan" EXIT 0
  STDOUT "a valid plan for task .peg-in-hole.*5 segments .1 free, 4 C-arcs." ARGS plan --check ${plan_example})
gur_cli_test("plan --check accepts the example plan with the example task" EXIT 0
  STDOUT "valid plan" ARGS plan --check ${plan_example} ${example})
if(TARGET gur_exact)
  gur_cli_test("plan: the default insertion" EXIT 0
    STDOUT "free  .-15, 10, 0. -> .-15, 0, 0..*carc .*B:A.v0-B0.e6 . B:A.v1-B0.e6.*A:A.e3-B0.v6 . B:A.v0-B0.e5.*B:A.v0-B0.e4 . B:A.v1-B0.e4"
    ARGS plan)
  add_test(NAME "gur_cli: plan --json with the defaults is examples/peg-in-hole.plan.json"
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:gur>|plan|--json"
                   -DEXPECTED=${plan_example} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/default.plan.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake)
  set_tests_properties("gur_cli: plan --json with the defaults is examples/peg-in-hole.plan.json"
                       PROPERTIES LABELS cli)
endif()
gur_cli_test("plan --check: an unknown contact at its JSON path" EXIT 2
  STDERR "segments\\[3\\]\\.contacts\\[1\\]: contact B:A\\.v9-B0\\.e5 does not exist"
  ARGS plan --check ${data}/plan-unknown-contact.json)
gur_cli_test("plan --check: a segment that is no C-item of the task" EXIT 2
  STDERR "segments\\[1\\]\\.contacts: contact B:A\\.v1-B0\\.e6 holds too"
  ARGS plan --check ${data}/plan-not-citem.json)
gur_cli_test("plan --check: a bad label at its JSON path" EXIT 2
  STDERR "segments\\[2\\]\\.edge_to\\[0\\]: not a contact label"
  ARGS plan --check ${data}/plan-bad-label.json)
gur_cli_test("plan --check --json lists the issues" EXIT 2
  STDOUT ".valid.: false.*.path.: .segments\\[3\\]\\.contacts\\[1\\]."
  ARGS plan --check ${data}/plan-unknown-contact.json --json)
if(TARGET gur_exact)
  gur_cli_test("plan: an unreachable goal inside the C-obstacle" EXIT 2
    STDERR "goal .0, -30, 0. is inside the C-obstacle.*unreachable" ARGS plan --to 0,-30,0)
  gur_cli_test("plan: orientations that differ" EXIT 2
    STDERR "one orientation" ARGS plan --to 0,-15,0.25)
else()
  gur_cli_test("plan: planning needs the exact reference" EXIT 2
    STDERR "planning needs the exact reference" ARGS plan)
endif()
gur_cli_test("plan: --from with two numbers" EXIT 2 STDERR "--from expects X,Y,PHI" ARGS plan --from 1,2)
gur_cli_test("plan: a task FILE needs --from and --to" EXIT 2 STDERR "give --from and --to"
  ARGS plan ${example})
gur_cli_test("plan --check refuses --from" EXIT 2 STDERR "--check takes"
  ARGS plan --check ${plan_example} --from 0,0,0)

# execute (builds with gur::sim only)
if(TARGET gur_sim)
  gur_cli_test("execute --help lists the options" EXIT 0
    STDOUT "--plan.*--runs.*--seed.*--estimation.*--mu.*--sensing.*--reading.*--jobs.*--svg.*--json"
    ARGS execute --help)
  gur_cli_test("execute --json answers the documented fields" EXIT 0
    STDOUT ".task.: .peg-in-hole.*.runs.*.seed.*.with.*.success.*.time_to_goal.*.force_error_rms.*.force_error_max.*.contact_losses.*.tracking_error.*.soundness_failures.*.without.*.summary.*.with.*.success_rate.*.without.*.penetration_max"
    ARGS execute --runs 1 --json --quiet)
  gur_cli_test("execute: one run of the default task reaches the goal in both modes" EXIT 0
    STDOUT "success_rate +1 .1, 1.? +1 .1, 1.?|success_rate +1 +1"
    ARGS execute --runs 1 --quiet)
  gur_cli_test("execute --estimation off runs without estimation only" EXIT 0
    STDOUT ".without.*" STDOUT_NOT ".with.: ." ARGS execute --runs 1 --estimation off --json --quiet)
  gur_cli_test("execute: a task file needs --plan" EXIT 2 STDERR "--plan is needed"
    ARGS execute ${example})
  gur_cli_test("execute: a plan with an unknown contact is refused at its JSON path" EXIT 2
    STDERR "segments\\[3\\]\\.contacts\\[1\\]: contact B:A\\.v9-B0\\.e5 does not exist"
    ARGS execute --plan ${data}/plan-unknown-contact.json)
  gur_cli_test("execute: a segment that is no C-item of the task is refused" EXIT 2
    STDERR "segments\\[1\\]\\.contacts: contact B:A\\.v1-B0\\.e6 holds too"
    ARGS execute --plan ${data}/plan-not-citem.json)
  gur_cli_test("execute: a bad --estimation" EXIT 2 STDERR "estimation" ARGS execute --estimation maybe)
  gur_cli_test("execute: a negative --sensing" EXIT 2 STDERR "--sensing.*delta_p" ARGS execute --sensing -1,0)
  gur_cli_test("execute: --runs 0" EXIT 2 STDERR "runs" ARGS execute --runs 0)
  gur_cli_test("execute: --svg under a file is refused before any run" EXIT 2 STDERR "--svg"
    ARGS execute --runs 1 --svg ${example}/pictures)
  add_test(NAME "gur_cli: execute --svg writes a picture per run"
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:gur>|execute|--runs|1|--quiet|--svg|${CMAKE_CURRENT_BINARY_DIR}"
                   -DFILE=${CMAKE_CURRENT_BINARY_DIR}/run-0.svg "-DHOLDS=<svg.*with estimation.*polyline"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/file_written.cmake)
  set_tests_properties("gur_cli: execute --svg writes a picture per run" PROPERTIES LABELS cli)
  foreach(t peg-in-hole-tight chamfered-hole)
    gur_cli_test("plan --check accepts examples/${t}.plan.json" EXIT 0 STDOUT "valid plan"
      ARGS plan --check ${PROJECT_SOURCE_DIR}/examples/${t}.plan.json ${PROJECT_SOURCE_DIR}/examples/${t}.json)
  endforeach()
endif()
