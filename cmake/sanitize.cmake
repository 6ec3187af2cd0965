# Sanitizer build: -DMORPHKIT_SANITIZE=address,undefined (any list -fsanitize= accepts).
# Applies to every target of the project (libraries, tools, tests), so the whole test suite runs
# instrumented. UndefinedBehaviorSanitizer does not recover: the first report aborts the process,
# which makes the test that triggered it fail. scripts/sanitize.sh configures build-asan with it.
set(MORPHKIT_SANITIZE "" CACHE STRING "Comma-separated sanitizers to build with (e.g. address,undefined)")
if(MORPHKIT_SANITIZE)
  message(STATUS "morphkit: building with -fsanitize=${MORPHKIT_SANITIZE}")
  add_compile_options(-fsanitize=${MORPHKIT_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MORPHKIT_SANITIZE})
endif()
