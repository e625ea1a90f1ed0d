# Labels (a test may carry several; README "Tests"):
#   unit    fast C++ tests and checks, `ctest -L unit` is the inner loop
#   e2e     runs the tadell binary end to end
#   python  the check is a Python script; the sanitizer pass of scripts/test.sh
#           skips these (they compare numbers the Release pass covers)
#   slow    tens of seconds or more
#   root    needs root (installs packages, starts daemons)
# TIMEOUTs leave at least 3x the time measured under ASan + UBSan (3-10x
# slower than Release) with ctest -j2 on 2 busy cores, so a loaded CI machine
# does not time out. Measured there: unit tests <= 3 s each, e2e GoogleTests
# <= 44 s (ScaleTest.SigtermStopsCleanlyAndTheRunResumes), smoke_run 5 s,
# simulate_reference 6 s in Release (not run under the sanitizers: label python), plot_smoke 16 s, kill_resume 97 s, slurm_array 15 s,
# reproduction_plots 37 s.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# plot.py and the Python unit tests need numpy and matplotlib, which come from
# Debian's python3-numpy and python3-matplotlib; the pure-stdlib checks run
# with whichever Python3 CMake finds.
if(EXISTS /usr/bin/python3)
  set(TADELL_PLOT_PYTHON_DEFAULT /usr/bin/python3)
else()
  set(TADELL_PLOT_PYTHON_DEFAULT ${Python3_EXECUTABLE})
endif()
set(TADELL_PLOT_PYTHON ${TADELL_PLOT_PYTHON_DEFAULT} CACHE FILEPATH "Python with numpy and matplotlib")

# C++ tests, two executables split by source file: the e2e ones run the tadell
# binary or whole runs; every other *_test.cc, new ones included, is unit. A
# new end-to-end test file is named *_e2e_test.cc (or added to this list).
# tune_test.cc is here for RunTune.*, which runs whole smoke runs in-process.
set(TADELL_E2E_TEST_FILES apps/cli_test.cc apps/scale_test.cc rl/tune_test.cc)
file(GLOB_RECURSE TADELL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
set(TADELL_E2E_TEST_SOURCES)
foreach(source IN LISTS TADELL_TEST_SOURCES)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  if(rel MATCHES "_e2e_test\\.cc$" OR rel IN_LIST TADELL_E2E_TEST_FILES)
    list(APPEND TADELL_E2E_TEST_SOURCES ${source})
  endif()
endforeach()
set(TADELL_UNIT_TEST_SOURCES ${TADELL_TEST_SOURCES})
if(TADELL_E2E_TEST_SOURCES)
  list(REMOVE_ITEM TADELL_UNIT_TEST_SOURCES ${TADELL_E2E_TEST_SOURCES})
endif()

# The tests' own code is not where the time goes (the library is, built with
# the build type's flags), but it is most of what the compiler parses and
# optimises: -O1 in Release and -O0 in the sanitizer build compile it about
# 40% faster, which keeps CI under 15 minutes. The sanitizers check -O0 code
# just as well.
function(tadell_test_flags target)
  target_compile_options(${target} PRIVATE $<IF:$<CONFIG:Release>,-O1,-O0>)
endfunction()

add_executable(tadell_unit_tests ${TADELL_UNIT_TEST_SOURCES})
target_link_libraries(tadell_unit_tests PRIVATE tadell_lib GTest::gtest GTest::gtest_main tadell_warnings)
target_compile_definitions(tadell_unit_tests PRIVATE TADELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
tadell_pch(tadell_unit_tests <gtest/gtest.h>)
tadell_test_flags(tadell_unit_tests)
gtest_discover_tests(tadell_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 60)

if(TADELL_E2E_TEST_SOURCES)
  add_executable(tadell_e2e_tests ${TADELL_E2E_TEST_SOURCES})
  target_link_libraries(tadell_e2e_tests PRIVATE tadell_lib GTest::gtest GTest::gtest_main tadell_warnings)
  target_compile_definitions(tadell_e2e_tests PRIVATE TADELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    TADELL_BINARY="$<TARGET_FILE:tadell>")
  add_dependencies(tadell_e2e_tests tadell)
  tadell_pch(tadell_e2e_tests <gtest/gtest.h>)
  tadell_test_flags(tadell_e2e_tests)
  # COST: before the unit tests, so the long ones do not form the tail of ctest -j2.
  gtest_discover_tests(tadell_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 240
    COST 50)
endif()

# lib/<module>/ includes only headers of the modules it links (lib/CMakeLists.txt).
get_property(TADELL_LAYERING GLOBAL PROPERTY TADELL_LAYERING)
string(REPLACE ";" "|" TADELL_LAYERING "${TADELL_LAYERING}")
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DLIB_DIR=${CMAKE_SOURCE_DIR}/lib -DLAYERING=${TADELL_LAYERING}
    -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
# ... and the check does catch an upward include (tests/layering/lib/core/).
add_test(NAME layering_catches_upward_include
  COMMAND ${CMAKE_COMMAND} -DLIB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/lib -DLAYERING=${TADELL_LAYERING}
    -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering layering_catches_upward_include PROPERTIES LABELS unit TIMEOUT 60)
set_tests_properties(layering_catches_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "lib/core/upward.h: #include \"runs/runner.h\"")
# ... and an include of the RL protocol (or of a domain) from the generic
# layers runs/ and results/ (tests/layering/rl_from_runs/): both reported.
add_test(NAME layering_catches_rl_include_from_runs
  COMMAND ${CMAKE_COMMAND} -DLIB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/rl_from_runs
    -DLAYERING=${TADELL_LAYERING} -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_catches_rl_include_from_runs PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION
  "lib/runs/uses_rl.h: #include \"rl/config.h\".*lib/results/uses_domain.h: #include \"domains/domain.h\"|lib/results/uses_domain.h: #include \"domains/domain.h\".*lib/runs/uses_rl.h: #include \"rl/config.h\"")

# No file of lib/, apps/ or python/ over 500 lines, no function over 80 (the lines
# clang-tidy's readability-function-size counts; scripts/check_size.py) ...
add_test(NAME size_limits
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_size.py ${CMAKE_SOURCE_DIR}/lib
    ${CMAKE_SOURCE_DIR}/apps ${CMAKE_SOURCE_DIR}/python)
# ... and the check does catch a function of 81 lines, and only it
# (tests/size/functions.cc: one of 80 lines, and long non-functions).
add_test(NAME size_limits_catches_long_function
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_size.py ${CMAKE_CURRENT_SOURCE_DIR}/size)
set_tests_properties(size_limits size_limits_catches_long_function PROPERTIES LABELS "unit;python" TIMEOUT 60)
set_tests_properties(size_limits_catches_long_function PROPERTIES
  PASS_REGULAR_EXPRESSION "^tests/size/functions\\.cc:358: function TooLong is 81 lines \\(limit 80\\)\ncheck_size\\.py: 1 violation ")

# AVX instructions only in the rollout kernels of the tadell binary, each
# compiled for its target, no FMA, no libmvec (core/kernel.h) ...
add_test(NAME kernel_isa
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/domains/kernel_isa_check.sh $<TARGET_FILE:tadell>)
# ... and the check does catch AVX code outside them (domains/isa_violation.cc, built with -mavx2).
add_executable(kernel_isa_violation domains/isa_violation.cc)
target_compile_options(kernel_isa_violation PRIVATE -mavx2)
add_test(NAME kernel_isa_catches_avx_outside_the_kernels
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/domains/kernel_isa_check.sh $<TARGET_FILE:kernel_isa_violation>)
set_tests_properties(kernel_isa kernel_isa_catches_avx_outside_the_kernels PROPERTIES
  LABELS unit TIMEOUT 60 SKIP_RETURN_CODE 77)
set_tests_properties(kernel_isa_catches_avx_outside_the_kernels PROPERTIES
  PASS_REGULAR_EXPRESSION "AVX instructions outside the kernels: ScaleAndAdd")

# One smoke run (configs/smoke.yaml) shared by the checks below that read a
# finished run: FIXTURES_REQUIRED smoke makes CTest run it first, once.
set(TADELL_SMOKE_DIR ${CMAKE_BINARY_DIR}/fixtures/smoke)
add_test(NAME smoke_run
  COMMAND bash -c "set -e; rm -rf '${TADELL_SMOKE_DIR}'; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' --out '${TADELL_SMOKE_DIR}' --threads 2")
set_tests_properties(smoke_run PROPERTIES FIXTURES_SETUP smoke LABELS e2e TIMEOUT 120)

# The smoke run's summary.json, curves.csv, zero_shot.csv and sessions.csv are
# byte for byte the ones in tests/golden/ (scripts/regenerate_golden.sh).
add_test(NAME golden_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.sh ${CMAKE_CURRENT_SOURCE_DIR}/golden ${TADELL_SMOKE_DIR})
set_tests_properties(golden_smoke PROPERTIES FIXTURES_REQUIRED smoke LABELS e2e TIMEOUT 60)
# The same run on the sse2 kernel, forced (what a CPU with SSE2 only runs): the same files.
set(TADELL_SMOKE_SSE2_DIR ${CMAKE_BINARY_DIR}/fixtures/smoke_sse2)
add_test(NAME golden_smoke_sse2_kernel
  COMMAND bash -c "set -e; rm -rf '${TADELL_SMOKE_SSE2_DIR}'; \
    TADELL_KERNEL=sse2 '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' --out '${TADELL_SMOKE_SSE2_DIR}' --threads 2; \
    grep -q '\"rollout_kernel\": \"sse2\"' '${TADELL_SMOKE_SSE2_DIR}/meta.json'; \
    bash '${CMAKE_CURRENT_SOURCE_DIR}/check_golden.sh' '${CMAKE_CURRENT_SOURCE_DIR}/golden' '${TADELL_SMOKE_SSE2_DIR}'")
set_tests_properties(golden_smoke_sse2_kernel PROPERTIES LABELS e2e TIMEOUT 120)

# The Python unit tests (tests/python/), given the smoke run in TADELL_SMOKE_DIR
# (about a minute: they draw every paper figure, so not in the `unit` inner loop).
# Exit code 5 (newer Pythons: no test ran) counts as skipped.
add_test(NAME python_unit
  COMMAND ${TADELL_PLOT_PYTHON} -m unittest discover -s tests/python -t ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(python_unit PROPERTIES FIXTURES_REQUIRED smoke LABELS "python;slow" TIMEOUT 300
  ENVIRONMENT "TADELL_SMOKE_DIR=${TADELL_SMOKE_DIR};MPLCONFIGDIR=${CMAKE_BINARY_DIR}/fixtures/mpl"
  SKIP_RETURN_CODE 5)

# `tadell simulate` against the independent pure-Python reference of docs/method.md,
# section 2 (tests/reference/domains_ref.py): every number to 1e-9.
add_test(NAME simulate_reference
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reference/check_simulate.py $<TARGET_FILE:tadell>)
set_tests_properties(simulate_reference PROPERTIES LABELS "e2e;python" TIMEOUT 300)

# The fuzzer of tadell's inputs (tests/fuzz/fuzz_cli.py, fixed seed): mutated
# configs, overrides and simulate arguments must exit 0 or 2 with a located
# message, never crash, hang, write nan or leave a partial run; hand-edited
# summary.json files must be refused by `tadell report` naming the key.
# Then the supervised family's cases (fuzz/supervised_cases.py): fixed
# refusals, generated CSV data sets and a SIGINT inside a long stream.
# Under the sanitizers (where the point is a sanitizer report) 40 of its
# cases, 5 sweep cases, 5 report cases and 10 data sets, each tadell call
# being about 5x slower there, and 2 s for the SIGINT; 300, 60, 20, 40 and
# 0.5 s in Release.
if(TADELL_SANITIZE)
  set(TADELL_FUZZ_CASES 40)
  set(TADELL_FUZZ_SWEEP_CASES 5)
  set(TADELL_FUZZ_REPORT_CASES 5)
  set(TADELL_FUZZ_SUPERVISED_DATA_CASES 10)
  set(TADELL_FUZZ_SIGINT_LIMIT 2)
else()
  set(TADELL_FUZZ_CASES 300)
  set(TADELL_FUZZ_SWEEP_CASES 60)
  set(TADELL_FUZZ_REPORT_CASES 20)
  set(TADELL_FUZZ_SUPERVISED_DATA_CASES 40)
  set(TADELL_FUZZ_SIGINT_LIMIT 0.5)
endif()
add_test(NAME fuzz_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_cli.py $<TARGET_FILE:tadell>
    ${CMAKE_SOURCE_DIR} --cases ${TADELL_FUZZ_CASES} --sweep-cases ${TADELL_FUZZ_SWEEP_CASES}
    --report-cases ${TADELL_FUZZ_REPORT_CASES} --supervised-data-cases ${TADELL_FUZZ_SUPERVISED_DATA_CASES}
    --sigint-limit ${TADELL_FUZZ_SIGINT_LIMIT} --seed 14 --timeout 60 --strict)
# COST: the longest tests start first, so that ctest -j2 in a clean clone
# (no timing data yet) does not leave them for the end on one core.
set_tests_properties(fuzz_cli PROPERTIES LABELS "e2e;fuzz" TIMEOUT 600 COST 1000)

# Saved models re-computed independently (scripts/check_models.py): the bases
# are the batch closed form, zero-shot codes are LASSO optima, theta = L s.
add_test(NAME check_models_smoke
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_models.py ${TADELL_SMOKE_DIR})
set_tests_properties(check_models_smoke PROPERTIES FIXTURES_REQUIRED smoke LABELS "e2e;python" TIMEOUT 120)
# descriptor_ridge's W against an independent NumPy least-squares fit on the
# saved alpha, Gamma and phi, to 1e-10 (scripts/check_descriptor_ridge.py).
add_test(NAME check_descriptor_ridge_smoke
  COMMAND ${TADELL_PLOT_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check_descriptor_ridge.py ${TADELL_SMOKE_DIR})
set_tests_properties(check_descriptor_ridge_smoke PROPERTIES FIXTURES_REQUIRED smoke LABELS "e2e;python" TIMEOUT 120)
# ... and on a smoke run with the options of docs/method.md, section 8 (descriptor constant,
# rho_scale, normalized Gamma, a 5-step Gamma batch), the zero-shot guards
# (TaDeLL clip, TaDeMTL shrink) and the Gamma-weighted descriptor_ridge: the
# closed form still holds from the file alone, its Gamma, rho and phi are
# what its recorded settings say, the guarded codes are the guard of the
# LASSO's, and W is NumPy's.
add_test(NAME check_models_options
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' name=smoke_options \
      descriptor.constant=30 tadell.rho_scale=900 tademtl.rho_scale=900 pg.gamma_weight=normalized \
      pg.hessian_horizon=5 tadell.zero_shot_guard=clip tademtl.zero_shot_guard=shrink \
      descriptor_ridge.gamma_weighted=true \
      'experiments=[learning,zero_shot]' --out $d/run --threads 2 2>/dev/null; \
    '${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/scripts/check_models.py' $d/run; \
    '${TADELL_PLOT_PYTHON}' '${CMAKE_SOURCE_DIR}/scripts/check_descriptor_ridge.py' $d/run")
set_tests_properties(check_models_options PROPERTIES LABELS "e2e;python" TIMEOUT 120)

# A supervised run re-computed from its raw data (scripts/check_supervised.py,
# NumPy and scikit-learn, docs/supervised.md "Checks"): the preprocessing of
# every fit against the models' preprocess blocks, alpha, Gamma (against
# scikit-learn's LogisticRegression / Ridge too), phi, the bases in closed form,
# the zero-shot codes by an independent LASSO and every score of supervised.csv
# the data determine (1e-10); the sanity rule on the run, summary.json and
# scikit-learn's own zero-shot baselines; and descriptor_ridge's W refit by
# NumPy (scripts/check_descriptor_ridge.py). Landmine (classification) and
# school (regression, a centred target: the coupling scale c is not 1), each
# two trials of learning and zero_shot; and our ELLA on the public ELLA
# implementation's landmine protocol against an independent re-implementation
# of that code on the same splits (scripts/ella_reference.py; mean AUC within 0.01).
foreach(data landmine school)
  add_test(NAME check_supervised_${data}
    COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \
      '$<TARGET_FILE:tadell>' run configs/${data}.yaml trials=2 'experiments=[learning,zero_shot]' \
        --out $d/run --threads 2 2>/dev/null; \
      '${TADELL_PLOT_PYTHON}' scripts/check_supervised.py $d/run; \
      '${TADELL_PLOT_PYTHON}' scripts/check_descriptor_ridge.py $d/run"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(check_supervised_${data} PROPERTIES LABELS "e2e;python" TIMEOUT 300)
endforeach()
# The sanity check fails a run whose zero-shot models of the training tasks
# score below the constant model: school with the raw target and a penalised
# intercept (the preprocessing of version 0.4.0, fitted on the training rows),
# six trials (the fewest at which a sign-flip p can be below 0.05). The mean
# and nearest models must fail by the run's scores and by summary.json, with
# no mismatch, while scikit-learn's own baselines (standardised features, a
# centred target, an unpenalised intercept) must not.
add_test(NAME check_supervised_sanity_school
  COMMAND bash -c "d=$(mktemp -d); trap 'rm -rf $d' EXIT; set -e; \
    '$<TARGET_FILE:tadell>' run configs/school.yaml trials=6 'experiments=[learning,zero_shot]' \
      preprocess.target=none base.penalize_intercept=true --out $d/run --threads 2 >/dev/null 2>&1; \
    set +e; '${TADELL_PLOT_PYTHON}' scripts/check_supervised.py $d/run > $d/out; rc=$?; set -e; \
    cat $d/out; test $rc -eq 1; grep -q ' 0 mismatches' $d/out; \
    grep -q 'SANITY FAILED (the run.s scores): zero-shot mean ' $d/out; \
    grep -q 'SANITY FAILED (the run.s scores): zero-shot nearest ' $d/out; \
    grep -q 'SANITY FAILED (summary.json): sanity.failed lists mean' $d/out; \
    ! grep -q 'SANITY FAILED (scikit-learn' $d/out"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(check_supervised_sanity_school PROPERTIES LABELS "e2e;python" TIMEOUT 300)
# The committed supervised tables and claims recompute from the committed
# summaries (scripts/supervised_report.py --check).
add_test(NAME supervised_tables
  COMMAND ${TADELL_PLOT_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/supervised_report.py
    ${CMAKE_SOURCE_DIR}/results/supervised --check)
set_tests_properties(supervised_tables PROPERTIES LABELS "python" TIMEOUT 60)
add_test(NAME ella_reference_landmine
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \
    '$<TARGET_FILE:tadell>' run configs/landmine_ella.yaml trials=4 --out $d/run 2>/dev/null; \
    '${TADELL_PLOT_PYTHON}' scripts/ella_reference.py $d/run"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(ella_reference_landmine PROPERTIES LABELS "e2e;python" TIMEOUT 300)

# summary.json re-computed independently (scripts/check_summary.py, pure
# Python): means, s.e., bootstrap intervals (same streams), per-trial values
# and the three lists of paired tests from curves.csv, zero_shot.csv and
# studies.csv.
add_test(NAME check_summary_smoke
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_summary.py ${TADELL_SMOKE_DIR})
set_tests_properties(check_summary_smoke PROPERTIES FIXTURES_REQUIRED smoke LABELS "e2e;python" TIMEOUT 120)

# scripts/plot.py draws every figure the smoke run has data for; then, on a
# directory of two runs (sm and cart-pole), each run's figures and the
# paper's combined ones.
add_test(NAME plot_smoke
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; export MPLCONFIGDIR=$d/mpl; \
    '${TADELL_PLOT_PYTHON}' '${CMAKE_SOURCE_DIR}/scripts/plot.py' '${TADELL_SMOKE_DIR}' --out $d/plots; \
    for f in learning warm_start zero_shot runtime feature_subsets train_tasks policies; do \
      test -s $d/plots/$f.png; done; \
    mkdir $d/multi; ln -s '${TADELL_SMOKE_DIR}' $d/multi/sm; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' domain.name=cartpole name=smoke_cartpole \
      'experiments=[learning,zero_shot,warm_start,train_tasks,policies]' --out $d/multi/cartpole --threads 2 2>/dev/null; \
    '${TADELL_PLOT_PYTHON}' '${CMAKE_SOURCE_DIR}/scripts/plot.py' $d/multi; \
    for f in sm/learning sm/feature_subsets cartpole/learning cartpole/policies fig1_learning fig2_runtime \
      fig3a_zero_shot fig3_warm_start fig5_feature_subsets fig6_train_tasks fig7_policies; do \
      test -s $d/multi/plots/$f.png; done")
set_tests_properties(plot_smoke PROPERTIES FIXTURES_REQUIRED smoke LABELS "e2e;python;slow" TIMEOUT 180)

# SIGKILL at unit boundaries and at random moments, then --resume: the
# resumed files equal an uninterrupted run's.
add_test(NAME kill_resume
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scale/kill_resume.py $<TARGET_FILE:tadell> ${CMAKE_SOURCE_DIR})
set_tests_properties(kill_resume PROPERTIES LABELS "e2e;python;slow" TIMEOUT 600 COST 950)

# scripts/slurm/submit.sh on a real one-node Slurm cluster started for the
# test (Debian's slurm-wlm and munge, installed when missing): 2 array shards
# and the dependent merge job give the same files as a plain run.
# Release only: under the sanitizers the same run, shard, sweep and merge
# paths of the binary are covered by ScaleTest.* and SweepE2e.*, and the
# cluster's start-up and polling are most of this test's time (CI budget).
if(NOT TADELL_SANITIZE)
  add_test(NAME slurm_array
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:tadell> ${CMAKE_SOURCE_DIR})
  set_tests_properties(slurm_array PROPERTIES LABELS "e2e;root;slow" TIMEOUT 600 COST 900)
endif()

# docs/reproduction.md's claim table is what scripts/claims.py computes from
# the committed results/paper/ (and its 30-trial column from
# results/paper_trials30/), and every figure regenerates from those files.
add_test(NAME reproduction_claims
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/claims.py ${CMAKE_SOURCE_DIR}/results/paper
    --more ${CMAKE_SOURCE_DIR}/results/paper_trials30 --check ${CMAKE_SOURCE_DIR}/docs/reproduction.md)
set_tests_properties(reproduction_claims PROPERTIES LABELS python TIMEOUT 120)
# Every number README.md, docs/reproduction.md and docs/results.md quote from
# a committed result file, recomputed from that file (scripts/check_doc_numbers.py).
add_test(NAME doc_numbers
  COMMAND ${TADELL_PLOT_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check_doc_numbers.py)
set_tests_properties(doc_numbers PROPERTIES LABELS python TIMEOUT 120)
add_test(NAME reproduction_plots
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; export MPLCONFIGDIR=$d/mpl; \
    '${TADELL_PLOT_PYTHON}' '${CMAKE_SOURCE_DIR}/scripts/plot.py' '${CMAKE_SOURCE_DIR}/results/paper' --out $d/plots >/dev/null; \
    for f in fig1_learning fig2_runtime fig3a_zero_shot fig3_warm_start fig4_quadrotor_warm_start \
             fig5_feature_subsets fig6_train_tasks fig7_policies; do test -s $d/plots/$f.png; done")
set_tests_properties(reproduction_plots PROPERTIES LABELS "python;slow" TIMEOUT 300)

# The Python module (python/; docs/python.md), when it is built: the CLI's
# numbers through the module bit for bit (a tiny run of its own), bad inputs
# raising with messages and a fuzz of a few hundred calls in a subprocess,
# every example under examples/ and docs/python.md's, scikit-learn's own
# estimator checks on every estimator, and the package's metadata and stubs.
# Run with the interpreter the module was built for, the module imported from
# the build tree.
if(TADELL_PYTHON_MODULE)
  foreach(test cli_agreement supervised errors examples sklearn_checks persistence docs packaging)
    add_test(NAME python_module_${test}
      COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_module/test_${test}.py
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_module_${test} PROPERTIES LABELS python TIMEOUT 120
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TADELL_BINARY=$<TARGET_FILE:tadell>")
  endforeach()
endif()
