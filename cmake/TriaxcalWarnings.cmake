# Compiler warnings for every TriaxCal target. Warnings are errors unless TRIAXCAL_WERROR is OFF,
# so a warning never lands on main unnoticed.
function(triaxcal_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wfloat-conversion
                                             -Wnon-virtual-dtor)
    # GCC 12 at -O3 reports -Wrestrict on ordinary std::string concatenation inside libstdc++
    # (GCC bug 105329, a false positive); it says nothing about our code.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
        target_compile_options(${target} PRIVATE -Wno-restrict)
    endif()
    # Sanitizer instrumentation keeps the engine's `#pragma omp simd` loops from vectorising,
    # which Clang reports as -Wpass-failed: that is about the build, not the code.
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND (SANITIZE OR TRIAXCAL_FUZZ))
        target_compile_options(${target} PRIVATE -Wno-pass-failed)
    endif()
    if(TRIAXCAL_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
