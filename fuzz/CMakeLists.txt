# fuzz/: one fuzz target per parser. Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput and aborts
# (never throws out) when the parser breaks an invariant: a crash, a NaN in a decoded pose, an
# exception other than the parser's documented error. Every build makes fuzz_<name>_corpus, which
# replays each file in fuzz/corpus/<name>/ and every truncation of it (a ctest, label unit, so it
# also runs under ASan+UBSan); -DCAVERN_FUZZ=ON with clang also makes fuzz_<name>, the libFuzzer
# binary (scripts/fuzz.sh builds only those, for the parser libraries only).
file(GLOB _fuzz_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
add_custom_target(fuzz_corpora)
add_library(cavern_fuzz_driver STATIC CorpusDriver.cpp)
target_link_libraries(cavern_fuzz_driver PRIVATE cavern_options)
foreach(_src ${_fuzz_src})
  get_filename_component(_n ${_src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" _n ${_n})
  add_executable(fuzz_${_n}_corpus ${_src})
  target_link_libraries(fuzz_${_n}_corpus PRIVATE cavern_fuzz_driver cavern_trackers cavern_display cavern_options)
  add_dependencies(fuzz_corpora fuzz_${_n}_corpus)
  add_test(NAME fuzz_corpus_${_n} COMMAND fuzz_${_n}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_n})
  set_tests_properties(fuzz_corpus_${_n} PROPERTIES LABELS "unit;fuzz" TIMEOUT 300)
  if(CAVERN_FUZZ)
    add_executable(fuzz_${_n} ${_src})
    target_compile_options(fuzz_${_n} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_n} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${_n} PRIVATE cavern_trackers cavern_display cavern_options)
  endif()
endforeach()
