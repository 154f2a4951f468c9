# Warnings are errors on our own code only (never on the Debian-packaged dependencies,
# which are included as SYSTEM headers by their imported targets).
function(jcf_project_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror)
endfunction()
