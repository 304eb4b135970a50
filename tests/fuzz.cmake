# Fuzzing the scene parser (issue 5, item 7; fuzz/).
#  - clang with MPSFSI_FUZZ=ON (preset "fuzz", scripts/fuzz.sh): the libFuzzer
#    target scene_fuzzer, and CTest fuzz_scene_short: a 30 s run from the
#    committed corpus (new inputs go to a scratch directory, the committed
#    corpus is not modified).
#  - any other build: scene_fuzz_replay (the same target with a plain main)
#    and CTest fuzz_corpus_replay: every committed corpus input once.
option(MPSFSI_FUZZ "Build the libFuzzer target fuzz/scene_fuzzer (clang only)" OFF)
set(MPSFSI_FUZZ_SECONDS 30 CACHE STRING "Length of the CTest fuzz run, s")
set(_fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
if(EXISTS ${_fuzz_dir}/scene_fuzzer.cpp)
  if(MPSFSI_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Coverage feedback from the code under test, not only from the target.
    target_compile_options(mpsfsi_common PRIVATE -fsanitize=fuzzer-no-link)
    add_executable(scene_fuzzer ${_fuzz_dir}/scene_fuzzer.cpp)
    target_link_libraries(scene_fuzzer PRIVATE mpsfsi_common mpsfsi_warnings)
    target_compile_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_scene_short
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
              sh -c "rm -rf fuzz_scratch && mkdir -p fuzz_scratch && exec \"$0\" -max_total_time=${MPSFSI_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 fuzz_scratch \"$1\""
              $<TARGET_FILE:scene_fuzzer> ${_fuzz_dir}/corpus)
    set_tests_properties(fuzz_scene_short PROPERTIES TIMEOUT 300 LABELS fuzz)
  else()
    add_executable(scene_fuzz_replay ${_fuzz_dir}/scene_fuzzer.cpp ${_fuzz_dir}/replay_main.cpp)
    target_link_libraries(scene_fuzz_replay PRIVATE mpsfsi_common mpsfsi_warnings)
    add_test(NAME fuzz_corpus_replay COMMAND scene_fuzz_replay ${_fuzz_dir}/corpus)
    set_tests_properties(fuzz_corpus_replay PROPERTIES TIMEOUT 120 LABELS fuzz)
  endif()
endif()
