add_subdirectory(jcf)
add_subdirectory(spirv)
add_subdirectory(cli)
