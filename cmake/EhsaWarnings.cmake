# Project-wide numeric and warning policy.
# -ffp-contract=off: no fused multiply-add contraction, so results do not depend on whether the
# target has FMA (determinism across machines). No fast-math flag is ever used.
add_library(ehsa_build_flags INTERFACE)
add_library(ehsa::build_flags ALIAS ehsa_build_flags)
target_compile_options(ehsa_build_flags INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-ffp-contract=off>
  $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-ffp-contract=off>)

add_library(ehsa_warnings INTERFACE)
add_library(ehsa::warnings ALIAS ehsa_warnings)
target_compile_options(ehsa_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
    -Wnull-dereference -Wformat=2>
  $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow>
  $<$<BOOL:${EHSA_WERROR}>:-Werror>)

# Warnings are ours to fix in our code; third-party headers (Eigen, spdlog, gtest) are included
# as SYSTEM by their imported targets.
function(ehsa_target_defaults target)
  target_link_libraries(${target} PRIVATE ehsa_build_flags ehsa_warnings)
endfunction()
