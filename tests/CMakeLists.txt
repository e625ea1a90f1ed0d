find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TADELL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(tadell_tests ${TADELL_TEST_SOURCES})
target_link_libraries(tadell_tests PRIVATE tadell_lib GTest::gtest GTest::gtest_main tadell_warnings)
target_compile_definitions(tadell_tests PRIVATE TADELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TADELL_BINARY="$<TARGET_FILE:tadell>")
add_dependencies(tadell_tests tadell)
gtest_discover_tests(tadell_tests DISCOVERY_TIMEOUT 60)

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
  PASS_REGULAR_EXPRESSION "lib/core/upward.h: #include \"experiment/runner.h\"")

# `tadell simulate` against the independent pure-Python reference of SPEC
# section 2 (tests/reference/domains_ref.py): every number to 1e-9.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME simulate_reference
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reference/check_simulate.py $<TARGET_FILE:tadell>)
set_tests_properties(simulate_reference PROPERTIES TIMEOUT 120)

# Saved models re-computed independently (scripts/check_models.py): the bases
# are the batch closed form, zero-shot codes are LASSO optima, theta = L s.
add_test(NAME check_models_smoke
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' --out $d/run --threads 2 2>/dev/null; \
    '${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/scripts/check_models.py' $d/run")
set_tests_properties(check_models_smoke PROPERTIES TIMEOUT 120)

# scripts/plot.py draws every figure a smoke run has data for; then, on a
# directory of two runs (sm and cart-pole), each run's figures and the
# paper's combined ones.
add_test(NAME plot_smoke
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; export MPLCONFIGDIR=$d/mpl; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' --out $d/run --threads 2 2>/dev/null; \
    '${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/scripts/plot.py' $d/run; \
    for f in learning warm_start zero_shot runtime feature_subsets train_tasks policies; do \
      test -s $d/run/plots/$f.png; done; \
    mkdir $d/multi; ln -s $d/run $d/multi/sm; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' domain.name=cartpole name=smoke_cartpole \
      'experiments=[learning,zero_shot,warm_start,train_tasks,policies]' --out $d/multi/cartpole --threads 2 2>/dev/null; \
    '${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/scripts/plot.py' $d/multi; \
    for f in sm/learning sm/feature_subsets cartpole/learning cartpole/policies fig1_learning fig2_runtime \
      fig3a_zero_shot fig3_warm_start fig5_feature_subsets fig6_train_tasks fig7_policies; do \
      test -s $d/multi/plots/$f.png; done")
set_tests_properties(plot_smoke PROPERTIES TIMEOUT 120)

# summary.json re-computed independently (scripts/check_summary.py, pure
# Python): means, s.e., bootstrap intervals (same streams) and paired tests
# from curves.csv and zero_shot.csv.
add_test(NAME check_summary_smoke
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \
    '$<TARGET_FILE:tadell>' run '${CMAKE_SOURCE_DIR}/configs/smoke.yaml' --out $d/run --threads 2 2>/dev/null; \
    '${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/scripts/check_summary.py' $d/run")
set_tests_properties(check_summary_smoke PROPERTIES TIMEOUT 120)

# SIGKILL at unit boundaries and at random moments, then --resume: the
# resumed files equal an uninterrupted run's (issue 7).
add_test(NAME kill_resume
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scale/kill_resume.py $<TARGET_FILE:tadell> ${CMAKE_SOURCE_DIR})
set_tests_properties(kill_resume PROPERTIES TIMEOUT 300)

# scripts/slurm/submit.sh on a real one-node Slurm cluster started for the
# test (Debian's slurm-wlm and munge, installed when missing): 2 array shards
# and the dependent merge job give the same files as a plain run.
add_test(NAME slurm_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:tadell> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES TIMEOUT 600)

# docs/reproduction.md's claim table is what scripts/claims.py computes from
# the committed results/paper/, and every figure regenerates from those files.
add_test(NAME reproduction_claims
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/claims.py ${CMAKE_SOURCE_DIR}/results/paper
    --check ${CMAKE_SOURCE_DIR}/docs/reproduction.md)
add_test(NAME reproduction_plots
  COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; export MPLCONFIGDIR=$d/mpl; \
    '${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/scripts/plot.py' '${CMAKE_SOURCE_DIR}/results/paper' --out $d/plots >/dev/null; \
    for f in fig1_learning fig2_runtime fig3a_zero_shot fig3_warm_start fig4_quadrotor_warm_start \
             fig5_feature_subsets fig6_train_tasks fig7_policies; do test -s $d/plots/$f.png; done")
set_tests_properties(reproduction_plots PROPERTIES TIMEOUT 300)
