# Compile options shared by every gur target.
#
# gur_target_warnings(<target>): -Wall -Wextra -Wpedantic (and -Werror when
#   GUR_WERROR is ON). Applied to gur's own targets only, never propagated to
#   users (PRIVATE).
# gur_target_float_semantics(<target>): -ffp-contract=off, so that a*b+c is
#   never fused into an FMA behind our back. The error bounds of gur::fast are
#   derived for correctly rounded, unfused operations; a fused result differs
#   in the last bit and can break a bound or the bit-for-bit reproducibility
#   of the estimator. gur never uses -ffast-math or any of its parts.

function(gur_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(GUR_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
    if(GUR_WERROR)
      target_compile_options(${target} PRIVATE /WX)
    endif()
  endif()
endfunction()

function(gur_target_float_semantics target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -ffp-contract=off)
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /fp:precise)
  endif()
endfunction()

# Every gur target: warnings and unfused floating point.
function(gur_target_defaults target)
  gur_target_warnings(${target})
  gur_target_float_semantics(${target})
endfunction()
