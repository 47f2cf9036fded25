# libFuzzer targets, built only with -DROBOFLOW_FUZZ=ON and clang (scripts/fuzz).
# The test folders are globbed as well, so this file is also read by ordinary
# builds: then, and when it was already read, it adds nothing.
if(NOT ROBOFLOW_FUZZ OR TARGET program_parser_fuzz)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ROBOFLOW_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(roboflow_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
# The libraries under test are instrumented too, so that coverage guides the
# fuzzer through them and the sanitizers check their code.
foreach(library roboflow_core roboflow_yaml roboflow_lang)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined)
endforeach()

add_executable(program_parser_fuzz program_parser_fuzz.cc)
target_link_libraries(program_parser_fuzz PRIVATE roboflow::lang roboflow_warnings)
target_compile_options(program_parser_fuzz PRIVATE ${roboflow_fuzz_flags})
target_link_options(program_parser_fuzz PRIVATE ${roboflow_fuzz_flags})
