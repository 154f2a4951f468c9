add_subdirectory(jcf)
add_subdirectory(cli)
