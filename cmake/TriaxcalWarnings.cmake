# Compiler warnings for every TriaxCal target. Warnings are errors unless TRIAXCAL_WERROR is OFF,
# so a warning never lands on main unnoticed.
function(triaxcal_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wfloat-conversion
                                             -Wnon-virtual-dtor)
    if(TRIAXCAL_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
