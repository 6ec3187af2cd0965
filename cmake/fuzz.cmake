# Fuzz build: -DMORPHKIT_FUZZ=ON with clang. Every project library is compiled with
# -fsanitize=fuzzer-no-link,address,undefined so that libFuzzer sees coverage everywhere; the
# targets in tests/fuzz/ link -fsanitize=fuzzer. scripts/fuzz.sh configures build-fuzz with it.
option(MORPHKIT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(MORPHKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MORPHKIT_FUZZ=ON needs clang (e.g. CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
